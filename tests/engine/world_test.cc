// The Bullet world through its own API: fixed-dt free fall against the closed form, static and
// kinematic bodies, attached bodies, substep callbacks, body lookup and ports.
#include "engine/world.h"

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "engine/bullet_convert.h"
#include "engine/rotation.h"

namespace vtr {
namespace world_test {

PhysicsSpec physics(double dt_s, int substeps, const Eigen::Vector3d& gravity) {
  PhysicsSpec p;
  p.dt_s = dt_s;
  p.substeps = substeps;
  p.gravity_mps2 = gravity;
  return p;
}

std::size_t add_sphere(World& world, const std::string& name, BodyKind kind,
                       const Eigen::Vector3d& p_m, double radius_m = 0.1) {
  BodySpec spec;
  spec.name = name;
  spec.shape = world.own_shape(std::make_unique<btSphereShape>(radius_m));
  spec.kind = kind;
  spec.mass_kg = kind == BodyKind::kDynamic ? 2.0 : 0.0;
  spec.X_WB.translation() = p_m;
  return world.add_body(std::move(spec));
}

TEST(World, FreeFallOverOneSecondFollowsHalfGTSquared) {
  // Gravity off the z axis and dt = 1/120 with two substeps, so that a world using its own
  // defaults instead of the configured values shows.
  const Eigen::Vector3d g(0.6, -0.2, -3.71);
  World world(physics(1.0 / 120.0, 2, g));
  const std::size_t ball = add_sphere(world, "ball", BodyKind::kDynamic, {1.0, 2.0, 50.0});
  for (int n = 0; n < 120; ++n) world.step();
  EXPECT_EQ(world.step_index(), 120);
  EXPECT_NEAR(world.time_s(), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(world.dt_s(), 1.0 / 120.0);
  const BodyState s = world.state(ball);
  const Eigen::Vector3d p0(1.0, 2.0, 50.0);
  // Semi-implicit Euler over N = 240 substeps of h: x_N = x0 + g h^2 N (N + 1) / 2, which lies
  // g h t / 2 beyond the exact 0.5 g t^2.
  const double h = 1.0 / 240.0;
  const int steps = 240;
  const Eigen::Vector3d expected = p0 + g * h * h * steps * (steps + 1) / 2.0;
  EXPECT_LT((s.p_WB_m - expected).norm(), 1e-9);
  const Eigen::Vector3d exact = p0 + 0.5 * g;
  EXPECT_LT((s.p_WB_m - exact).norm(), 0.5 * g.norm() * h * 1.0 + 1e-9);
  EXPECT_LT((s.v_WB_mps - g * 1.0).norm(), 1e-9);
  EXPECT_LT(s.w_WB_radps.norm(), 1e-12);
}

TEST(World, InitialVelocityCarriesABodyInZeroGravity) {
  World world(physics(0.01, 1, Eigen::Vector3d::Zero()));
  BodySpec spec;
  spec.name = "drifter";
  spec.shape = world.own_shape(std::make_unique<btBoxShape>(btVector3(0.1, 0.2, 0.3)));
  spec.kind = BodyKind::kDynamic;
  spec.mass_kg = 1.0;
  spec.v_W_mps = {1.5, -0.5, 0.25};
  spec.w_W_radps = {0.0, 0.0, 0.8};
  const std::size_t body = world.add_body(std::move(spec));
  for (int n = 0; n < 250; ++n) world.step();
  const BodyState s = world.state(body);
  EXPECT_LT((s.p_WB_m - 2.5 * Eigen::Vector3d(1.5, -0.5, 0.25)).norm(), 1e-9);
  // Spinning about a principal axis at 0.8 rad/s for 2.5 s: yaw = 2 rad.
  const Eigen::Vector3d x_axis = s.q_WB * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(std::atan2(x_axis.y(), x_axis.x()), 2.0, 1e-6);
  EXPECT_LT((s.w_WB_radps - Eigen::Vector3d(0, 0, 0.8)).norm(), 1e-9);
}

TEST(World, StaticBodyStaysPutWhenHit) {
  World world(physics(0.002, 1, {0, 0, -9.80665}));
  BodySpec ground;
  ground.name = "ground";
  ground.shape = world.own_shape(std::make_unique<btBoxShape>(btVector3(2, 2, 0.5)));
  ground.kind = BodyKind::kStatic;
  ground.mass_kg = 100.0;  // ignored: static bodies never move
  ground.X_WB = pose_from_xyz_rpy_deg({0.5, -0.5, -0.5}, {0, 0, 15});
  const std::size_t g = world.add_body(std::move(ground));
  const std::size_t ball = add_sphere(world, "ball", BodyKind::kDynamic, {0.5, -0.5, 1.0}, 0.1);
  for (int n = 0; n < 1000; ++n) world.step();
  const BodyState s = world.state(g);
  EXPECT_EQ(s.p_WB_m, Eigen::Vector3d(0.5, -0.5, -0.5));
  EXPECT_LT(s.q_WB.angularDistance(quaternion_from_rpy_deg({0, 0, 15})), 1e-12);
  EXPECT_EQ(s.v_WB_mps, Eigen::Vector3d::Zero());
  EXPECT_EQ(s.w_WB_radps, Eigen::Vector3d::Zero());
  // The ball landed and rests on the top face (z = 0) at its radius.
  EXPECT_NEAR(world.state(ball).p_WB_m.z(), 0.1, 5e-3);
}

TEST(World, FindsBodiesByNameAndReportsWhatTheyWereGiven) {
  World world(physics(0.002, 1, {0, 0, -9.80665}));
  EXPECT_EQ(world.body_count(), 0u);
  EXPECT_FALSE(world.find_body("anything").has_value());
  const std::size_t a = add_sphere(world, "tanker/hose", BodyKind::kDynamic, {0, 0, 5});
  BodySpec wall;
  wall.name = "wall";
  wall.shape = world.own_shape(std::make_unique<btBoxShape>(btVector3(1, 1, 1)));
  wall.material_name = "retro_tape";
  wall.visual_mesh = std::make_shared<TriangleMesh>();
  const std::size_t b = world.add_body(std::move(wall));
  EXPECT_EQ(world.body_count(), 2u);
  EXPECT_EQ(world.find_body("tanker/hose"), a);
  EXPECT_EQ(world.find_body("wall"), b);
  EXPECT_FALSE(world.find_body("tanker").has_value());
  EXPECT_FALSE(world.find_body("Wall").has_value());
  EXPECT_EQ(world.body_name(a), "tanker/hose");
  EXPECT_EQ(world.body_kind(a), BodyKind::kDynamic);
  EXPECT_EQ(world.body_kind(b), BodyKind::kStatic);
  EXPECT_EQ(world.body_material(a), "default");
  EXPECT_EQ(world.body_material(b), "retro_tape");
  EXPECT_EQ(world.body_visual(a), nullptr);
  EXPECT_NE(world.body_visual(b), nullptr);
  EXPECT_NE(world.bullet_body(a), world.bullet_body(b));
  EXPECT_FALSE(world.body_simulation_disabled(a));
}

TEST(World, KinematicBodyFollowsItsTrajectoryAtEachStepTime) {
  World world(physics(0.01, 2, {0, 0, -9.80665}));
  MotionSpec motion;
  motion.waypoints = {{0.0, {0, 0, 1}, {0, 0, 0}}, {1.0, {2, 0, 1}, {0, 0, 90}}};
  BodySpec spec;
  spec.name = "cart";
  spec.shape = world.own_shape(std::make_unique<btBoxShape>(btVector3(0.2, 0.2, 0.2)));
  spec.kind = BodyKind::kKinematic;
  spec.trajectory.emplace(motion, PoseSpec{});
  const std::size_t cart = world.add_body(std::move(spec));
  const KinematicTrajectory reference(motion, PoseSpec{});
  for (int n = 1; n <= 80; ++n) {
    world.step();
    const KinematicState want = reference.evaluate(n * 0.01);
    const BodyState got = world.state(cart);
    ASSERT_LT((got.p_WB_m - want.p_W_m).norm(), 1e-12) << n;
    ASSERT_LT((got.v_WB_mps - want.v_W_mps).norm(), 1e-12) << n;
    ASSERT_LT(got.q_WB.angularDistance(want.q_WB), 1e-12) << n;
  }
  // Gravity does not act on it: at 0.8 s it is still at z = 1, 80 % of the way along x.
  const BodyState last = world.state(cart);
  EXPECT_NEAR(last.p_WB_m.z(), 1.0, 1e-12);
  EXPECT_NEAR(last.p_WB_m.x(), 1.6, 1e-12);
}

TEST(World, KinematicBodyWithoutTrajectoryIsPosedByItsModel) {
  World world(physics(0.01, 2, {0, 0, -9.80665}));
  BodySpec spec;
  spec.name = "link";
  spec.shape = world.own_shape(std::make_unique<btBoxShape>(btVector3(0.2, 0.2, 0.2)));
  spec.kind = BodyKind::kKinematic;
  spec.X_WB.translation() = Eigen::Vector3d(0, 0, 1);
  const std::size_t link = world.add_body(std::move(spec));
  // The model's callback moves it at 1 m/s along x, turning at 0.5 rad/s about z, to where it is
  // at the end of each substep (as scripted bodies are).
  auto at = [](double t) {
    KinematicState s;
    s.p_W_m = Eigen::Vector3d(t, 0, 1);
    s.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.5 * t, Eigen::Vector3d::UnitZ()));
    s.v_W_mps = Eigen::Vector3d(1, 0, 0);
    s.w_W_radps = Eigen::Vector3d(0, 0, 0.5);
    return s;
  };
  world.set_kinematic_state(link, at(0.0));
  world.add_substep_callback(
      [&](World& w, double t_s, double h_s) { w.set_kinematic_state(link, at(t_s + h_s)); });
  for (int n = 1; n <= 50; ++n) {
    world.step();
    const KinematicState want = at(n * 0.01);
    const BodyState got = world.state(link);
    ASSERT_LT((got.p_WB_m - want.p_W_m).norm(), 1e-12) << n;
    ASSERT_LT((got.v_WB_mps - want.v_W_mps).norm(), 1e-12) << n;
    ASSERT_LT((got.w_WB_radps - want.w_W_radps).norm(), 1e-12) << n;
    ASSERT_LT(got.q_WB.angularDistance(want.q_WB), 1e-12) << n;
    // Bullet moved its own body there too; gravity does not act on it.
    const btTransform& X = world.bullet_body(link)->getWorldTransform();
    ASSERT_LT((to_eigen(X.getOrigin()) - want.p_W_m).norm(), 1e-12) << n;
    ASSERT_LT(to_eigen(X.getRotation()).angularDistance(want.q_WB), 1e-12) << n;
  }
  EXPECT_NEAR(world.state(link).p_WB_m.z(), 1.0, 1e-15);
}

TEST(World, AttachedBodyRidesRigidlyOnItsCarrier) {
  World world(physics(0.005, 1, Eigen::Vector3d::Zero()));
  BodySpec carrier;
  carrier.name = "tanker";
  carrier.shape = world.own_shape(std::make_unique<btBoxShape>(btVector3(1, 0.5, 0.5)));
  carrier.kind = BodyKind::kDynamic;
  carrier.mass_kg = 10.0;
  carrier.v_W_mps = {3, 0, 0};
  carrier.w_W_radps = {0, 0, 0.5};
  const std::size_t c = world.add_body(std::move(carrier));
  BodySpec pod;
  pod.name = "tanker/pod";
  pod.shape = world.own_shape(std::make_unique<btSphereShape>(0.2));
  pod.kind = BodyKind::kAttached;
  pod.attached_to = c;
  pod.X_PB = pose_from_xyz_rpy_deg({0.0, 2.0, -0.5}, {0, 10, 0});
  const std::size_t p = world.add_body(std::move(pod));
  for (int n = 0; n < 300; ++n) {
    world.step();
    const BodyState carrier_state = world.state(c);
    const BodyState pod_state = world.state(p);
    const Eigen::Isometry3d X_WP =
        carrier_state.pose() * pose_from_xyz_rpy_deg({0, 2, -0.5}, {0, 10, 0});
    ASSERT_LT((pod_state.p_WB_m - X_WP.translation()).norm(), 1e-9) << n;
    ASSERT_LT(pod_state.q_WB.angularDistance(Eigen::Quaterniond(X_WP.linear())), 1e-9) << n;
    // Rigid-body velocity field: v_P = v_C + w x (p_P - p_C).
    const Eigen::Vector3d v = carrier_state.v_WB_mps + carrier_state.w_WB_radps.cross(
                                                           pod_state.p_WB_m - carrier_state.p_WB_m);
    ASSERT_LT((pod_state.v_WB_mps - v).norm(), 1e-9) << n;
  }
  // The pod never collides, so the carrier moved as if alone.
  EXPECT_LT((world.state(c).p_WB_m - Eigen::Vector3d(4.5, 0, 0)).norm(), 1e-9);
}

TEST(World, SubstepCallbacksSeeEverySubstepAndTheirForcesAct) {
  World world(physics(0.01, 4, Eigen::Vector3d::Zero()));
  const std::size_t ball = add_sphere(world, "ball", BodyKind::kDynamic, {0, 0, 0});  // 2 kg
  std::vector<std::pair<double, double>> calls;
  world.add_substep_callback([&](World& w, double t_s, double h_s) {
    calls.emplace_back(t_s, h_s);
    // Bullet clears forces after each substep, so a steady 3 N push is reapplied every time.
    w.bullet_body(ball)->applyCentralForce(btVector3(3.0, 0.0, 0.0));
  });
  for (int n = 0; n < 50; ++n) world.step();
  ASSERT_EQ(calls.size(), 200u);
  for (std::size_t k = 0; k < calls.size(); ++k) {
    EXPECT_NEAR(calls[k].first, 0.0025 * static_cast<double>(k), 1e-12) << k;
    EXPECT_NEAR(calls[k].second, 0.0025, 1e-15) << k;
  }
  // a = 1.5 m/s^2 for 0.5 s: v = 0.75 m/s; semi-implicit x = a h^2 N (N + 1) / 2.
  const BodyState s = world.state(ball);
  EXPECT_NEAR(s.v_WB_mps.x(), 0.75, 1e-12);
  EXPECT_NEAR(s.p_WB_m.x(), 1.5 * 0.0025 * 0.0025 * 200 * 201 / 2.0, 1e-12);
}

struct CommandPort {
  double value = 0.0;
};
struct OtherPort {
  int n = 0;
};

TEST(World, PortsAreFoundByNameAndType) {
  World world(physics(0.002, 1, {0, 0, -9.80665}));
  EXPECT_EQ(world.port<CommandPort>("robot/command"), nullptr);
  auto port = std::make_shared<CommandPort>();
  port->value = 4.5;
  world.set_port("robot/command", port);
  EXPECT_EQ(world.port<CommandPort>("robot/command"), port);
  EXPECT_EQ(world.port<CommandPort>("robot/command")->value, 4.5);
  EXPECT_EQ(world.port<OtherPort>("robot/command"), nullptr);  // wrong type
  EXPECT_EQ(world.port<CommandPort>("robot"), nullptr);
  // Writes through one handle are seen through the other (shared, not copied).
  world.port<CommandPort>("robot/command")->value = -1.0;
  EXPECT_EQ(port->value, -1.0);
  // Replacing a port replaces it, whatever its type.
  auto other = std::make_shared<OtherPort>();
  world.set_port("robot/command", other);
  EXPECT_EQ(world.port<CommandPort>("robot/command"), nullptr);
  EXPECT_EQ(world.port<OtherPort>("robot/command"), other);
}

// Two static spheres joined by a constraint made by `make` (pivots in each body's frame).
double joint_error_after_a_step(
    const Eigen::Vector3d& p_b_m,
    const std::function<std::unique_ptr<btTypedConstraint>(btRigidBody&, btRigidBody&)>& make,
    std::int64_t* warnings = nullptr) {
  World world(physics(0.01, 1, Eigen::Vector3d::Zero()));
  const std::size_t a = add_sphere(world, "a", BodyKind::kStatic, {0, 0, 0});
  const std::size_t b = add_sphere(world, "b", BodyKind::kStatic, p_b_m);
  world.add_constraint(make(*world.bullet_body(a), *world.bullet_body(b)), true);
  world.step();
  world.step();
  if (warnings) *warnings = world.warnings().count(warning_kind::kConstraintError);
  return world.max_joint_error_m();
}

TEST(World, JointErrorIsThePivotSeparationOfPointAndHingeJoints) {
  // Both pivots at their body's centre, the bodies 3 cm apart (static: nothing closes the gap).
  const auto p2p = [](btRigidBody& a, btRigidBody& b) {
    return std::make_unique<btPoint2PointConstraint>(a, b, btVector3(0, 0, 0), btVector3(0, 0, 0));
  };
  std::int64_t warnings = -1;
  EXPECT_NEAR(joint_error_after_a_step({0.0, 0.03, 0.04}, p2p, &warnings), 0.05, 1e-7);
  EXPECT_EQ(warnings, 2);  // one per step above 1 cm
  EXPECT_NEAR(joint_error_after_a_step({0.0, 0.0, 0.004}, p2p, &warnings), 0.004, 1e-7);
  EXPECT_EQ(warnings, 0);  // under the 1 cm threshold: measured, not warned
  // Pivot of b 2 cm below its centre, b 2 cm above a: the pivots meet.
  const auto offset = [](btRigidBody& a, btRigidBody& b) {
    return std::make_unique<btPoint2PointConstraint>(a, b, btVector3(0, 0, 0),
                                                     btVector3(0, 0, -0.02f));
  };
  EXPECT_NEAR(joint_error_after_a_step({0.0, 0.0, 0.02}, offset), 0.0, 1e-7);
  const auto hinge = [](btRigidBody& a, btRigidBody& b) {
    return std::make_unique<btHingeConstraint>(a, b, btVector3(0.1f, 0, 0), btVector3(0, 0, 0),
                                               btVector3(0, 0, 1), btVector3(0, 0, 1));
  };
  EXPECT_NEAR(joint_error_after_a_step({0.1, 0.0, 0.0}, hinge), 0.0, 1e-7);
  EXPECT_NEAR(joint_error_after_a_step({0.1, 0.02, 0.0}, hinge), 0.02, 1e-7);
}

TEST(World, SliderJointErrorIgnoresTravelAlongTheAxis) {
  // Slider frames at the body centres, slide axis = frame x = world x.
  const auto slider = [](btRigidBody& a, btRigidBody& b) {
    return std::make_unique<btSliderConstraint>(a, b, btTransform::getIdentity(),
                                                btTransform::getIdentity(), true);
  };
  EXPECT_NEAR(joint_error_after_a_step({0.3, 0.0, 0.0}, slider), 0.0, 1e-7);
  EXPECT_NEAR(joint_error_after_a_step({0.3, 0.0, 0.015}, slider), 0.015, 1e-7);
}

TEST(World, VisualMeshLoadWarningsAreCountedOncePerMesh) {
  World world(physics(0.01, 1, Eigen::Vector3d::Zero()));
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->load_warnings = {"glTF: first", "glTF: second"};
  for (const char* name : {"one", "two"}) {  // two bodies share the mesh
    BodySpec spec;
    spec.name = name;
    spec.shape = world.own_shape(std::make_unique<btSphereShape>(0.1f));
    spec.visual_mesh = mesh;
    world.add_body(std::move(spec));
  }
  EXPECT_EQ(world.warnings().count(warning_kind::kMeshLoad), 2);
}

}  // namespace world_test
}  // namespace vtr
