// The drogue coupling latch against momentum and Newton's second law: a probe body that meets
// the face of a free drogue body in zero gravity. Both bodies have their rotation locked out
// (inertia 1e6 kg m^2), so that the point-mass laws hold exactly for an off-axis latch.
#include "models/drogue_coupling_latch.h"

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "engine/bullet_convert.h"
#include "engine/world.h"

namespace vtr {
namespace drogue_coupling_latch_test {

constexpr double kDrogueKg = 30.0, kProbeKg = 90.0;
constexpr double kFaceX = 0.25;      // the drogue's aft face, drogue frame (+x aft), m
constexpr double kRadius = 0.2;      // capture radius = the centre body's radius, m
constexpr double kProbeHalfM = 0.5;  // the probe: a rod along x, half length, m
constexpr double kProbeSpeed = 1.0;  // probe closing speed along -x, m/s

struct Rig {
  std::unique_ptr<World> world;
  std::size_t drogue = 0, probe = 0;
  std::shared_ptr<DrogueCouplingState> state = std::make_shared<DrogueCouplingState>();
  Eigen::Vector3d pull_n = Eigen::Vector3d::Zero();  // force on the probe each substep, N

  // The probe's axis `offset_m` off the drogue axis, its tip 5 cm behind the face; contacts
  // within `latch_radius_m` of the axis latch.
  explicit Rig(double offset_m = 0.1, bool latch = true, double release_n = 1000.0,
               double latch_radius_m = kRadius) {
    PhysicsSpec physics;
    physics.dt_s = 0.002;
    physics.gravity_mps2 = Eigen::Vector3d::Zero();
    world = std::make_unique<World>(physics);
    BodySpec d;
    d.name = "drogue";
    auto body = std::make_unique<btCompoundShape>();
    btCollisionShape* cylinder = world->own_shape(std::make_unique<btCylinderShapeX>(
        btVector3(btScalar(kFaceX / 2), btScalar(kRadius), btScalar(kRadius))));
    body->addChildShape(
        btTransform(btQuaternion::getIdentity(), btVector3(btScalar(kFaceX / 2), 0, 0)), cylinder);
    d.shape = world->own_shape(std::move(body));
    d.kind = BodyKind::kDynamic;
    d.mass_kg = kDrogueKg;
    d.inertia_kgm2 = Eigen::Vector3d::Constant(1e6);
    d.material.friction = 0.0;
    drogue = world->add_body(std::move(d));
    BodySpec p;
    p.name = "probe";
    p.shape = world->own_shape(std::make_unique<btCylinderShapeX>(
        btVector3(btScalar(kProbeHalfM), btScalar(0.05), btScalar(0.05))));
    p.kind = BodyKind::kDynamic;
    p.mass_kg = kProbeKg;
    p.inertia_kgm2 = Eigen::Vector3d::Constant(1e6);
    p.X_WB.translation() = Eigen::Vector3d(kFaceX + 0.05 + kProbeHalfM, offset_m, 0);
    p.v_W_mps = Eigen::Vector3d(-kProbeSpeed, 0, 0);
    p.material.friction = 0.0;
    probe = world->add_body(std::move(p));
    for (std::size_t b : {drogue, probe})
      world->bullet_body(b)->setActivationState(DISABLE_DEACTIVATION);
    DrogueCouplingParams params;
    params.latch = latch;
    params.release_force_n = release_n;
    params.face_x_m = kFaceX;
    params.capture_radius_m = latch_radius_m;
    auto latch_callback = std::make_shared<DrogueCouplingLatch>(params, drogue, state);
    world->add_substep_callback(
        [latch_callback](World& w, double t, double h) { (*latch_callback)(w, t, h); });
    world->add_substep_callback([this](World& w, double, double) {
      w.bullet_body(probe)->applyCentralForce(to_bt(pull_n));
    });
  }
  // Closes for 0.2 s (the probe latches at 0.05 s), then pulls the probe aft with `pull_n`.
  void latch_then_pull(double pull_n) {
    run(0.2);
    EXPECT_EQ(state->latches, 1);
    this->pull_n = Eigen::Vector3d(pull_n, 0, 0);
  }
  void run(double seconds) {
    for (int n = 0; n < static_cast<int>(std::lround(seconds / world->dt_s())); ++n) world->step();
  }
  Eigen::Vector3d v(std::size_t b) const { return world->state(b).v_WB_mps; }
  double gap_m() const {  // probe origin minus drogue origin along x
    return world->state(probe).p_WB_m.x() - world->state(drogue).p_WB_m.x();
  }
};

TEST(DrogueCouplingLatch, LatchedContactIsPerfectlyInelasticAndConservesMomentum) {
  Rig rig;
  rig.run(0.2);
  ASSERT_EQ(rig.state->latches, 1);
  ASSERT_TRUE(rig.state->latched_body.has_value());
  EXPECT_EQ(*rig.state->latched_body, rig.probe);
  // One body after the latch: the common velocity is the momentum over the total mass (the
  // spring-damper's transient has died out 0.15 s after it latched).
  const double common = -kProbeSpeed * kProbeKg / (kProbeKg + kDrogueKg);
  EXPECT_NEAR(rig.v(rig.drogue).x(), common, 1e-4);
  EXPECT_NEAR(rig.v(rig.probe).x(), common, 1e-4);
  EXPECT_NEAR(kProbeKg * rig.v(rig.probe).x() + kDrogueKg * rig.v(rig.drogue).x(),
              -kProbeKg * kProbeSpeed, 1e-9);
  // The drogue stays on the probe: the gap holds, the coupling carries no load.
  const double gap = rig.gap_m();
  rig.run(0.5);
  EXPECT_NEAR(rig.gap_m(), gap, 1e-4);
  EXPECT_LT(rig.state->load_n, 1.0);
}

TEST(DrogueCouplingLatch, PullBelowTheReleaseForceCarriesTheDrogueWithTheLoadNewtonGives) {
  // Pull the probe aft (+x) with 2000 N: the pair accelerates at F / (m_p + m_d) and the
  // coupling carries m_d of it, 500 N, under the 1000 N release force.
  Rig rig(0.1, true, 1000.0);
  rig.latch_then_pull(2000.0);
  const Eigen::Vector3d v0 = rig.v(rig.drogue);
  rig.run(0.5);
  const double a = 2000.0 / (kProbeKg + kDrogueKg);
  EXPECT_NEAR((rig.v(rig.drogue) - v0).x(), a * 0.5, 0.01 * a * 0.5);
  EXPECT_NEAR(rig.state->load_n, kDrogueKg * a, 0.01 * kDrogueKg * a);
  EXPECT_EQ(rig.state->releases, 0);
}

TEST(DrogueCouplingLatch, PullAboveTheReleaseForcePullsTheProbeOutAndTheDrogueCoasts) {
  // 6000 N on the probe would need 1500 N through the coupling: it lets go.
  Rig rig(0.1, true, 1000.0);
  rig.latch_then_pull(6000.0);
  rig.run(0.1);
  EXPECT_EQ(rig.state->releases, 1);
  EXPECT_FALSE(rig.state->latched_body.has_value());
  const Eigen::Vector3d v_drogue = rig.v(rig.drogue);
  rig.run(0.3);
  // Free again: the drogue coasts (within the one substep the release took) and is not taken
  // back, since the probe left the face.
  EXPECT_NEAR((rig.v(rig.drogue) - v_drogue).norm(), 0.0, 1e-9);
  EXPECT_GT(rig.gap_m(), kFaceX + kProbeHalfM + 0.1);
  EXPECT_EQ(rig.state->latches, 1);
}

TEST(DrogueCouplingLatch, ContactOutsideTheCaptureRadiusOrWithTheLatchOffOnlyPushes) {
  // The latch off: the probe pushes the drogue ahead (a perfectly inelastic rigid contact) and
  // nothing holds them together.
  Rig off(0.1, false);
  off.run(0.3);
  EXPECT_EQ(off.state->latches, 0);
  EXPECT_LT(off.v(off.drogue).x(), -0.5);
  // Contacts only beyond 0.1 m from the axis (a 5 cm probe 0.17 m out) with a 0.1 m latch
  // radius: pushed, not latched.
  Rig outside(0.17, true, 1000.0, 0.1);
  outside.run(0.3);
  EXPECT_EQ(outside.state->latches, 0);
  EXPECT_LT(outside.v(outside.drogue).x(), -0.5);
  // The same probe with the latch radius at the body's: latched.
  Rig inside(0.17, true, 1000.0, kRadius);
  inside.run(0.3);
  EXPECT_EQ(inside.state->latches, 1);
}

}  // namespace drogue_coupling_latch_test
}  // namespace vtr
