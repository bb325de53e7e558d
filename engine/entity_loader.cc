#include "engine/entity_loader.h"

#include <algorithm>
#include <filesystem>

#include "engine/did_you_mean.h"
#include "engine/scenario_loader.h"
#include "engine/shipped_files.h"

namespace vtr {
namespace {

void check_positive(const ConfigNode& node, const std::string& key, double value) {
  node.check(value > 0.0, key, "must be > 0, got " + std::to_string(value));
}

ShapeSpec load_shape(const ConfigNode& node, const std::string& base_dir) {
  node.expect_map();
  const auto entries = node.entries();
  const std::vector<std::string> kinds = {"box", "sphere", "cylinder", "annulus", "plane", "mesh"};
  if (entries.size() != 1) {
    node.fail(
        "expected exactly one shape kind, one of: box, sphere, cylinder, annulus, plane, mesh");
  }
  const auto& [kind_name, body] = entries.front();
  ShapeSpec shape;
  body.expect_map();
  if (kind_name == "box") {
    shape.kind = ShapeSpec::Kind::kBox;
    shape.size_m = body.require<Eigen::Vector3d>("size_m");
    body.check(shape.size_m.minCoeff() > 0.0, "size_m", "every edge length must be > 0");
  } else if (kind_name == "sphere") {
    shape.kind = ShapeSpec::Kind::kSphere;
    shape.radius_m = body.require<double>("radius_m");
    check_positive(body, "radius_m", shape.radius_m);
  } else if (kind_name == "cylinder") {
    shape.kind = ShapeSpec::Kind::kCylinder;
    shape.radius_m = body.require<double>("radius_m");
    shape.length_m = body.require<double>("length_m");
    check_positive(body, "radius_m", shape.radius_m);
    check_positive(body, "length_m", shape.length_m);
  } else if (kind_name == "annulus") {
    shape.kind = ShapeSpec::Kind::kAnnulus;
    shape.inner_radius_m = body.require<double>("inner_radius_m");
    shape.outer_radius_m = body.require<double>("outer_radius_m");
    shape.thickness_m = body.require<double>("thickness_m");
    check_positive(body, "inner_radius_m", shape.inner_radius_m);
    check_positive(body, "outer_radius_m", shape.outer_radius_m);
    check_positive(body, "thickness_m", shape.thickness_m);
    body.check(shape.inner_radius_m < shape.outer_radius_m, "inner_radius_m",
               "inner_radius_m must be smaller than outer_radius_m (" +
                   std::to_string(shape.outer_radius_m) + ")");
  } else if (kind_name == "plane") {
    shape.kind = ShapeSpec::Kind::kPlane;
  } else if (kind_name == "mesh") {
    shape.kind = ShapeSpec::Kind::kMesh;
    const std::string file = body.require<std::string>("file");
    if (body.has("scale") && body.child("scale").yaml().IsScalar()) {
      const double s = body.require<double>("scale");
      check_positive(body, "scale", s);
      shape.mesh_scale = Eigen::Vector3d::Constant(s);
    } else {
      shape.mesh_scale = body.get<Eigen::Vector3d>("scale", Eigen::Vector3d::Ones());
      body.check(shape.mesh_scale.minCoeff() > 0.0, "scale", "every scale factor must be > 0");
    }
    if (is_shipped_path(file)) {
      shape.mesh_file =
          resolve_shipped_path(std::string(kShippedPrefix), file.substr(kShippedPrefix.size()));
      if (shape.mesh_file.empty()) body.child("file").fail("not a shipped file's path: " + file);
    } else if (is_shipped_path(base_dir) && std::filesystem::path(file).is_relative()) {
      // A shipped scenario's relative path names a shipped file (vtr needs no source tree).
      shape.mesh_file = resolve_shipped_path(base_dir, file);
      if (shape.mesh_file.empty())
        body.child("file").fail("climbs out of the shipped files: " + file);
    } else {
      std::filesystem::path path(file);
      if (path.is_relative()) path = std::filesystem::path(base_dir) / path;
      shape.mesh_file = std::filesystem::absolute(path).lexically_normal().string();
    }
    try {
      shape.mesh = std::make_shared<const TriangleMesh>(
          load_mesh_file(shape.mesh_file, shape.mesh_scale, body.child_path("file")));
    } catch (const InputError& e) {
      body.child("file").fail(e.message() + ": " + shape.mesh_file);
    }
  } else {
    node.child_or_null(kind_name).fail(
        "unknown shape kind '" + kind_name + "'" + did_you_mean(kind_name, kinds) +
        "; expected one of: box, sphere, cylinder, annulus, plane, mesh");
  }
  body.reject_unknown_keys();
  return shape;
}

MotionSpec load_motion(const ConfigNode& node) {
  node.expect_map();
  MotionSpec motion;
  if (node.has("interpolation")) {
    const std::string interp = parse_choice(node.child("interpolation"), {"linear", "cubic"});
    motion.interpolation =
        interp == "cubic" ? MotionSpec::Interpolation::kCubic : MotionSpec::Interpolation::kLinear;
  }
  for (const ConfigNode& item : node.child_or_null("waypoints").items()) {
    item.expect_map();
    WaypointSpec w;
    w.t_s = item.require<double>("t_s");
    item.check(w.t_s >= 0.0, "t_s", "must be >= 0");
    if (!motion.waypoints.empty()) {
      item.check(w.t_s > motion.waypoints.back().t_s, "t_s",
                 "waypoint times must increase strictly (previous t_s = " +
                     std::to_string(motion.waypoints.back().t_s) + ")");
    }
    w.xyz_m = item.require<Eigen::Vector3d>("xyz_m");
    w.rpy_deg = item.get<Eigen::Vector3d>("rpy_deg", Eigen::Vector3d::Zero());
    item.reject_unknown_keys();
    motion.waypoints.push_back(w);
  }
  for (const ConfigNode& item : node.child_or_null("sinusoids").items()) {
    item.expect_map();
    SinusoidSpec s;
    const std::string axis =
        parse_choice(item.child("axis"), {"x", "y", "z", "roll", "pitch", "yaw"});
    const std::vector<std::string> axes = {"x", "y", "z", "roll", "pitch", "yaw"};
    s.axis =
        static_cast<SinusoidSpec::Axis>(std::find(axes.begin(), axes.end(), axis) - axes.begin());
    const bool angular = s.axis >= SinusoidSpec::Axis::kRoll;
    const std::string amplitude_key = angular ? "amplitude_deg" : "amplitude_m";
    s.amplitude = item.require<double>(amplitude_key);
    item.check(s.amplitude >= 0.0, amplitude_key, "must be >= 0");
    s.frequency_hz = item.require<double>("frequency_hz");
    item.check(s.frequency_hz >= 0.0, "frequency_hz", "must be >= 0");
    s.phase_deg = item.get<double>("phase_deg", 0.0);
    item.reject_unknown_keys();
    motion.sinusoids.push_back(s);
  }
  node.reject_unknown_keys();
  return motion;
}

}  // namespace

PoseSpec load_pose(const ConfigNode& node) {
  node.expect_map();
  PoseSpec pose;
  pose.xyz_m = node.get<Eigen::Vector3d>("xyz_m", Eigen::Vector3d::Zero());
  pose.rpy_deg = node.get<Eigen::Vector3d>("rpy_deg", Eigen::Vector3d::Zero());
  node.reject_unknown_keys();
  return pose;
}

void require_material(const ConfigNode& node, const std::string& key, const std::string& name,
                      const Scenario& scenario) {
  if (scenario.materials.count(name)) return;
  std::vector<std::string> names;
  for (const auto& [material, unused] : scenario.materials) names.push_back(material);
  node.child(key).fail("unknown material '" + name + "'" + did_you_mean(name, names) +
                       "; define it under 'materials'");
}

void check_identifier(const ConfigNode& item, const std::string& key, const std::string& name) {
  const bool ok = !name.empty() && name.find_first_not_of(
                                       "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                       "0123456789_-") == std::string::npos;
  const std::string message =
      "names may hold only letters, digits, '_' and '-', got '" + name + "'";
  if (key.empty()) {
    if (!ok) item.fail(message);
  } else {
    item.check(ok, key, message);
  }
}

void load_entity(const ConfigNode& item, const std::string& base_dir, const Extensions& extensions,
                 Scenario& scenario) {
  item.expect_map();
  EntitySpec entity;
  entity.name = item.require<std::string>("name");
  check_identifier(item, "name", entity.name);
  const bool has_shape = item.has("shape");
  const bool has_model = item.has("model");
  if (has_shape == has_model) item.fail("an entity needs exactly one of 'shape' or 'model'");
  entity.pose = load_pose(item.child_or_null("pose"));
  entity.material = item.get<std::string>("material", "default");
  require_material(item, "material", entity.material, scenario);
  if (has_model) {
    entity.model = item.require<std::string>("model");
    const ModelType* type = extensions.models.find(entity.model);
    if (type == nullptr) {
      const auto names = extensions.models.names();
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      item.child("model").fail("unknown model '" + entity.model + "'" +
                               did_you_mean(entity.model, names) +
                               "; built-in models: " + (known.empty() ? "(none)" : known));
    }
    for (const char* key : {"mass_kg", "velocity", "motion"}) {
      if (item.has(key)) {
        item.child(key).fail(
            std::string("'") + key +
            "' is not used by model entities; the model's settings go under params");
      }
    }
    const ConfigNode params = item.child_or_null("params");
    params.expect_map();
    entity.params = type->resolve_params(params, scenario);
    if (type->parts) entity.parts = type->parts(entity.params);
  } else {
    entity.shape = load_shape(item.child("shape"), base_dir);
    entity.mass_kg = item.get<double>("mass_kg", 0.0);
    item.check(entity.mass_kg >= 0.0, "mass_kg", "must be >= 0 (0 = static)");
    if (item.has("velocity")) {
      const ConfigNode velocity = item.child("velocity");
      velocity.expect_map();
      entity.linear_velocity_mps =
          velocity.get<Eigen::Vector3d>("linear_mps", Eigen::Vector3d::Zero());
      entity.angular_velocity_radps =
          velocity.get<Eigen::Vector3d>("angular_radps", Eigen::Vector3d::Zero());
      velocity.reject_unknown_keys();
    }
    if (item.has("motion")) entity.motion = load_motion(item.child("motion"));
    if (item.has("params")) item.child("params").fail("'params' belongs to model entities only");
    const bool moving =
        entity.linear_velocity_mps.squaredNorm() + entity.angular_velocity_radps.squaredNorm() > 0;
    if (entity.shape->kind == ShapeSpec::Kind::kPlane) {
      item.check(entity.mass_kg == 0.0, "mass_kg", "a plane is always static: mass_kg must be 0");
      if (entity.motion) item.child("motion").fail("a plane is infinite and cannot be scripted");
    }
    if (entity.motion) {
      item.check(entity.mass_kg == 0.0, "mass_kg",
                 "a scripted (motion) entity is kinematic: mass_kg must be 0");
      item.check(!moving, "velocity", "a scripted entity's velocity comes from its motion");
    } else if (entity.mass_kg == 0.0) {
      item.check(!moving, "velocity", "a static entity (mass_kg 0) cannot have a velocity");
    }
  }
  item.reject_unknown_keys();
  scenario.entities.push_back(std::move(entity));
}

}  // namespace vtr
