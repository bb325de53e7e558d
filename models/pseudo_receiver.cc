#include "models/pseudo_receiver.h"

#include <btBulletDynamicsCommon.h>

#include <cmath>

#include "engine/bullet_convert.h"
#include "engine/collision_shape.h"
#include "engine/mesh_primitives.h"
#include "engine/rotation.h"
#include "engine/world.h"
#include "interfaces/units.h"
#include "models/scripted_part.h"

namespace vtr {

void visit_params(ParamVisitor& v, PseudoReceiverParams& p) {
  v.number("wingspan_m", p.wingspan_m, "m", "pseudo wing span (seed 003 Eq. 7)").within(0.1, 20);
  v.number("wing_chord_m", p.wing_chord_m, "m", "wing chord").within(0.05, 5);
  v.number("wing_angle_deg", p.wing_angle_deg, "deg", "wing pitched up by this").within(-60, 60);
  v.number("body_length_m", p.body_length_m, "m", "pseudo body board along x").within(0.1, 20);
  v.number("body_height_m", p.body_height_m, "m", "pseudo body board height").within(0.05, 5);
  v.number("platform_height_m", p.platform_height_m, "m",
           "platform top (the IMU) above the wagon's wheels")
      .within(0.5, 5);
  v.material("pattern_material", p.pattern_material, "body and wing (a random_shapes pattern)");
  v.material("frame_material", p.frame_material, "wagon, pipes and platform");
  v.material("engine_material", p.engine_material, "warm engine block (IR)");
  v.material("exhaust_material", p.exhaust_material, "hot exhaust (IR)");
  v.choice("direction", p.direction, {"forward", "reverse"},
           "drive along the receiver's +x (forward) or -x (reverse)");
  v.number("approach_distance_m", p.approach_distance_m, "m", "distance driven; 0 = parked")
      .within(0, 1000);
  v.number("approach_speed_mps", p.approach_speed_mps, "m/s", "driving speed").within(0.01, 20);
  v.number("start_delay_s", p.start_delay_s, "s", "parked this long before driving").at_least(0);
  v.number("yaw_amplitude_deg", p.yaw_amplitude_deg, "deg", "yaw weave amplitude while driving")
      .within(0, 45);
  v.number("yaw_rate_hz", p.yaw_rate_hz, "Hz", "yaw weave frequency").above(0);
}

namespace {

Eigen::Isometry3d placed(const Eigen::Vector3d& xyz, double pitch_rad = 0.0) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  X.translation() = xyz;
  return X;
}

// A part: its mesh and a matching compound collision shape of boxes / cylinders.
struct Part {
  std::shared_ptr<TriangleMesh> mesh = std::make_shared<TriangleMesh>();
  std::unique_ptr<btCompoundShape> shape = std::make_unique<btCompoundShape>();
  void box(const Eigen::Vector3d& size, const Eigen::Isometry3d& X, World& world) {
    ShapeSpec s;
    s.kind = ShapeSpec::Kind::kBox;
    s.size_m = size;
    append_mesh(*mesh, make_box_mesh(size), X);
    shape->addChildShape(to_bt(X), make_collision_shape(s, false, world).shape);
  }
  void cylinder(double radius, double length, const Eigen::Isometry3d& X, World& world) {
    ShapeSpec s;
    s.kind = ShapeSpec::Kind::kCylinder;
    s.radius_m = radius;
    s.length_m = length;
    append_mesh(*mesh, make_cylinder_mesh(radius, length, 16), X);
    shape->addChildShape(to_bt(X), make_collision_shape(s, false, world).shape);
  }
};

MotionSpec approach_motion(const PseudoReceiverParams& p, const EntitySpec& entity) {
  MotionSpec motion;
  const Eigen::Matrix3d R = quaternion_from_rpy_deg(entity.pose.rpy_deg).toRotationMatrix();
  const double sign = p.direction == "forward" ? 1.0 : -1.0;
  const Eigen::Vector3d end =
      entity.pose.xyz_m + R * Eigen::Vector3d(sign * p.approach_distance_m, 0, 0);
  const double drive_s = p.approach_distance_m / p.approach_speed_mps;
  motion.waypoints = {{p.start_delay_s, entity.pose.xyz_m, entity.pose.rpy_deg},
                      {p.start_delay_s + drive_s, end, entity.pose.rpy_deg}};
  if (p.yaw_amplitude_deg > 0) {
    SinusoidSpec yaw;
    yaw.axis = SinusoidSpec::Axis::kYaw;
    yaw.amplitude = p.yaw_amplitude_deg;
    yaw.frequency_hz = p.yaw_rate_hz;
    motion.sinusoids.push_back(yaw);
  }
  return motion;
}

constexpr const char* kAirframe = "airframe";
constexpr const char* kFrame = "frame";
constexpr const char* kEngine = "engine";
constexpr const char* kExhaust = "exhaust";

// The PART names of the bodies build() adds, in build order (ModelType::parts).
std::vector<std::string> parts(const PseudoReceiverParams&) {
  return {kAirframe, kFrame, kEngine, kExhaust};
}

void build(const EntitySpec& entity, const Scenario& scenario, World& world) {
  const PseudoReceiverParams& p = entity.params.get<PseudoReceiverParams>();
  const double h = p.platform_height_m;  // the IMU sits on the platform: entity origin
  // Airframe: the body board standing on the platform and the wing across its front half.
  Part airframe;
  airframe.box({p.body_length_m, 0.04, p.body_height_m},
               placed({0, 0, 0.5 * p.body_height_m + 0.03}), world);
  airframe.box(
      {p.wing_chord_m, p.wingspan_m, 0.03},
      placed({0.15 * p.body_length_m, 0, p.body_height_m + 0.05}, -p.wing_angle_deg * kPi / 180),
      world);
  // Frame: platform, four pipes down to the wagon, the wagon, and the IMU box at the origin.
  Part frame;
  frame.box({1.2, 0.8, 0.04}, placed({0, 0, -0.02}), world);
  for (const double x : {-0.5, 0.5})
    for (const double y : {-0.3, 0.3})
      frame.cylinder(0.025, h - 0.6, placed({x, y, -0.5 * (h - 0.6) - 0.04}), world);
  frame.box({1.3, 0.8, 0.35}, placed({0, 0, -h + 0.4}), world);
  frame.box({0.12, 0.1, 0.06}, placed({0, 0.25, 0.03}), world);
  // Warm parts: the engine block on the nose and the exhaust pipe at the tail.
  Part engine;
  engine.box({0.25, 0.2, 0.2}, placed({0.5 * p.body_length_m + 0.125, 0, 0.15}), world);
  Part exhaust;
  exhaust.cylinder(0.05, 0.3, placed({-0.5 * p.body_length_m - 0.15, 0, 0.2}, kPi / 2), world);

  const MotionSpec motion = approach_motion(p, entity);
  const auto add = [&](const std::string& part, Part& piece, const std::string& material) {
    add_scripted_part(world, entity.name + "/" + part, world.own_shape(std::move(piece.shape)),
                      piece.mesh, material, entity, motion, scenario);
  };
  add(kAirframe, airframe, p.pattern_material);
  add(kFrame, frame, p.frame_material);
  add(kEngine, engine, p.engine_material);
  add(kExhaust, exhaust, p.exhaust_material);
}

}  // namespace

ModelType pseudo_receiver_model_type() {
  ModelType type;
  type.name = "pseudo_receiver";
  type.description =
      "seed 003's ground target: wagon, platform, patterned body and 1.842 m wing, warm engine";
  declare_params<PseudoReceiverParams>(type);
  type.build = build;
  type.parts = [](const ParamSet& params) { return parts(params.get<PseudoReceiverParams>()); };
  return type;
}

}  // namespace vtr
