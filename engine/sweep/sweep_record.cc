#include "engine/sweep/sweep_record.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "engine/atomic_file.h"
#include "engine/number_format.h"
#include "engine/sweep/sweep_spec.h"

namespace vtr {
namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::string cell_text(const nlohmann::json& value) {
  if (value.is_null()) return "";
  if (value.is_string()) return value.get<std::string>();
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  // Unsigned first: is_number_integer() holds for unsigned too, and a seed of 2^63 or more read
  // as int64 would print negative.
  if (value.is_number_unsigned()) return std::to_string(value.get<std::uint64_t>());
  if (value.is_number_integer()) return std::to_string(value.get<std::int64_t>());
  if (value.is_number()) return format_number(value.get<double>());
  return value.dump();
}

// A YAML scalar or flow node for the resolved sweep file.
YAML::Node yaml_value(const std::string& text) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception&) {
    return YAML::Node(text);
  }
}

}  // namespace

bool run_is_complete(const std::string& run_dir, nlohmann::json* summary) {
  const std::string text = read_all(run_dir + "/summary.json");
  if (text.empty()) return false;
  const nlohmann::json parsed = nlohmann::json::parse(text, nullptr, false);
  if (parsed.is_discarded() || !parsed.is_object() || !parsed.contains("outcome")) return false;
  // A summary is user-editable: an outcome that is not a string, or metrics that are not an
  // object, make it incomplete rather than throw nlohmann's type errors out of collect.
  const nlohmann::json& outcome = parsed.at("outcome");
  if (outcome != "ok" && outcome != "error") return false;
  if (parsed.contains("metrics") && !parsed.at("metrics").is_object()) return false;
  if (summary != nullptr) *summary = parsed;
  return true;
}

void write_sweep_manifest(const SweepPlan& plan, const std::string& sweep_dir) {
  const SweepSpec& spec = plan.spec;
  nlohmann::json runs = nlohmann::json::array();
  for (const SweepRun& run : plan.runs) {
    nlohmann::json params = nlohmann::json::object();
    for (const auto& [path, value] : run.params) params[path] = value;
    runs.push_back({{"index", run.index},
                    {"id", run.id},
                    {"dir", run.dir()},
                    {"seed", run.seed ? nlohmann::json(*run.seed) : nlohmann::json()},
                    {"params", params}});
  }
  const nlohmann::json manifest = {{"format", "vtr-sweep-manifest-1"},
                                   {"name", spec.name},
                                   {"sweep_file", spec.file},
                                   {"scenario", spec.scenario},
                                   {"scenario_path", spec.scenario_path},
                                   {"set", spec.set},
                                   {"axes", plan.axes},
                                   {"run_count", plan.runs.size()},
                                   {"runs", runs}};
  std::filesystem::create_directories(sweep_dir);
  write_file_atomic(sweep_dir + "/manifest.json", manifest.dump(1) + "\n");

  YAML::Node resolved;
  resolved["name"] = spec.name;
  resolved["scenario"] = spec.scenario_path;
  YAML::Node set(YAML::NodeType::Map);
  for (const std::string& s : spec.set) {
    const std::size_t eq = s.find('=');
    set[s.substr(0, eq)] = yaml_value(s.substr(eq + 1));
  }
  resolved["set"] = set;
  if (!spec.grid.empty()) {
    YAML::Node grid(YAML::NodeType::Map);
    for (const GridAxis& axis : spec.grid) {
      YAML::Node values(YAML::NodeType::Sequence);
      for (const std::string& v : axis.values) values.push_back(yaml_value(v));
      grid[axis.path] = values;
    }
    resolved["grid"] = grid;
  }
  if (spec.random_samples > 0) {
    YAML::Node random;
    random["samples"] = spec.random_samples;
    random["seed"] = spec.random_seed;
    YAML::Node drawn(YAML::NodeType::Map);
    for (std::size_t a = 0; a < spec.random_axes.size(); ++a) {
      YAML::Node values(YAML::NodeType::Sequence);
      const std::size_t column = spec.grid.size() + a;
      const std::size_t per_sample = std::max<std::size_t>(1, spec.seeds.size());
      for (std::uint64_t s = 0; s < spec.random_samples; ++s)
        values.push_back(yaml_value(plan.runs[s * per_sample].params[column].second));
      drawn[spec.random_axes[a].path] = values;
    }
    random["values"] = drawn;  // sample k of every axis is item k
    resolved["random"] = random;
  }
  YAML::Node seeds(YAML::NodeType::Sequence);
  for (std::uint64_t seed : spec.seeds) seeds.push_back(seed);
  resolved["seeds"] = seeds;
  resolved["runs"] = plan.runs.size();
  YAML::Emitter out;
  out << resolved;
  write_file_atomic(sweep_dir + "/sweep.resolved.yaml", std::string(out.c_str()) + "\n");
}

