#include "models/c12_receiver.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>

#include "engine/collision_shape.h"
#include "engine/input_error.h"
#include "engine/mesh.h"
#include "engine/rotation.h"
#include "engine/world.h"
#include "models/scripted_part.h"
#include "models/tanker.h"

namespace vtr {
namespace {

constexpr double kMaxStopsPerLeg = 10000;

}  // namespace

void visit_params(ParamVisitor& v, C12ReceiverParams& p) {
  v.entity("tanker", p.tanker, {"tanker"},
           "the tanker entity (defined above this one) whose body frame the offsets use");
  v.vector3("start_xyz_m", p.start_xyz_m, "m",
            "where the receiver's IMU starts, tanker body frame (x forward, y left, z up)");
  v.vector3("contact_xyz_m", p.contact_xyz_m, "m",
            "where the closure ends (contact position), tanker body frame; unused by the "
            "out_and_back, stops and yawing approaches");
  v.number("closure_speed_mps", p.closure_speed_mps, "m/s",
           "speed along every straight leg (closure: start -> contact); seed 002 Sec. 1.3 "
           "assumes < 2 m/s relative to the tanker (an assumption, not a bound)")
      .within(0, 50, true, false);
  v.number("hold_s", p.hold_s, "s", "held at start_xyz_m this long before moving").at_least(0);
  v.choice("approach", p.approach, {"closure", "out_and_back", "stops", "yawing"},
           "closure: start -> contact, stay; seed 002 Sec. 3.8: out_and_back: start -> turn -> "
           "start, stay; stops: the same, pausing stop_s every stop_spacing_m of each leg and at "
           "the turn; yawing: out_and_back with a yaw weave");
  v.vector3("turn_xyz_m", p.turn_xyz_m, "m",
            "where out_and_back, stops and yawing turn back to start_xyz_m, tanker body frame; "
            "must differ from start_xyz_m");
  v.number("stop_s", p.stop_s, "s",
           "stops: pause at each reference point (the turn included, the final start not)")
      .at_least(0);
  v.number("stop_spacing_m", p.stop_spacing_m, "m",
           "stops: reference points every this much travel along each leg, from its start "
           "(closer than 1e-9 m to the leg's end: merged with it; at most 10000 stops per leg)")
      .above(0);
  v.number("yaw_amplitude_deg", p.yaw_amplitude_deg, "deg",
           "yawing: weave amplitude about the IMU relative to the tanker's attitude (2 = seed "
           "002 Sec. 1.3's attitude limit)")
      .within(0, 45);
  v.number("yaw_period_s", p.yaw_period_s, "s",
           "yawing: weave period; yaw = A sin(2 pi (t - hold_s) / T) for the whole run (also in "
           "the hold and after the return)")
      .above(0);
  v.material("airframe_material", p.airframe_material, "fuselage, wing, fin and stabiliser");
  v.material("engine_material", p.engine_material, "the nacelles and spinners (warm in IR)");
  v.material("exhaust_material", p.exhaust_material, "the four exhaust stacks (hot in IR)");
  const bool out_and_back = p.approach != "closure";
  v.require(!out_and_back || p.turn_xyz_m != p.start_xyz_m, "turn_xyz_m",
            "must differ from start_xyz_m for approach " + p.approach);
  v.require(!out_and_back || p.approach != "stops" ||
                (p.turn_xyz_m - p.start_xyz_m).norm() / p.stop_spacing_m <= kMaxStopsPerLeg,
            "stop_spacing_m", "gives more than 10000 stops per leg");
}

double c12_contact_time_s(const C12ReceiverParams& p) {
  return p.hold_s + (p.contact_xyz_m - p.start_xyz_m).norm() / p.closure_speed_mps;
}

std::vector<C12PathCorner> c12_approach_path(const C12ReceiverParams& p) {
  std::vector<C12PathCorner> path{{0.0, p.start_xyz_m}};
  if (p.approach == "closure") {
    if ((p.contact_xyz_m - p.start_xyz_m).norm() == 0.0) return path;
    if (p.hold_s > 0) path.push_back({p.hold_s, p.start_xyz_m});
    path.push_back({c12_contact_time_s(p), p.contact_xyz_m});
    return path;
  }
  if (p.hold_s > 0) path.push_back({p.hold_s, p.start_xyz_m});
  const double length = (p.turn_xyz_m - p.start_xyz_m).norm();
  if (length == 0.0) return path;
  const bool stops = p.approach == "stops";
  std::size_t stops_so_far = 0;
  // Times from the distance travelled and the stops so far (no running sum to drift).
  const auto time_at = [&](double travelled_m) {
    return p.hold_s + travelled_m / p.closure_speed_mps +
           static_cast<double>(stops_so_far) * p.stop_s;
  };
  const auto stop_at = [&](double travelled_m, const Eigen::Vector3d& xyz) {
    const double t = time_at(travelled_m);
    path.push_back({t, xyz});
    if (p.stop_s > 0) path.push_back({t + p.stop_s, xyz});
    ++stops_so_far;
  };
  // Stops every stop_spacing_m of a leg from its start; one within 1e-9 m of its end merges.
  const auto leg_stops = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                             double before_m) {
    if (!stops) return;
    for (std::size_t k = 1;; ++k) {
      const double d = static_cast<double>(k) * p.stop_spacing_m;
      if (d >= length - 1e-9) break;
      stop_at(before_m + d, from + (to - from) * (d / length));
    }
  };
  leg_stops(p.start_xyz_m, p.turn_xyz_m, 0.0);
  if (stops)
    stop_at(length, p.turn_xyz_m);
  else
    path.push_back({time_at(length), p.turn_xyz_m});
  leg_stops(p.turn_xyz_m, p.start_xyz_m, length);
  path.push_back({time_at(2 * length), p.start_xyz_m});
  return path;
}

