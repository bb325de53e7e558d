#include "models/receiver_aircraft.h"

#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <optional>

#include "engine/air_mass.h"
#include "engine/bullet_convert.h"
#include "engine/entity_loader.h"
#include "engine/mesh_primitives.h"
#include "engine/rotation.h"
#include "engine/scenario_writer.h"
#include "engine/world.h"

namespace vtr {
namespace {

// Airframe proportions (body frame, metres): fuselage 15 m x 1.6 m, wing span 10 m.
constexpr double kFuselageLength = 15.0, kFuselageRadius = 0.8;
const Eigen::Vector3d kWingSize{3.5, 10.0, 0.3};
const Eigen::Vector3d kFinSize{3.0, 0.3, 3.0};

}  // namespace

void visit_params(ParamVisitor& v, ReceiverAircraftParams& p) {
  v.number("mass_kg", p.mass_kg, "kg", "aircraft mass (F-16 class)").above(0);
  v.vector3("inertia_kgm2", p.inertia_kgm2, "kg m^2", "principal inertia Ixx, Iyy, Izz");
  v.require(p.inertia_kgm2.minCoeff() > 0.0, "inertia_kgm2", "every component must be > 0");
  v.vector3("probe_base_xyz_m", p.probe_base_xyz_m, "m",
            "where the probe leaves the fuselage, body frame");
  v.vector3("probe_tip_xyz_m", p.probe_tip_xyz_m, "m", "the probe tip (nozzle), body frame");
  v.require(p.probe_tip_xyz_m.x() > p.probe_base_xyz_m.x(), "probe_tip_xyz_m",
            "the probe tip must lie ahead (+x) of probe_base_xyz_m");
  v.number("probe_radius_m", p.probe_radius_m, "m", "probe tube radius").above(0);
  v.number("velocity_time_constant_s", p.velocity_time_constant_s, "s", "velocity-loop lag")
      .above(0);
  v.number("attitude_time_constant_s", p.attitude_time_constant_s, "s", "attitude-loop lag")
      .above(0);
  v.number("max_accel_mps2", p.max_accel_mps2, "m/s^2", "commanded acceleration limit").above(0);
  v.group("bow_wave", "the forebody as a Rankine half-body (engine/bow_wave.h)", [&] {
    v.flag("enabled", p.bow_wave.enabled, "false: no bow wave on the drogue and hose");
    v.number("radius_m", p.bow_wave.radius_m, "m", "fuselage radius a of the half-body").above(0);
    v.vector3("nose_xyz_m", p.bow_wave.nose_xyz_m, "m", "the nose (stagnation point), body frame");
  });
  v.material("body_material", p.body_material, "fuselage, wings and probe");
}

namespace {

Eigen::Isometry3d along(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), (to - from).normalized())
          .toRotationMatrix();
  X.translation() = 0.5 * (from + to);
  return X;
}

// The bow wave of the receiver at its current state: the nose and axis from the body pose, the
// airspeed from the body's velocity through the ambient air there.
BowWaveSource bow_wave_now(const ReceiverBowWaveParams& b, const btRigidBody& body,
                           const AirMass& air) {
  const btTransform& X = body.getWorldTransform();
  const Eigen::Vector3d nose = to_eigen(X * to_bt(b.nose_xyz_m));
  const Eigen::Vector3d axis = to_eigen(X.getBasis().getColumn(0));
  const double airspeed =
      (to_eigen(body.getLinearVelocity()) - air.ambient_velocity_W_mps(nose)).norm();
  return rankine_bow_wave(nose, axis, b.radius_m, airspeed);
}

class Autopilot {
 public:
  Autopilot(ReceiverAircraftParams p, std::shared_ptr<ReceiverAircraftPort> port,
            std::shared_ptr<AirMass> air, std::optional<std::size_t> bow_wave)
      : p_(std::move(p)), port_(std::move(port)), air_(std::move(air)), bow_wave_(bow_wave) {}

