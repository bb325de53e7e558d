#include "models/ground_robot.h"

#include <BulletDynamics/ConstraintSolver/btHingeConstraint.h>
#include <BulletDynamics/ConstraintSolver/btSliderConstraint.h>
#include <btBulletDynamicsCommon.h>

#include <cmath>

#include "controllers/motion_profile.h"
#include "engine/bullet_convert.h"
#include "engine/collision_shape.h"
#include "engine/entity_loader.h"
#include "engine/mesh_primitives.h"
#include "engine/number_format.h"
#include "engine/rotation.h"
#include "engine/scenario_writer.h"
#include "engine/world.h"
#include "interfaces/units.h"

namespace vtr {
namespace {

constexpr double kTurretRadius = 0.15, kTurretHeight = 0.05, kTurretMass = 4.0;
const Eigen::Vector3d kHeadSize(0.16, 0.16, 0.1);
constexpr double kHeadMass = 3.0;
constexpr double kTractionStiffness = 4000.0;  // N per m/s of tyre slip

}  // namespace

void visit_params(ParamVisitor& v, GroundRobotParams& p) {
  v.vector3("base_size_m", p.base_size_m, "m", "base box edge lengths");
  v.require((p.base_size_m.array() > 0).all(), "base_size_m", "every size must be > 0 metres");
  v.number("base_mass_kg", p.base_mass_kg, "kg", "base mass").above(0);
  v.number("wheel_track_m", p.wheel_track_m, "m", "distance between the wheel lines").above(0);
  v.number("wheel_friction", p.wheel_friction, "", "tyre friction coefficient").above(0);
  v.number("max_speed_mps", p.max_speed_mps, "m/s", "base speed limit").above(0);
  v.number("max_accel_mps2", p.max_accel_mps2, "m/s^2", "base acceleration limit").above(0);
  v.number("max_yaw_rate_degps", p.max_yaw_rate_degps, "deg/s", "base turn-rate limit").above(0);
  v.number("max_yaw_accel_degps2", p.max_yaw_accel_degps2, "deg/s^2", "base turn acceleration")
      .above(0);
  v.number("turret_limit_deg", p.turret_limit_deg, "deg", "pan limit switches at +-this")
      .above(0)
      .at_most(170);
  v.number("turret_max_rate_degps", p.turret_max_rate_degps, "deg/s", "pan rate limit").above(0);
  v.number("turret_max_accel_degps2", p.turret_max_accel_degps2, "deg/s^2", "pan acceleration")
      .above(0);
  v.number("lift_travel_m", p.lift_travel_m, "m", "scissor-lift travel (20 in, seed 000 Sec. 3.2)")
      .above(0);
  v.number("lift_min_height_m", p.lift_min_height_m, "m", "sensor head height with the lift down")
      .above(0);
  v.number("lift_max_speed_mps", p.lift_max_speed_mps, "m/s", "lift speed limit").above(0);
  v.number("lift_max_accel_mps2", p.lift_max_accel_mps2, "m/s^2", "lift acceleration limit")
      .above(0);
  v.number("lift_initial_m", p.lift_initial_m, "m", "lift extension at the start");
  v.require(p.lift_initial_m >= 0.0 && p.lift_initial_m <= p.lift_travel_m, "lift_initial_m",
            "must lie in [0, lift_travel_m]");
  v.material("body_material", p.body_material, "material of the robot");
}

namespace {

// The motion controller (seed 000 Sec. 3.2, the Arduino) and the drive physics of one robot.
class GroundRobotDrive {
 public:
  GroundRobotDrive(const GroundRobotParams& p, std::size_t base, btHingeConstraint* pan,
                   btSliderConstraint* lift, std::shared_ptr<GroundRobotPort> port)
      : p_(p), base_(base), pan_(pan), lift_(lift), port_(port) {}