SweepPlan read_sweep_manifest(const std::string& sweep_dir) {
  const std::string file = sweep_dir + "/manifest.json";
  const std::string text = read_all(file);
  const nlohmann::json manifest = nlohmann::json::parse(text, nullptr, false);
  if (text.empty() || manifest.is_discarded() || !manifest.is_object() ||
      !manifest.contains("format") || manifest.at("format") != "vtr-sweep-manifest-1")
    throw std::runtime_error(sweep_dir + ": not a sweep directory (no readable manifest.json)");
  // Every field is checked for its type and, where it becomes a path, for its shape: a manifest
  // is user-editable input, and a run id of "../x" must never reach the file system.
  std::string key = "name";
  try {
    SweepPlan plan;
    plan.spec.name = manifest.at("name").get<std::string>();
    if (!is_sweep_name(plan.spec.name))
      throw std::runtime_error("expected a sweep name of letters, digits, '_' and '-'");
    key = "sweep_file";
    plan.spec.file = manifest.at(key).get<std::string>();
    key = "scenario";
    plan.spec.scenario = manifest.at(key).get<std::string>();
    key = "scenario_path";
    plan.spec.scenario_path = manifest.at(key).get<std::string>();
    key = "set";
    plan.spec.set = manifest.at(key).get<std::vector<std::string>>();
    key = "axes";
    plan.axes = manifest.at(key).get<std::vector<std::string>>();
    key = "runs";
    const nlohmann::json& runs = manifest.at(key);
    if (!runs.is_array()) throw std::runtime_error("expected a list of runs");
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const nlohmann::json& item = runs[i];
      key = "runs[" + std::to_string(i) + "].index";
      SweepRun run;
      run.index = item.at("index").get<std::size_t>();
      if (run.index != i)
        throw std::runtime_error("expected " + std::to_string(i) + " (runs are listed in order)");
      key = "runs[" + std::to_string(i) + "].id";
      run.id = item.at("id").get<std::string>();
      if (!is_sweep_run_id(run.id)) throw std::runtime_error("expected 16 hex digits");
      key = "runs[" + std::to_string(i) + "].seed";
      if (!item.at("seed").is_null()) run.seed = item.at("seed").get<std::uint64_t>();
      for (const std::string& axis : plan.axes) {
        key = "runs[" + std::to_string(i) + "].params." + axis;
        run.params.emplace_back(axis, item.at("params").at(axis).get<std::string>());
      }
      plan.runs.push_back(std::move(run));
    }
    return plan;
  } catch (const nlohmann::json::exception&) {
    throw std::runtime_error(file + ": " + key + ": missing or of the wrong type");
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(file + ": " + key + ": " + e.what());
  }
}

const std::vector<std::string>& wall_clock_columns() {
  static const std::vector<std::string> columns = {"wall_time_s", "real_time_factor"};
  return columns;
}

bool is_wall_clock_metric(const std::string& name) {
  static const std::string suffix = "_wall_ms";
  return name.size() > suffix.size() &&
         name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool is_wall_clock_column(const std::string& name) {
  for (const std::string& column : wall_clock_columns())
    if (name == column) return true;
  return is_wall_clock_metric(name);
}

CsvTable sweep_results(const SweepPlan& plan, const std::string& sweep_dir,
                       const std::vector<std::size_t>& runs) {
  std::vector<std::pair<std::size_t, nlohmann::json>> complete;
  std::set<std::string> metric_names, wall_metric_names;
  for (std::size_t index : runs) {
    nlohmann::json summary;
    if (!run_is_complete(sweep_dir + "/" + plan.runs[index].dir(), &summary)) continue;
    for (auto it = summary["metrics"].begin(); it != summary["metrics"].end(); ++it)
      (is_wall_clock_metric(it.key()) ? wall_metric_names : metric_names).insert(it.key());
    complete.emplace_back(index, std::move(summary));
  }
  CsvTable table;
  table.header = {"run_id", "index", "seed"};
  table.header.insert(table.header.end(), plan.axes.begin(), plan.axes.end());
  table.header.push_back("status");
  table.header.insert(table.header.end(), metric_names.begin(), metric_names.end());
  for (const char* column : {"sim_time_s", "steps"}) table.header.push_back(column);
  for (const std::string& column : wall_clock_columns()) table.header.push_back(column);
  table.header.insert(table.header.end(), wall_metric_names.begin(), wall_metric_names.end());
  for (const auto& [index, summary] : complete) {
    const SweepRun& run = plan.runs[index];
    std::vector<std::string> row = {run.id, std::to_string(run.index),
                                    cell_text(summary.value("seed", nlohmann::json()))};
    for (const auto& [path, value] : run.params) row.push_back(value);
    row.push_back(summary.value("outcome", ""));
    const nlohmann::json& metrics = summary["metrics"];
    for (const std::string& name : metric_names)
      row.push_back(metrics.contains(name) ? cell_text(metrics[name]) : "");
    for (const char* column : {"sim_time_s", "steps"})
      row.push_back(cell_text(summary.value(column, nlohmann::json())));
    for (const std::string& column : wall_clock_columns())
      row.push_back(cell_text(summary.value(column, nlohmann::json())));
    for (const std::string& name : wall_metric_names)
      row.push_back(metrics.contains(name) ? cell_text(metrics[name]) : "");
    table.rows.push_back(std::move(row));
  }
  return table;
}

}  // namespace vtr
