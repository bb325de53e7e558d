#include "apps/cli_commands.h"

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "apps/progress_bar.h"
#include "apps/scenario_source.h"
#include "engine/input_error.h"
#include "engine/runner.h"
#include "engine/shipped_scenarios.h"
#include "engine/stop_request.h"
#include "pipelines/pixels_on_target.h"

namespace vtr {
namespace {

// What a run writes into its directory (and `vtr report` adds); --overwrite removes these, so
// that no file of the earlier run (a frame it recorded past the new run's end) is left behind.
const char* const kRunFiles[] = {"summary.json",
                                 "scenario.resolved.yaml",
                                 "truth.csv",
                                 "events.jsonl",
                                 "estimates.csv",
                                 "hose.csv",
                                 "truth.csv.partial",
                                 "events.jsonl.partial",
                                 "estimates.csv.partial",
                                 "hose.csv.partial",
                                 "report.html"};
const char* const kRunDirs[] = {"frames", "report"};

// One of kRunFiles or kRunDirs, a temp file of one (NAME.tmp-HOST-PID-N), or the log `vtr sweep`
// opens for the run before starting it (kept: the run itself writes its stderr there).
bool is_run_entry(const std::string& name) {
  if (name == "vtr.log") return true;
  const std::string base = name.substr(0, name.find(".tmp-"));
  for (const char* file : kRunFiles)
    if (base == file) return true;
  for (const char* sub : kRunDirs)
    if (name == sub) return true;
  return false;
}

std::string utc_stamp() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::ostringstream out;
  out << std::put_time(&utc, "%Y%m%d-%H%M%S");
  return out.str();
}

// Chooses the run directory; refuses to overwrite a finished run unless asked.
std::string prepare_run_dir(const RunCommand& command, const std::string& scenario_name) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (command.out_dir.empty()) {
    const std::string base = "runs/" + scenario_name + "-" + utc_stamp();
    std::string dir = base;
    for (int i = 2; fs::exists(dir, ec); ++i) dir = base + "-" + std::to_string(i);
    return dir;
  }
  const std::string dir = command.out_dir;
  // --out must be (or become) a directory: a file, a path under a file or an unwritable place is
  // bad input (exit 2), found before anything is written.
  SourceLocation out_location;
  out_location.file = dir;
  for (fs::path p = fs::path(dir); !p.empty(); p = p.parent_path()) {
    if (fs::exists(p, ec)) {
      if (!fs::is_directory(p, ec)) {
        throw InputError(out_location, "--out",
                         (p == fs::path(dir) ? std::string("is a file, not a directory")
                                             : "lies under the file " + p.string()));
      }
      break;
    }
    if (p == p.parent_path()) break;
  }
  if (fs::exists(dir + "/summary.json", ec) && !command.overwrite) {
    throw InputError(out_location, "--out",
                     "already holds a finished run (summary.json); choose another "
                     "--out or pass --overwrite");
  }
  // A run directory holds the files of one run only. Like git refusing to clobber untracked
  // files, vtr never removes what it did not write: a directory with other files is refused.
  if (fs::is_directory(dir, ec)) {
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (!is_run_entry(name)) {
        throw InputError(out_location, "--out",
                         "holds '" + name +
                             "', which is not a file of a vtr run; a run directory holds one "
                             "run only: move it or choose another --out");
      }
    }
    // What is left of an earlier run (finished and --overwrite given, or killed) goes, so that
    // none of its files (a frame past the new run's end) stays beside the new run's.
    for (const char* file : kRunFiles) fs::remove(dir + "/" + file, ec);
    for (const char* sub : kRunDirs) fs::remove_all(dir + "/" + sub, ec);
    for (const auto& entry : fs::directory_iterator(dir, ec))
      if (entry.path().filename().string().find(".tmp-") != std::string::npos)
        fs::remove(entry.path(), ec);
  }
  fs::create_directories(dir, ec);
  if (ec) throw InputError(out_location, "--out", "cannot create the directory: " + ec.message());
  if (::access(dir.c_str(), W_OK) != 0)
    throw InputError(out_location, "--out",
                     std::string("is not writable: ") + std::strerror(errno));
  return dir;
}

