#include "engine/scenario.h"

#include <cmath>

namespace vtr {

const char* shape_kind_name(ShapeSpec::Kind kind) {
  switch (kind) {
    case ShapeSpec::Kind::kBox:
      return "box";
    case ShapeSpec::Kind::kSphere:
      return "sphere";
    case ShapeSpec::Kind::kCylinder:
      return "cylinder";
    case ShapeSpec::Kind::kAnnulus:
      return "annulus";
    case ShapeSpec::Kind::kPlane:
      return "plane";
    case ShapeSpec::Kind::kMesh:
      return "mesh";
  }
  return "?";
}

const char* sinusoid_axis_name(SinusoidSpec::Axis axis) {
  switch (axis) {
    case SinusoidSpec::Axis::kX:
      return "x";
    case SinusoidSpec::Axis::kY:
      return "y";
    case SinusoidSpec::Axis::kZ:
      return "z";
    case SinusoidSpec::Axis::kRoll:
      return "roll";
    case SinusoidSpec::Axis::kPitch:
      return "pitch";
    case SinusoidSpec::Axis::kYaw:
      return "yaw";
  }
  return "?";
}

std::int64_t Scenario::step_count() const {
  return static_cast<std::int64_t>(std::llround(duration_s / physics.dt_s));
}

std::int64_t Scenario::truth_stride_steps() const {
  return std::max<std::int64_t>(1, std::llround(1.0 / (record.truth_rate_hz * physics.dt_s)));
}

const EntitySpec* Scenario::find_entity(const std::string& entity_name) const {
  for (const auto& e : entities) {
    if (e.name == entity_name) return &e;
  }
  return nullptr;
}

}  // namespace vtr
