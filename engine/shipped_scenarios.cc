#include "engine/shipped_scenarios.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "engine/shipped_files.h"

namespace vtr {

const ShippedScenario* find_shipped_scenario(const std::string& name) {
  for (const auto& scenario : shipped_scenarios()) {
    if (name == scenario.name) return &scenario;
  }
  return nullptr;
}

std::string shipped_scenario_label(const ShippedScenario& scenario) {
  return std::filesystem::path(scenario.path).filename().string() + " (shipped)";
}

std::string shipped_scenario_base_dir(const ShippedScenario& scenario) {
  return std::string(kShippedPrefix) + std::filesystem::path(scenario.path).parent_path().string();
}

std::string shipped_scenario_summary(const ShippedScenario& scenario) {
  try {
    const YAML::Node root = YAML::Load(scenario.text);
    if (root["description"]) {
      std::string text = root["description"].as<std::string>();
      const auto newline = text.find('\n');
      return newline == std::string::npos ? text : text.substr(0, newline);
    }
  } catch (const YAML::Exception&) {
    return "(description unreadable)";
  }
  return "";
}

}  // namespace vtr
