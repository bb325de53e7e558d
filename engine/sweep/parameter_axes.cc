#include "engine/sweep/parameter_axes.h"

#include "engine/number_format.h"

namespace vtr {

std::string yaml_text(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

std::vector<GridAxis> parse_grid_axes(const ConfigNode& grid) {
  grid.expect_map();
  std::vector<GridAxis> axes;
  for (const auto& [path, node] : grid.entries()) {
    GridAxis axis;
    axis.path = path;
    axis.location = node.location();
    if (!node.yaml().IsSequence() || node.yaml().size() == 0)
      node.fail("a grid axis is a non-empty list of values, e.g. [9, 30, 45]");
    for (const YAML::Node& value : node.yaml()) axis.values.push_back(yaml_text(value));
    axes.push_back(std::move(axis));
  }
  return axes;
}

namespace {

AxisDistribution parse_distribution(const ConfigNode& node) {
  const char* const expected =
      "expected one of {uniform: [low, high]}, {normal: [mean, sigma]} or {choice: [a, b, ...]}";
  if (!node.yaml().IsMap() || node.yaml().size() != 1) node.fail(expected);
  AxisDistribution d;
  if (node.has("uniform")) {
    const ConfigNode range = node.child("uniform");
    const std::vector<double> v = range.as_number_list();
    if (v.size() != 2 || !(v[0] < v[1])) range.fail("expected [low, high] with low < high");
    d.kind = AxisDistribution::Kind::kUniform;
    d.a = v[0], d.b = v[1];
  } else if (node.has("normal")) {
    const ConfigNode params = node.child("normal");
    const std::vector<double> v = params.as_number_list();
    if (v.size() != 2 || v[1] < 0.0) params.fail("expected [mean, sigma] with sigma >= 0");
    d.kind = AxisDistribution::Kind::kNormal;
    d.a = v[0], d.b = v[1];
  } else if (node.has("choice")) {
    const ConfigNode options = node.child("choice");
    if (!options.yaml().IsSequence() || options.yaml().size() == 0)
      options.fail("expected a non-empty list of options");
    d.kind = AxisDistribution::Kind::kChoice;
    for (const YAML::Node& option : options.yaml()) d.choices.push_back(yaml_text(option));
  } else {
    node.fail(expected);
  }
  node.reject_unknown_keys();
  return d;
}

}  // namespace

std::vector<RandomAxis> parse_random_axes(const ConfigNode& axes) {
  axes.expect_map();
  std::vector<RandomAxis> parsed;
  for (const auto& [path, node] : axes.entries()) {
    RandomAxis axis;
    axis.path = path;
    axis.location = node.location();
    axis.distribution = parse_distribution(node);
    parsed.push_back(std::move(axis));
  }
  return parsed;
}

std::string sample_axis(const RandomAxis& axis, std::uint64_t seed, std::uint64_t sample,
                        const std::string& stream_prefix) {
  RandomStream stream(seed, stream_prefix + "/" + std::to_string(sample) + "/" + axis.path);
  const AxisDistribution& d = axis.distribution;
  switch (d.kind) {
    case AxisDistribution::Kind::kUniform:
      return format_number(stream.uniform(d.a, d.b));
    case AxisDistribution::Kind::kNormal:
      return format_number(stream.normal(d.a, d.b));
    case AxisDistribution::Kind::kChoice:
      return d.choices[stream.next_u64() % d.choices.size()];
  }
  return {};
}

}  // namespace vtr
