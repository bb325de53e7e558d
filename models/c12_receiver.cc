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

void visit_params(ParamVisitor& v, C12ReceiverParams& p) {
  v.entity("tanker", p.tanker, {"tanker"},
           "the tanker entity (defined above this one) whose body frame the offsets use");
  v.vector3("start_xyz_m", p.start_xyz_m, "m",
            "where the receiver's IMU starts, tanker body frame (x forward, y left, z up)");
  v.vector3("contact_xyz_m", p.contact_xyz_m, "m",
            "where the closure ends (contact position), tanker body frame");
  v.number("closure_speed_mps", p.closure_speed_mps, "m/s",
           "speed along the straight start -> contact line")
      .within(0, 50, true, false);
  v.number("hold_s", p.hold_s, "s", "held at start_xyz_m this long before closing").at_least(0);
  v.material("airframe_material", p.airframe_material, "fuselage, wing, fin and stabiliser");
  v.material("engine_material", p.engine_material, "the nacelles and spinners (warm in IR)");
  v.material("exhaust_material", p.exhaust_material, "the four exhaust stacks (hot in IR)");
}

double c12_contact_time_s(const C12ReceiverParams& p) {
  return p.hold_s + (p.contact_xyz_m - p.start_xyz_m).norm() / p.closure_speed_mps;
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

void build(const EntitySpec& entity, const Scenario& scenario, World& world) {
  const C12ReceiverParams& p = entity.params.get<C12ReceiverParams>();
  const auto tanker = world.port<TankerPort>(p.tanker);
  if (tanker == nullptr)
    throw RunFailure("entity '" + entity.name + "': tanker '" + p.tanker + "' is not built");
  const MotionSpec motion = closure_motion(p, world.state(tanker->body).pose());
  add_part(world, entity, "airframe", "c12_receiver.gltf", p.airframe_material, motion, scenario);
  add_part(world, entity, "nacelles", "c12_receiver_nacelles.gltf", p.engine_material, motion,
           scenario);
  add_part(world, entity, "exhausts", "c12_receiver_exhausts.gltf", p.exhaust_material, motion,
           scenario);
}

}  // namespace

ModelType c12_receiver_model_type() {
  ModelType type;
  type.name = "c12_receiver";
  type.description =
      "C-12 twin turboprop (glTF, 16.16 m span) closing on a tanker along a scripted line";
  declare_params<C12ReceiverParams>(type);
  type.build = build;
  return type;
}

}  // namespace vtr
