// Parameter axes over dotted scenario paths: the shared vocabulary of sweeps (grid, random) and
// of per-frame domain randomisation in datasets.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/config_node.h"
#include "engine/random_stream.h"

namespace vtr {

/// A grid axis: every listed value, in order.
struct GridAxis {
  std::string path;                 ///< dotted scenario path, as for --set
  std::vector<std::string> values;  ///< each value as YAML text ("9", "0.04", "[0, 0, 1]")
  SourceLocation location;          ///< where the axis is written
};

/// A distribution to sample one axis from.
struct AxisDistribution {
  enum class Kind { kUniform, kNormal, kChoice };
  Kind kind = Kind::kUniform;
  double a = 0.0;                    ///< uniform: low end; normal: mean
  double b = 0.0;                    ///< uniform: high end (exclusive); normal: sigma (>= 0)
  std::vector<std::string> choices;  ///< choice: the options as YAML text, equally likely
};

/// A randomly sampled axis.
struct RandomAxis {
  std::string path;               ///< dotted scenario path, as for --set
  AxisDistribution distribution;  ///< what to draw from
  SourceLocation location;        ///< where the axis is written
};

/// Parses a grid mapping {PATH: [v1, v2, ...]}. Throws InputError (file:line, key) when a value
/// list is missing or empty.
std::vector<GridAxis> parse_grid_axes(const ConfigNode& grid);

/// Parses a mapping {PATH: {uniform: [lo, hi]} | {normal: [mean, sigma]} | {choice: [...]}}.
/// Throws InputError (file:line, key) on anything else.
std::vector<RandomAxis> parse_random_axes(const ConfigNode& axes);

/// Draws sample `sample` of `axis` under `seed`. The value depends only on (seed, sample, path),
/// not on the other axes or on how many samples are drawn. Returns YAML text.
std::string sample_axis(const RandomAxis& axis, std::uint64_t seed, std::uint64_t sample,
                        const std::string& stream_prefix);

/// YAML text of a node: the scalar as written, or flow style for lists and mappings.
std::string yaml_text(const YAML::Node& node);

}  // namespace vtr