void print_progress(std::int64_t step, std::int64_t total, bool last) {
  std::cerr << progress_bar_text(step, total, last) << std::flush;
}

}  // namespace

int run_command(const RunCommand& command, const std::atomic<bool>& stop) {
  const Extensions extensions = builtin_extensions();
  ScenarioOverrides overrides;
  overrides.set = command.set;
  overrides.seed = command.seed;
  const Scenario scenario = load_named_scenario(command.scenario, overrides, extensions);
  throw_if_stop_requested("loading the scenario");  // a stop during loading writes nothing
  RunOptions options;
  options.run_dir = prepare_run_dir(command, scenario.name);
  options.stop = &stop;
  if (isatty(STDERR_FILENO)) options.progress = print_progress;
  const RunSummary summary = run_scenario(scenario, extensions, options);
  std::cerr << "vtr: " << scenario.name << ": " << summary.outcome << ", " << summary.steps
            << " steps, " << summary.sim_time_s << " s simulated in " << std::setprecision(3)
            << summary.wall_time_s << " s";
  if (!summary.message.empty()) std::cerr << ": " << summary.message;
  if (summary.metrics.contains("outcome") && summary.metrics["outcome"].is_string())
    std::cerr << "; " << summary.metrics["outcome"].get<std::string>();  // a pipeline's verdict
  std::cerr << '\n';
  std::cout << options.run_dir << std::endl;
  return exit_code_for(summary);
}

int validate_command(const std::string& scenario_argument, const std::vector<std::string>& set) {
  const Extensions extensions = builtin_extensions();
  ScenarioOverrides overrides;
  overrides.set = set;
  const Scenario scenario = load_named_scenario(scenario_argument, overrides, extensions);
  throw_if_stop_requested("validating the scenario");
  // What the mesh loaders read past is shown here too, not only counted by the run.
  std::size_t warnings = 0;
  for (const EntitySpec& entity : scenario.entities) {
    if (!entity.shape || !entity.shape->mesh) continue;
    for (const std::string& warning : entity.shape->mesh->load_warnings) {
      std::cerr << "vtr: warning: mesh_load: entity '" << entity.name << "' ("
                << entity.shape->mesh_file << "): " << warning << '\n';
      ++warnings;
    }
  }
  const auto count = [](std::size_t n, const std::string& one, const std::string& many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
  };
  std::cout << scenario_argument << ": ok ("
            << count(scenario.entities.size(), "entity", "entities") << ", "
            << count(scenario.sensors.size(), "sensor", "sensors") << ", "
            << count(scenario.pipelines.size(), "pipeline", "pipelines") << ", "
            << count(static_cast<std::size_t>(scenario.step_count()), "step", "steps")
            << (warnings > 0 ? ", " + count(warnings, "warning", "warnings") : std::string()) << ")"
            << std::endl;
  return 0;
}

int scenarios_command() {
  std::size_t width = 0;
  for (const auto& s : shipped_scenarios()) width = std::max(width, std::string(s.name).size());
  for (const auto& s : shipped_scenarios()) {
    const bool is_default = std::string(s.name) == default_scenario_name();
    std::cout << std::left << std::setw(static_cast<int>(width) + 2) << s.name
              << shipped_scenario_summary(s) << (is_default ? " [default]" : "") << '\n';
  }
  return 0;
}

int pixels_on_target_command(const PixelsOnTargetCommand& command) {
  std::vector<double> ranges_m;
  for (int half_feet = 30; half_feet <= 100; ++half_feet)
    ranges_m.push_back(half_feet * 0.5 * 0.3048);
  write_pixels_on_target_figure(pixels_on_target(command.fovs_deg, ranges_m), command.out_dir);
  std::cout << command.out_dir << "/pixels_on_target.csv" << std::endl;
  return 0;
}

}  // namespace vtr
