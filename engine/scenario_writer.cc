#include "engine/scenario_writer.h"

#include "engine/number_format.h"

namespace vtr {
namespace {

void emit_vector(YAML::Emitter& out, const Eigen::Vector3d& v) {
  out << YAML::Flow << YAML::BeginSeq << format_number(v.x()) << format_number(v.y())
      << format_number(v.z()) << YAML::EndSeq;
}

void emit_pose(YAML::Emitter& out, const PoseSpec& pose) {
  out << YAML::Key << "pose" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "xyz_m" << YAML::Value;
  emit_vector(out, pose.xyz_m);
  out << YAML::Key << "rpy_deg" << YAML::Value;
  emit_vector(out, pose.rpy_deg);
  out << YAML::EndMap;
}

void emit_shape(YAML::Emitter& out, const ShapeSpec& shape) {
  out << YAML::Key << "shape" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << shape_kind_name(shape.kind) << YAML::Value << YAML::BeginMap;
  switch (shape.kind) {
    case ShapeSpec::Kind::kBox:
      out << YAML::Key << "size_m" << YAML::Value;
      emit_vector(out, shape.size_m);
      break;
    case ShapeSpec::Kind::kSphere:
      out << YAML::Key << "radius_m" << YAML::Value << format_number(shape.radius_m);
      break;
    case ShapeSpec::Kind::kCylinder:
      out << YAML::Key << "radius_m" << YAML::Value << format_number(shape.radius_m);
      out << YAML::Key << "length_m" << YAML::Value << format_number(shape.length_m);
      break;
    case ShapeSpec::Kind::kAnnulus:
      out << YAML::Key << "inner_radius_m" << YAML::Value << format_number(shape.inner_radius_m);
      out << YAML::Key << "outer_radius_m" << YAML::Value << format_number(shape.outer_radius_m);
      out << YAML::Key << "thickness_m" << YAML::Value << format_number(shape.thickness_m);
      break;
    case ShapeSpec::Kind::kPlane:
      break;
    case ShapeSpec::Kind::kMesh:
      out << YAML::Key << "file" << YAML::Value << YAML::DoubleQuoted << shape.mesh_file;
      out << YAML::Key << "scale" << YAML::Value;
      emit_vector(out, shape.mesh_scale);
      break;
  }
  out << YAML::EndMap << YAML::EndMap;
}

void emit_motion(YAML::Emitter& out, const MotionSpec& motion) {
  out << YAML::Key << "motion" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "interpolation" << YAML::Value
      << (motion.interpolation == MotionSpec::Interpolation::kCubic ? "cubic" : "linear");
  out << YAML::Key << "waypoints" << YAML::Value << YAML::BeginSeq;
  for (const auto& w : motion.waypoints) {
    out << YAML::BeginMap << YAML::Key << "t_s" << YAML::Value << format_number(w.t_s);
    out << YAML::Key << "xyz_m" << YAML::Value;
    emit_vector(out, w.xyz_m);
    out << YAML::Key << "rpy_deg" << YAML::Value;
    emit_vector(out, w.rpy_deg);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "sinusoids" << YAML::Value << YAML::BeginSeq;
  for (const auto& s : motion.sinusoids) {
    const bool angular = s.axis >= SinusoidSpec::Axis::kRoll;
    out << YAML::BeginMap << YAML::Key << "axis" << YAML::Value << sinusoid_axis_name(s.axis);
    out << YAML::Key << (angular ? "amplitude_deg" : "amplitude_m") << YAML::Value
        << format_number(s.amplitude);
    out << YAML::Key << "frequency_hz" << YAML::Value << format_number(s.frequency_hz);
    out << YAML::Key << "phase_deg" << YAML::Value << format_number(s.phase_deg);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
}

void emit_material(YAML::Emitter& out, const std::string& name, const MaterialSpec& m) {
  out << YAML::Key << name << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "reflectivity" << YAML::Value << format_number(m.reflectivity);
  out << YAML::Key << "retroreflective" << YAML::Value << (m.retroreflective ? "true" : "false");
  out << YAML::Key << "color_rgb" << YAML::Value;
  emit_vector(out, m.color_rgb);
  out << YAML::Key << "emissivity" << YAML::Value << format_number(m.emissivity);
  out << YAML::Key << "temperature_k" << YAML::Value << format_number(m.temperature_k);
  out << YAML::Key << "specular" << YAML::Value << format_number(m.specular);
  out << YAML::Key << "shininess" << YAML::Value << format_number(m.shininess);
  out << YAML::Key << "pattern" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "type" << YAML::Value << m.pattern.type;
  out << YAML::Key << "feature_size_m" << YAML::Value << format_number(m.pattern.feature_size_m);
  out << YAML::Key << "square_m" << YAML::Value << format_number(m.pattern.square_m);
  out << YAML::Key << "seed" << YAML::Value << m.pattern.seed;
  out << YAML::Key << "emissivity_contrast" << YAML::Value
      << format_number(m.pattern.emissivity_contrast) << YAML::EndMap;
  out << YAML::Key << "friction" << YAML::Value << format_number(m.friction);
  out << YAML::Key << "restitution" << YAML::Value << format_number(m.restitution);
  out << YAML::EndMap;
}

void emit_entity(YAML::Emitter& out, const EntitySpec& e) {
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << e.name;
  if (e.shape) {
    emit_shape(out, *e.shape);
  } else {
    out << YAML::Key << "model" << YAML::Value << e.model;
    out << YAML::Key << "params" << YAML::Value << e.params.yaml();
  }
  emit_pose(out, e.pose);
  out << YAML::Key << "material" << YAML::Value << e.material;
  if (e.shape) {
    out << YAML::Key << "mass_kg" << YAML::Value << format_number(e.mass_kg);
    out << YAML::Key << "velocity" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "linear_mps" << YAML::Value;
    emit_vector(out, e.linear_velocity_mps);
    out << YAML::Key << "angular_radps" << YAML::Value;
    emit_vector(out, e.angular_velocity_radps);
    out << YAML::EndMap;
    if (e.motion) emit_motion(out, *e.motion);
  }
  out << YAML::EndMap;
}

template <class Spec>
void emit_components(YAML::Emitter& out, const char* key, const std::vector<Spec>& specs) {
  out << YAML::Key << key << YAML::Value << YAML::BeginSeq;
  for (const auto& spec : specs) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << spec.name;
    out << YAML::Key << "type" << YAML::Value << spec.type;
    const YAML::Node& params = spec.params.yaml();
    for (auto it = params.begin(); it != params.end(); ++it) {
      out << YAML::Key << it->first << YAML::Value << it->second;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

}  // namespace

YAML::Node number_node(double value) {
  return YAML::Node(format_number(value));
}

YAML::Node vector_node(const Eigen::Vector3d& v) {
  YAML::Node node(YAML::NodeType::Sequence);
  for (int i = 0; i < 3; ++i) node.push_back(format_number(v[i]));
  node.SetStyle(YAML::EmitterStyle::Flow);
  return node;
}

std::string write_scenario_yaml(const Scenario& s) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << s.name;
  out << YAML::Key << "description" << YAML::Value << YAML::DoubleQuoted << s.description;
  out << YAML::Key << "seed" << YAML::Value << s.seed;
  out << YAML::Key << "duration_s" << YAML::Value << format_number(s.duration_s);
  out << YAML::Key << "physics" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "dt_s" << YAML::Value << format_number(s.physics.dt_s);
  out << YAML::Key << "substeps" << YAML::Value << s.physics.substeps;
  out << YAML::Key << "solver_iterations" << YAML::Value << s.physics.solver_iterations;
  out << YAML::Key << "gravity_mps2" << YAML::Value;
  emit_vector(out, s.physics.gravity_mps2);
  out << YAML::EndMap;
  out << YAML::Key << "world" << YAML::Value << YAML::BeginMap << YAML::Key << "bounds_m"
      << YAML::Value << YAML::BeginMap << YAML::Key << "min" << YAML::Value;
  emit_vector(out, s.world.bounds_min_m);
  out << YAML::Key << "max" << YAML::Value;
  emit_vector(out, s.world.bounds_max_m);
  out << YAML::EndMap << YAML::EndMap;
  out << YAML::Key << "environment" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "atmosphere" << YAML::Value << YAML::BeginMap << YAML::Key
      << "extinction_per_km" << YAML::Value
      << format_number(s.environment.atmosphere.extinction_per_km) << YAML::EndMap;
  out << YAML::Key << "wind" << YAML::Value << YAML::BeginMap << YAML::Key << "velocity_mps"
      << YAML::Value;
  emit_vector(out, s.environment.wind.velocity_mps);
  out << YAML::EndMap;
  out << YAML::Key << "turbulence" << YAML::Value << YAML::BeginMap << YAML::Key << "model"
      << YAML::Value << s.environment.turbulence.model << YAML::Key << "severity" << YAML::Value
      << s.environment.turbulence.severity << YAML::EndMap;
  const LightingSpec& light = s.environment.lighting;
  out << YAML::Key << "lighting" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "sun_azimuth_deg" << YAML::Value << format_number(light.sun_azimuth_deg);
  out << YAML::Key << "sun_elevation_deg" << YAML::Value << format_number(light.sun_elevation_deg);
  out << YAML::Key << "sun_irradiance_wpm2" << YAML::Value
      << format_number(light.sun_irradiance_wpm2);
  out << YAML::Key << "ambient_fraction" << YAML::Value << format_number(light.ambient_fraction);
  out << YAML::EndMap;
  out << YAML::Key << "sky_temperature_k" << YAML::Value
      << format_number(s.environment.sky_temperature_k);
  out << YAML::EndMap;
  out << YAML::Key << "materials" << YAML::Value << YAML::BeginMap;
  for (const auto& [name, material] : s.materials) emit_material(out, name, material);
  out << YAML::EndMap;
  out << YAML::Key << "entities" << YAML::Value << YAML::BeginSeq;
  for (const auto& e : s.entities) emit_entity(out, e);
  out << YAML::EndSeq;
  emit_components(out, "sensors", s.sensors);
  emit_components(out, "pipelines", s.pipelines);
  out << YAML::Key << "record" << YAML::Value << YAML::BeginMap << YAML::Key << "truth_rate_hz"
      << YAML::Value << format_number(s.record.truth_rate_hz) << YAML::Key << "overlay"
      << YAML::Value << s.record.overlay << YAML::Key << "trail_window_s" << YAML::Value
      << format_number(s.record.trail_window_s) << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace vtr