  // A command clamped to [lo, hi]; a command outside counts a value_clamped warning.
  double clamped(World& world, const char* field, double value, double lo, double hi) const {
    const double inside = std::clamp(value, lo, hi);
    if (inside != value) {
      world.warnings().warn(warning_kind::kValueClamped,
                            "ground robot command " + std::string(field) + " = " +
                                format_number(value) + " is outside [" + format_number(lo) + ", " +
                                format_number(hi) + "]; clamped to " + format_number(inside));
    }
    return inside;
  }
  // A command clamped to [-limit, limit].
  double clamped(World& world, const char* field, double value, double limit) const {
    return clamped(world, field, value, -limit, limit);
  }

  void substep(World& world, double t_s, double h_s) {
    const GroundRobotCommand& cmd = port_->command;
    GroundRobotFeedback& fb = port_->feedback;
    btRigidBody* base = world.bullet_body(base_);

    // Encoders and limit switches.
    const double pan_limit = p_.turret_limit_deg * kPi / 180.0;
    // Bullet's hinge angle grows clockwise about the axis here; the encoder reads + left.
    const double angle = -pan_->getHingeAngle();
    lift_->calculateTransforms(lift_->getRigidBodyA().getCenterOfMassTransform(),
                               lift_->getRigidBodyB().getCenterOfMassTransform());
    const double height = lift_->getLinearPos();
    fb.stamp_s = t_s;
    fb.turret_angle_rad = angle;
    fb.lift_height_m = height;
    fb.turret_limit_left = angle >= pan_limit - 1e-3;
    fb.turret_limit_right = angle <= -pan_limit + 1e-3;
    fb.lift_limit_low = height <= 1e-3;
    fb.lift_limit_high = height >= p_.lift_travel_m - 1e-3;

    // Pan and lift: triangular profiles to the clamped targets; a pressed limit switch cuts
    // the motor in its direction.
    const double pan_target = clamped(world, "turret_angle_rad", cmd.turret_angle_rad, pan_limit);
    pan_speed_ = triangular_profile_velocity(
        angle, pan_speed_, pan_target,
        {p_.turret_max_rate_degps * kPi / 180.0, p_.turret_max_accel_degps2 * kPi / 180.0}, h_s);
    if ((fb.turret_limit_left && pan_speed_ > 0) || (fb.turret_limit_right && pan_speed_ < 0))
      pan_speed_ = 0.0;
    pan_->enableAngularMotor(true, static_cast<btScalar>(-pan_speed_),
                             static_cast<btScalar>(50.0 * h_s));
    const double lift_target =
        clamped(world, "lift_height_m", cmd.lift_height_m, 0.0, p_.lift_travel_m);
    lift_speed_ = triangular_profile_velocity(height, lift_speed_, lift_target,
                                              {p_.lift_max_speed_mps, p_.lift_max_accel_mps2}, h_s);
    if ((fb.lift_limit_high && lift_speed_ > 0) || (fb.lift_limit_low && lift_speed_ < 0))
      lift_speed_ = 0.0;
    lift_->setTargetLinMotorVelocity(static_cast<btScalar>(lift_speed_));

    // Base: speed and turn rate slewed at their acceleration limits, then split over the wheels.
    speed_ =
        slew_toward(speed_, clamped(world, "base_speed_mps", cmd.base_speed_mps, p_.max_speed_mps),
                    p_.max_accel_mps2, h_s);
    const double max_yaw_rate = p_.max_yaw_rate_degps * kPi / 180.0;
    yaw_rate_ = slew_toward(
        yaw_rate_, clamped(world, "base_yaw_rate_radps", cmd.base_yaw_rate_radps, max_yaw_rate),
        p_.max_yaw_accel_degps2 * kPi / 180.0, h_s);
    const double half_track = 0.5 * p_.wheel_track_m;
    const double wheel_speed[2] = {speed_ - yaw_rate_ * half_track,   // left
                                   speed_ + yaw_rate_ * half_track};  // right

    // Tyre forces at the two wheel contacts: traction toward the wheel's surface speed, and no
    // side slip, each limited by friction on half the robot's weight.
    const btTransform X = base->getCenterOfMassTransform();
    const btVector3 forward = X.getBasis().getColumn(0), left = X.getBasis().getColumn(1);
    const double weight = (p_.base_mass_kg + kTurretMass + kHeadMass) * 9.80665;
    const double grip = p_.wheel_friction * 0.5 * weight;
    double odo_speed = 0;
    for (int side = 0; side < 2; ++side) {
      const double y = side == 0 ? half_track : -half_track;
      const btVector3 r =
          X.getBasis() *
          btVector3(0, static_cast<btScalar>(y), static_cast<btScalar>(-0.5 * p_.base_size_m.z()));
      const btVector3 v = base->getLinearVelocity() + base->getAngularVelocity().cross(r);
      const double slip = wheel_speed[side] - v.dot(forward);
      const double f_long = std::clamp(kTractionStiffness * slip, -grip, grip);
      const double f_lat = std::clamp(-kTractionStiffness * v.dot(left), -grip, grip);
      base->applyForce(
          forward * static_cast<btScalar>(f_long) + left * static_cast<btScalar>(f_lat), r);
      odo_speed += 0.5 * wheel_speed[side];
    }
    // Wheel odometry (what the encoders integrate; slip makes it drift from the truth).
    fb.odometry_x_m += odo_speed * std::cos(fb.odometry_yaw_rad) * h_s;
    fb.odometry_y_m += odo_speed * std::sin(fb.odometry_yaw_rad) * h_s;
    fb.odometry_yaw_rad += (wheel_speed[1] - wheel_speed[0]) / p_.wheel_track_m * h_s;
    fb.base_speed_mps = odo_speed;
  }

