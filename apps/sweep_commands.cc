#include "apps/sweep_commands.h"

#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "apps/scenario_source.h"
#include "apps/sweep_slurm_command.h"
#include "engine/atomic_file.h"
#include "engine/input_error.h"
#include "engine/scenario_loader.h"
#include "engine/stop_request.h"
#include "engine/sweep/sweep_executor.h"
#include "engine/sweep/sweep_record.h"

namespace vtr {
namespace {

// Loads every run's scenario once, so a bad axis path or value fails before anything runs. The
// message names the sweep file and the line of the axis that caused it.
void validate_runs(const SweepPlan& plan) {
  const Extensions extensions = builtin_extensions();
  for (const SweepRun& run : plan.runs) {
    throw_if_stop_requested("validating the sweep's runs");
    ScenarioOverrides overrides;
    overrides.set = run.overrides(plan.spec);
    overrides.seed = run.seed;
    try {
      load_scenario_file(plan.spec.scenario_path, overrides, extensions);
    } catch (const InputError& e) {
      SourceLocation where;
      where.file = plan.spec.file;
      std::string key;
      for (const GridAxis& axis : plan.spec.grid)
        if (e.location().origin.find(axis.path + "=") != std::string::npos)
          where = axis.location, key = "grid." + axis.path;
      for (const RandomAxis& axis : plan.spec.random_axes)
        if (e.location().origin.find(axis.path + "=") != std::string::npos)
          where = axis.location, key = "random.axes." + axis.path;
      std::string params;
      for (const auto& [path, value] : run.params) params += " " + path + "=" + value;
      throw InputError(where, key,
                       "run " + std::to_string(run.index) + " (" +
                           (params.empty() ? "the scenario as it is" : params.substr(1)) +
                           ") is not a valid scenario: " + e.what());
    }
  }
}

}  // namespace

std::string self_executable() {
  std::error_code ec;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the vtr executable (/proc/self/exe)");
  return path.string();
}

SweepPlan load_and_validate_sweep(const std::string& sweep_file) {
  SweepPlan plan = plan_sweep(load_sweep_file(sweep_file));
  validate_runs(plan);
  return plan;
}

std::string sweep_directory(const SweepPlan& plan, const std::string& out_dir) {
  const std::string sweep_dir = out_dir.empty() ? "sweeps/" + plan.spec.name : out_dir;
  // The directory, or the nearest of its parents that exists, must be a directory.
  std::error_code ec;
  for (std::filesystem::path p = std::filesystem::absolute(sweep_dir); !p.empty();
       p = p.parent_path()) {
    if (!std::filesystem::exists(p, ec)) continue;
    if (!std::filesystem::is_directory(p, ec))
      throw_option_error("--out", p.string() + " is a file, not a directory");
    break;
  }
  // Resuming is the default, but only into a directory of the same sweep (by name): runs keep
  // their ids when values or seeds are added, so a grown sweep resumes into its old directory.
  if (std::filesystem::exists(sweep_dir + "/manifest.json")) {
    std::string other;
    try {
      other = read_sweep_manifest(sweep_dir).spec.name;
    } catch (const std::exception&) {
      other = "(unreadable manifest.json)";
    }
    if (other != plan.spec.name)
      throw_option_error("--out", sweep_dir + " holds the sweep '" + other + "', not '" +
                                      plan.spec.name + "'; choose another --out");
  }
  return sweep_dir;
}

void parse_shard(const std::string& text, int& shard, int& count) {
  const std::size_t slash = text.find('/');
  try {
    std::size_t used_i = 0, used_n = 0;
    shard = std::stoi(text.substr(0, slash), &used_i);
    count = std::stoi(text.substr(slash + 1), &used_n);
    if (slash == std::string::npos || used_i != slash || used_n != text.size() - slash - 1)
      throw std::invalid_argument(text);
  } catch (const std::exception&) {
    throw_option_error("--shard", "expected I/N, e.g. 2/8; got '" + text + "'");
  }
  if (count < 1 || shard < 1 || shard > count)
    throw_option_error("--shard", "needs 1 <= I <= N; got '" + text + "'");
}

int sweep_command(const SweepCommand& command, const std::atomic<bool>& stop) {
  if (command.slurm) return sweep_slurm_command(command, stop);
  SweepOptions options;
  if (!command.shard.empty()) parse_shard(command.shard, options.shard, options.shard_count);
  const SweepPlan plan = load_and_validate_sweep(command.sweep_file);
  options.sweep_dir = sweep_directory(plan, command.out_dir);
  options.vtr_binary = self_executable();
  options.jobs = command.jobs;
  options.progress_bar = isatty(STDERR_FILENO) != 0;
  options.stop = &stop;
  std::cerr << "vtr sweep: " << plan.spec.name << ": " << plan.runs.size() << " runs";
  if (options.shard_count > 1)
    std::cerr << ", shard " << options.shard << "/" << options.shard_count;
  std::cerr << ", " << options.jobs << " at a time, into " << options.sweep_dir << "\n";
  const SweepTally tally = execute_sweep(plan, options);
  std::cerr << "vtr sweep: " << tally.ran << " ran, " << tally.skipped << " already done, "
            << tally.failed << " failed" << (tally.interrupted ? ", interrupted" : "") << "\n";
  std::cout << options.sweep_dir << "/" << shard_results_name(options.shard, options.shard_count)
            << std::endl;
  if (tally.interrupted) return 130;
  return tally.failed > 0 ? 1 : 0;
}

int collect_command(const std::string& sweep_dir, const std::vector<std::string>& shard_dirs) {
  namespace fs = std::filesystem;
  SweepPlan plan;
  try {
    plan = read_sweep_manifest(sweep_dir);
  } catch (const std::runtime_error& e) {
    SourceLocation loc;
    loc.file = sweep_dir;
    throw InputError(loc, "", e.what());
  }
  std::size_t copied = 0;
  for (const std::string& other : shard_dirs) {
    SweepPlan theirs;
    try {
      theirs = read_sweep_manifest(other);
    } catch (const std::runtime_error& e) {
      SourceLocation loc;
      loc.file = other;
      throw InputError(loc, "", e.what());
    }
    if (theirs.runs.size() != plan.runs.size() ||
        (!theirs.runs.empty() && theirs.runs.back().id != plan.runs.back().id)) {
      SourceLocation loc;
      loc.file = other;
      throw InputError(loc, "", "is a different sweep than " + sweep_dir);
    }
    for (const SweepRun& run : plan.runs) {
      const std::string mine = sweep_dir + "/" + run.dir(), source = other + "/" + run.dir();
      if (run_is_complete(mine) || !run_is_complete(source)) continue;
      const std::string staging = mine + ".collecting";
      std::error_code ec;
      fs::remove_all(staging, ec);
      fs::remove_all(mine, ec);
      fs::create_directories(fs::path(mine).parent_path());
      fs::copy(source, staging, fs::copy_options::recursive);
      fs::rename(staging, mine);  // appears whole or not at all
      ++copied;
    }
  }
  std::vector<std::size_t> all;
  for (const SweepRun& run : plan.runs) all.push_back(run.index);
  const CsvTable results = sweep_results(plan, sweep_dir, all);
  write_file_atomic(sweep_dir + "/results.csv", csv_text(results));
  std::cerr << "vtr collect: " << results.rows.size() << " of " << plan.runs.size()
            << " runs complete";
  if (copied > 0) std::cerr << " (" << copied << " copied from shard directories)";
  std::cerr << "\n";
  std::cout << sweep_dir << "/results.csv" << std::endl;
  return results.rows.size() == plan.runs.size() ? 0 : 1;
}

}  // namespace vtr
