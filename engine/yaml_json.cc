#include "engine/yaml_json.h"

namespace vtr {

nlohmann::json yaml_to_json(const YAML::Node& node) {
  if (node.IsMap()) {
    nlohmann::json j = nlohmann::json::object();
    for (auto it = node.begin(); it != node.end(); ++it)
      j[it->first.Scalar()] = yaml_to_json(it->second);
    return j;
  }
  if (node.IsSequence()) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& item : node) j.push_back(yaml_to_json(item));
    return j;
  }
  const std::string& s = node.Scalar();
  if (s == "true" || s == "false") return s == "true";
  double value = 0.0;
  if (YAML::convert<double>::decode(node, value)) return value;
  return s;
}

}  // namespace vtr