 private:
  GroundRobotParams p_;
  std::size_t base_;
  btHingeConstraint* pan_;
  btSliderConstraint* lift_;
  std::shared_ptr<GroundRobotPort> port_;
  double pan_speed_ = 0, lift_speed_ = 0, speed_ = 0, yaw_rate_ = 0;
};

std::size_t add_part(World& world, const std::string& name, const ShapeSpec& shape, double mass,
                     const Eigen::Isometry3d& X_WB, const MaterialSpec& material,
                     const std::string& material_name, TriangleMesh visual) {
  const CollisionShape collision = make_collision_shape(shape, true, world);
  BodySpec body;
  body.name = name;
  body.shape = collision.shape;
  body.kind = BodyKind::kDynamic;
  body.mass_kg = mass;
  if (collision.inertia_per_kg_m2) body.inertia_kgm2 = *collision.inertia_per_kg_m2 * mass;
  body.X_WB = X_WB;
  body.material = material;
  body.material_name = material_name;
  body.visual_mesh = std::make_shared<const TriangleMesh>(std::move(visual));
  return world.add_body(std::move(body));
}

constexpr const char* kBase = "base";
constexpr const char* kTurret = "turret";
constexpr const char* kHead = "head";

// The PART names of the bodies build() adds, in build order (ModelType::parts).
std::vector<std::string> parts(const GroundRobotParams&) {
  return {kBase, kTurret, kHead};
}

void build(const EntitySpec& entity, const Scenario& scenario, World& world) {
  const GroundRobotParams& p = entity.params.get<GroundRobotParams>();
  const Eigen::Isometry3d X_WR =
      pose_from_xyz_rpy_deg(entity.pose.xyz_m, entity.pose.rpy_deg);  // footprint centre
  const MaterialSpec& material = scenario.materials.at(p.body_material);
  MaterialSpec skid = material;  // the base slides on frictionless skids; the tyres grip
  skid.friction = 0.0;

  ShapeSpec box;
  box.kind = ShapeSpec::Kind::kBox;
  box.size_m = p.base_size_m;
  const double base_z = 0.5 * p.base_size_m.z();
  const std::size_t base = add_part(world, entity.name + "/" + kBase, box, p.base_mass_kg,
                                    X_WR * Eigen::Translation3d(0, 0, base_z), skid,
                                    p.body_material, make_box_mesh(p.base_size_m));

  ShapeSpec disc;
  disc.kind = ShapeSpec::Kind::kCylinder;
  disc.radius_m = kTurretRadius;
  disc.length_m = kTurretHeight;
  const double turret_z = p.base_size_m.z() + 0.5 * kTurretHeight;
  const std::size_t turret =
      add_part(world, entity.name + "/" + kTurret, disc, kTurretMass,
               X_WR * Eigen::Translation3d(0, 0, turret_z), material, p.body_material,
               make_cylinder_mesh(kTurretRadius, kTurretHeight, 24));

  ShapeSpec head_box;
  head_box.kind = ShapeSpec::Kind::kBox;
  head_box.size_m = kHeadSize;
  const double head_low_z =
      p.base_size_m.z() + kTurretHeight + p.lift_min_height_m + 0.5 * kHeadSize.z();
  const std::size_t head =
      add_part(world, entity.name + "/" + kHead, head_box, kHeadMass,
               X_WR * Eigen::Translation3d(0, 0, head_low_z + p.lift_initial_m), material,
               p.body_material, make_box_mesh(kHeadSize));

  btRigidBody* b = world.bullet_body(base);
  btRigidBody* t = world.bullet_body(turret);
  btRigidBody* h = world.bullet_body(head);
  for (btRigidBody* body : {b, t, h}) body->setActivationState(DISABLE_DEACTIVATION);

  // Pan: a hinge about the base's z axis; the hard stops sit 2 deg beyond the limit switches.
  auto pan = std::make_unique<btHingeConstraint>(
      *b, *t, btVector3(0, 0, static_cast<btScalar>(base_z)),
      btVector3(0, 0, static_cast<btScalar>(-0.5 * kTurretHeight)), btVector3(0, 0, 1),
      btVector3(0, 0, 1));
  const double stop = (p.turret_limit_deg + 2.0) * kPi / 180.0;
  pan->setLimit(static_cast<btScalar>(-stop), static_cast<btScalar>(stop));
  btHingeConstraint* pan_raw = pan.get();
  world.add_constraint(std::move(pan), true);

  // Lift: a slider along the turret's z axis (Bullet sliders move along their frames' x axes).
  btTransform in_turret, in_head;
  const btQuaternion x_to_z(btVector3(0, 1, 0), static_cast<btScalar>(-kPi / 2));
  in_turret.setIdentity();
  in_turret.setRotation(x_to_z);
  in_turret.setOrigin(btVector3(0, 0, static_cast<btScalar>(head_low_z - turret_z)));
  in_head.setIdentity();
  in_head.setRotation(x_to_z);
  auto lift = std::make_unique<btSliderConstraint>(*t, *h, in_turret, in_head, true);
  lift->setLowerLinLimit(0);
  lift->setUpperLinLimit(static_cast<btScalar>(p.lift_travel_m));
  lift->setLowerAngLimit(0);
  lift->setUpperAngLimit(0);
  lift->setPoweredLinMotor(true);
  lift->setMaxLinMotorForce(400);
  lift->setTargetLinMotorVelocity(0);
  btSliderConstraint* lift_raw = lift.get();
  world.add_constraint(std::move(lift), true);

  auto port = std::make_shared<GroundRobotPort>();
  port->command.lift_height_m = p.lift_initial_m;
  port->feedback.lift_height_m = p.lift_initial_m;
  world.set_port(entity.name, port);
  auto drive = std::make_shared<GroundRobotDrive>(p, base, pan_raw, lift_raw, port);
  world.add_substep_callback(
      [drive](World& w, double t_s, double h_s) { drive->substep(w, t_s, h_s); });
}

}  // namespace

ModelType ground_robot_model_type() {
  ModelType type;
  type.name = "ground_robot";
  type.description =
      "seed 000 Fig. 9-11 robot: differential-drive base, +-90 deg turret, 0.508 m scissor lift";
  declare_params<GroundRobotParams>(type);
  type.build = build;
  type.parts = [](const ParamSet& params) { return parts(params.get<GroundRobotParams>()); };
  return type;
}

}  // namespace vtr
