// `--set PATH=VALUE` overrides on a parsed YAML tree.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "engine/config_node.h"

namespace vtr {

/// Applies each "dotted.path=VALUE" in order. Path segments walk mappings by key and lists by the
/// `name` of their items (or by a numeric index; an index may replace one scalar of a list, e.g.
/// "entities.robot.pose.xyz_m.0=2"); missing mapping keys are created so that
/// validation can report them. VALUE is parsed as YAML ("9", "[0,0,1.5]", "{a: 1}", "text").
/// Records each overridden path in document.origins. Throws InputError on a malformed setting,
/// a list item that does not exist, or a path through a scalar.
void apply_overrides(YAML::Node& root, const std::vector<std::string>& settings,
                     ConfigDocument& document);

}  // namespace vtr
