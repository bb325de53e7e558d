#include "engine/sweep/sweep_spec.h"

#include <filesystem>
#include <set>

#include "engine/sweep/sweep_plan.h"

namespace vtr {
namespace {

std::vector<std::string> parse_set(const ConfigNode& node) {
  std::vector<std::string> set;
  if (node.is_null()) return set;
  if (node.yaml().IsSequence()) {
    for (const ConfigNode& item : node.items()) {
      const std::string text = item.as_string();
      if (text.find('=') == std::string::npos) item.fail("expected PATH=VALUE");
      set.push_back(text);
    }
    return set;
  }
  node.expect_map();
  for (const auto& [path, value] : node.entries())
    set.push_back(path + "=" + yaml_text(value.yaml()));
  return set;
}

std::vector<std::uint64_t> parse_seeds(const ConfigNode& node) {
  std::vector<std::uint64_t> seeds;
  if (node.is_null()) return seeds;
  if (node.yaml().IsScalar()) {
    const std::int64_t count = node.as_integer();
    if (count < 1 || count > 1000000) node.fail("a seed count is between 1 and 1000000");
    for (std::int64_t s = 1; s <= count; ++s) seeds.push_back(static_cast<std::uint64_t>(s));
    return seeds;
  }
  if (!node.yaml().IsSequence() || node.yaml().size() == 0)
    node.fail("expected a seed count (5) or a non-empty list of seeds ([1, 2, 3])");
  std::set<std::uint64_t> seen;
  for (const ConfigNode& item : node.items()) {
    const std::uint64_t seed = item.as_seed();
    if (!seen.insert(seed).second) item.fail("seed " + std::to_string(seed) + " is listed twice");
    seeds.push_back(seed);
  }
  return seeds;
}

}  // namespace

bool is_sweep_name(const std::string& name) {
  if (name.empty()) return false;
  for (const char c : name) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

SweepSpec load_sweep_text(const std::string& text, const std::string& file_label,
                          const std::string& base_dir) {
  auto document = std::make_shared<ConfigDocument>();
  document->file = file_label;
  const ConfigNode root(parse_yaml_text(text, file_label), "", document);
  root.expect_map();
  SweepSpec spec;
  spec.file = file_label;
  spec.name = root.require<std::string>("name");
  root.check(is_sweep_name(spec.name), "name",
             "must be one or more of A-Z, a-z, 0-9, '_' and '-' (it names the sweep's directory)");
  const ConfigNode scenario = root.child("scenario");
  spec.scenario = scenario.as_string();
  const std::filesystem::path scenario_path = std::filesystem::path(base_dir) / spec.scenario;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(scenario_path, ec))
    scenario.fail("scenario file not found: " + scenario_path.lexically_normal().string() +
                  " (the path is relative to the sweep file)");
  spec.scenario_path = std::filesystem::absolute(scenario_path).lexically_normal().string();
  spec.set = parse_set(root.child_or_null("set"));
  if (root.has("grid")) spec.grid = parse_grid_axes(root.child("grid"));
  if (root.has("random")) {
    const ConfigNode random = root.child("random");
    random.expect_map();
    const std::int64_t samples = random.require<std::int64_t>("samples");
    random.check(samples >= 1 && samples <= 1000000, "samples", "must be between 1 and 1000000");
    spec.random_samples = static_cast<std::uint64_t>(samples);
    spec.random_seed = random.get<std::uint64_t>("seed", spec.random_seed);
    spec.random_axes = parse_random_axes(random.child("axes"));
    random.check(!spec.random_axes.empty(), "axes", "needs at least one axis");
    random.reject_unknown_keys();
  }
  spec.seeds = parse_seeds(root.child_or_null("seeds"));
  spec.max_runs = root.get<std::uint64_t>("max_runs", kDefaultSweepMaxRuns);
  root.check(spec.max_runs >= 1 && spec.max_runs <= kMaxSweepRuns, "max_runs",
             "must be between 1 and " + std::to_string(kMaxSweepRuns));
  root.reject_unknown_keys();
  // Refused before anything is expanded: a 10-axis x 10-value grid is 10^10 runs.
  const std::uint64_t runs = sweep_run_count(spec);
  if (runs > spec.max_runs) {
    const ConfigNode at = root.has("max_runs") ? root.child("max_runs") : root;
    at.fail("the sweep would plan " +
            (runs == UINT64_MAX ? std::string("more than 2^64") : std::to_string(runs)) +
            " runs, over max_runs = " + std::to_string(spec.max_runs) +
            "; shrink the grid, random.samples or seeds, or raise max_runs (at most " +
            std::to_string(kMaxSweepRuns) + ")");
  }
  std::set<std::string> paths;
  for (const GridAxis& axis : spec.grid) paths.insert(axis.path);
  for (const RandomAxis& axis : spec.random_axes) {
    if (!paths.insert(axis.path).second)
      throw InputError(axis.location, "random.axes." + axis.path,
                       "this path is also a grid axis; vary it on one axis only");
  }
  return spec;
}

SweepSpec load_sweep_file(const std::string& path) {
  const std::string text = read_input_file(path, "sweep");
  const std::string base_dir =
      std::filesystem::absolute(std::filesystem::path(path)).parent_path().string();
  return load_sweep_text(text, path, base_dir);
}

}  // namespace vtr