double c12_approach_end_time_s(const C12ReceiverParams& p) {
  if (p.approach == "closure") return c12_contact_time_s(p);
  return c12_approach_path(p).back().t_s;
}

namespace {

// Roll, pitch, yaw (R = Rz Ry Rx) of a rotation, degrees.
Eigen::Vector3d rpy_deg_of(const Eigen::Matrix3d& R) {
  return {rad_to_deg(std::atan2(R(2, 1), R(2, 2))),
          rad_to_deg(std::asin(std::clamp(-R(2, 0), -1.0, 1.0))),
          rad_to_deg(std::atan2(R(1, 0), R(0, 0)))};
}

// Hold at the start, close along a straight line at constant speed, stay at contact; the
// attitude is the tanker's throughout.
MotionSpec closure_motion(const C12ReceiverParams& p, const Eigen::Isometry3d& X_WT) {
  const Eigen::Vector3d rpy = rpy_deg_of(X_WT.linear());
  const Eigen::Vector3d start_W = X_WT * p.start_xyz_m;
  MotionSpec motion;
  motion.waypoints.push_back({0.0, start_W, rpy});
  if ((p.contact_xyz_m - p.start_xyz_m).norm() == 0.0) return motion;
  if (p.hold_s > 0) motion.waypoints.push_back({p.hold_s, start_W, rpy});
  motion.waypoints.push_back({c12_contact_time_s(p), X_WT * p.contact_xyz_m, rpy});
  return motion;
}

// Seed 002 Sec. 3.8's approaches: the path's corners at the tanker's attitude, and for yawing a
// yaw sinusoid (a body-frame offset about the IMU, engine/motion.cc) timed from the end of the
// hold: yaw = A sin(2 pi (t - hold_s) / T). Sinusoids run for the whole run.
MotionSpec out_and_back_motion(const C12ReceiverParams& p, const Eigen::Isometry3d& X_WT) {
  const Eigen::Vector3d rpy = rpy_deg_of(X_WT.linear());
  MotionSpec motion;
  for (const C12PathCorner& corner : c12_approach_path(p))
    motion.waypoints.push_back({corner.t_s, X_WT * corner.xyz_m, rpy});
  if (p.approach == "yawing" && p.yaw_amplitude_deg > 0) {
    SinusoidSpec yaw;
    yaw.axis = SinusoidSpec::Axis::kYaw;
    yaw.amplitude = p.yaw_amplitude_deg;
    yaw.frequency_hz = 1.0 / p.yaw_period_s;
    yaw.phase_deg = -360.0 * std::fmod(p.hold_s / p.yaw_period_s, 1.0);
    motion.sinusoids.push_back(yaw);
  }
  return motion;
}

void add_part(World& world, const EntitySpec& entity, const std::string& part,
              const std::string& asset, const std::string& material, const MotionSpec& motion,
              const Scenario& scenario) {
  auto mesh = std::make_shared<TriangleMesh>(load_mesh_file(
      "shipped:models/assets/" + asset, Eigen::Vector3d::Ones(), "entities." + entity.name));
  ShapeSpec shape;
  shape.kind = ShapeSpec::Kind::kMesh;
  shape.mesh = mesh;
  add_scripted_part(world, entity.name + "/" + part,
                    make_collision_shape(shape, false, world).shape, std::move(mesh), material,
                    entity, motion, scenario);
}

constexpr const char* kAirframe = "airframe";
constexpr const char* kNacelles = "nacelles";
constexpr const char* kExhausts = "exhausts";

// The PART names of the bodies build() adds, in build order (ModelType::parts).
std::vector<std::string> parts(const C12ReceiverParams&) {
  return {kAirframe, kNacelles, kExhausts};
}

void build(const EntitySpec& entity, const Scenario& scenario, World& world) {
  const C12ReceiverParams& p = entity.params.get<C12ReceiverParams>();
  const auto tanker = world.port<TankerPort>(p.tanker);
  if (tanker == nullptr)
    throw RunFailure("entity '" + entity.name + "': tanker '" + p.tanker + "' is not built");
  const Eigen::Isometry3d X_WT = world.state(tanker->body).pose();
  const MotionSpec motion =
      p.approach == "closure" ? closure_motion(p, X_WT) : out_and_back_motion(p, X_WT);
  add_part(world, entity, kAirframe, "c12_receiver.gltf", p.airframe_material, motion, scenario);
  add_part(world, entity, kNacelles, "c12_receiver_nacelles.gltf", p.engine_material, motion,
           scenario);
  add_part(world, entity, kExhausts, "c12_receiver_exhausts.gltf", p.exhaust_material, motion,
           scenario);
}

}  // namespace

ModelType c12_receiver_model_type() {
  ModelType type;
  type.name = "c12_receiver";
  type.description =
      "C-12 twin turboprop (glTF, 16.16 m span) closing on a tanker along a scripted line, or "
      "flying seed 002 Sec. 3.8's out-and-back approaches";
  declare_params<C12ReceiverParams>(type);
  type.build = build;
  type.parts = [](const ParamSet& params) { return parts(params.get<C12ReceiverParams>()); };
  return type;
}

}  // namespace vtr
