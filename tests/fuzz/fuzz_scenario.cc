// Scenario text -> load and validate, as `vtr validate FILE [--set ...]` does
// (apps/cli_commands.cc). Leading comment lines "#set PATH=VALUE" become --set overrides (YAML
// ignores them), so the override path is fuzzed too. Relative mesh paths resolve against the
// shipped scenarios/ folder, as for a file there. Expected: a Scenario or vtr::InputError; anything
// else is a finding.
#include <filesystem>
#include <string>

#include "apps/scenario_source.h"
#include "engine/input_error.h"
#include "engine/scenario_loader.h"
#include "tests/fuzz/fuzz_support.h"

namespace vtr::fuzz {

void write_seeds(const std::string& dir) {
  for (const std::string& path : files_in(source_dir() + "/scenarios", {".yaml"}))
    write_seed(dir, std::filesystem::path(path).filename().string(), read_file(path));
  // With overrides, as a sweep applies them.
  const std::string base = read_file(source_dir() + "/scenarios/ground_test_fov30.yaml");
  write_seed(dir, "set_overrides.yaml",
             "#set duration_s=2\n#set sensors.lidar.fov_deg=45\n#set seed=7\n" + base);
}

}  // namespace vtr::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const vtr::Extensions extensions = vtr::builtin_extensions();
  static const std::string base_dir = vtr::fuzz::source_dir() + "/scenarios";
  const std::string text(reinterpret_cast<const char*>(data), size);
  vtr::ScenarioOverrides overrides;
  std::size_t at = 0;
  while (text.compare(at, 5, "#set ") == 0) {
    const std::size_t end = text.find('\n', at);
    overrides.set.push_back(text.substr(at + 5, end == std::string::npos ? end : end - at - 5));
    if (end == std::string::npos) break;
    at = end + 1;
  }
  try {
    const vtr::Scenario scenario =
        vtr::load_scenario_text(text, "fuzz.yaml", base_dir, overrides, extensions);
    (void)scenario.step_count();  // what `vtr validate` prints
  } catch (const vtr::InputError&) {
  } catch (const std::exception& e) {
    vtr::fuzz::unexpected("load_scenario_text", e);
  }
  return 0;
}
