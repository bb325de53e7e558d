// Writing a Scenario back as YAML with every default filled in (scenario.resolved.yaml).
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "engine/scenario.h"

namespace vtr {

/// The resolved scenario as YAML text. Loading it again gives an identical Scenario, and
/// `vtr run` on it reproduces the run exactly (mesh paths are written absolute).
std::string write_scenario_yaml(const Scenario& scenario);

/// A YAML scalar holding `value` in shortest round-trip form (for model/sensor resolvers).
YAML::Node number_node(double value);

/// A YAML flow list of three numbers.
YAML::Node vector_node(const Eigen::Vector3d& v);

}  // namespace vtr