  void operator()(World& world, double, double) {
    btRigidBody* body = world.bullet_body(port_->body);
    if (bow_wave_) air_->set_bow_wave(*bow_wave_, bow_wave_now(p_.bow_wave, *body, *air_));
    const Eigen::Vector3d g = to_eigen(world.dynamics().getGravity());
    const Eigen::Vector3d v = to_eigen(body->getLinearVelocity());
    Eigen::Vector3d accel = (port_->velocity_command_W_mps - v) / p_.velocity_time_constant_s;
    if (accel.norm() > p_.max_accel_mps2) accel *= p_.max_accel_mps2 / accel.norm();
    body->applyCentralForce(to_bt(p_.mass_kg * (accel - g)));  // lift cancels weight

    // Attitude: hold the heading, bank into the horizontal acceleration (coordinated turn).
    const Eigen::Matrix3d R_heading =
        Eigen::AngleAxisd(port_->heading_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const double a_left = (R_heading.transpose() * accel).y();
    const double roll = -std::atan2(a_left, -g.z());
    const Eigen::Matrix3d R_target =
        R_heading * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const btMatrix3x3& basis = body->getWorldTransform().getBasis();
    Eigen::Matrix3d R;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R(i, j) = basis[i][j];
    const Eigen::AngleAxisd error(R_target * R.transpose());
    const Eigen::Vector3d w_target = error.angle() * error.axis() / p_.attitude_time_constant_s;
    const Eigen::Vector3d w = to_eigen(body->getAngularVelocity());
    const Eigen::Matrix3d I_W = R * p_.inertia_kgm2.asDiagonal() * R.transpose();
    body->applyTorque(to_bt(I_W * (w_target - w) / (0.25 * p_.attitude_time_constant_s)));
  }

 private:
  ReceiverAircraftParams p_;
  std::shared_ptr<ReceiverAircraftPort> port_;
  std::shared_ptr<AirMass> air_;
  std::optional<std::size_t> bow_wave_;  // its source in the air, when enabled
};

constexpr const char* kBody = "body";

// The PART names of the bodies build() adds, in build order (ModelType::parts).
std::vector<std::string> parts(const ReceiverAircraftParams&) {
  return {kBody};
}

void build(const EntitySpec& entity, const Scenario& scenario, World& world) {
  const ReceiverAircraftParams& p = entity.params.get<ReceiverAircraftParams>();
  auto compound = std::make_unique<btCompoundShape>();
  auto child = [&](std::unique_ptr<btCollisionShape> shape, const Eigen::Isometry3d& X) {
    compound->addChildShape(to_bt(X), world.own_shape(std::move(shape)));
  };
  auto mesh = std::make_shared<TriangleMesh>();
  const Eigen::Isometry3d fuselage = along(Eigen::Vector3d(-kFuselageLength / 2, 0, 0),
                                           Eigen::Vector3d(kFuselageLength / 2, 0, 0));
  child(std::make_unique<btCylinderShapeZ>(btVector3(static_cast<btScalar>(kFuselageRadius),
                                                     static_cast<btScalar>(kFuselageRadius),
                                                     static_cast<btScalar>(kFuselageLength / 2))),
        fuselage);
  append_mesh(*mesh, make_cylinder_mesh(kFuselageRadius, kFuselageLength, 24), fuselage);
  const Eigen::Isometry3d wing(Eigen::Translation3d(-1.0, 0, 0));
  child(std::make_unique<btBoxShape>(to_bt(0.5 * kWingSize)), wing);
  append_mesh(*mesh, make_box_mesh(kWingSize), wing);
  const Eigen::Isometry3d fin(Eigen::Translation3d(-6.0, 0, 2.0));
  child(std::make_unique<btBoxShape>(to_bt(0.5 * kFinSize)), fin);
  append_mesh(*mesh, make_box_mesh(kFinSize), fin);
  const double probe_length = (p.probe_tip_xyz_m - p.probe_base_xyz_m).norm();
  const Eigen::Isometry3d probe = along(p.probe_base_xyz_m, p.probe_tip_xyz_m);
  child(std::make_unique<btCylinderShapeZ>(btVector3(static_cast<btScalar>(p.probe_radius_m),
                                                     static_cast<btScalar>(p.probe_radius_m),
                                                     static_cast<btScalar>(probe_length / 2))),
        probe);
  append_mesh(*mesh, make_cylinder_mesh(p.probe_radius_m, probe_length, 12), probe);

  BodySpec body;
  body.name = entity.name + "/" + kBody;
  body.shape = world.own_shape(std::move(compound));
  body.kind = BodyKind::kDynamic;
  body.mass_kg = p.mass_kg;
  body.inertia_kgm2 = p.inertia_kgm2;
  body.X_WB = pose_from_xyz_rpy_deg(entity.pose.xyz_m, entity.pose.rpy_deg);
  body.v_W_mps = entity.linear_velocity_mps;
  body.material = scenario.materials.at(p.body_material);
  body.material_name = p.body_material;
  body.visual_mesh = mesh;
  auto port = std::make_shared<ReceiverAircraftPort>();
  port->body = world.add_body(std::move(body));
  port->probe_tip_B_m = p.probe_tip_xyz_m;
  port->velocity_command_W_mps = entity.linear_velocity_mps;
  port->heading_rad = deg_to_rad(entity.pose.rpy_deg.z());
  world.bullet_body(port->body)->setActivationState(DISABLE_DEACTIVATION);
  const std::shared_ptr<AirMass> air = world.port<AirMass>("air");
  std::optional<std::size_t> bow_wave;
  if (p.bow_wave.enabled && air) {
    // Registered with the start state, so that the bow wave is in the air from the first substep.
    bow_wave = air->add_bow_wave();
    air->set_bow_wave(*bow_wave, bow_wave_now(p.bow_wave, *world.bullet_body(port->body), *air));
  }
  world.add_substep_callback(Autopilot(p, port, air, bow_wave));
  world.set_port(entity.name, port);
}

}  // namespace

ModelType receiver_aircraft_model_type() {
  ModelType type;
  type.name = "receiver_aircraft";
  type.description = "probe-equipped receiver: rigid body, first-order velocity/attitude autopilot";
  declare_params<ReceiverAircraftParams>(type);
  type.build = build;
  type.parts = [](const ParamSet& params) { return parts(params.get<ReceiverAircraftParams>()); };
  return type;
}

}  // namespace vtr
