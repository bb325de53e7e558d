// `vtr collect`'s reading of a sweep directory (apps/sweep_commands.cc, collect_command), and the
// reader of the results.csv that it writes.
//
// The first byte picks the file; the rest is its content, written into a per-process sweep
// directory on tmpfs:
//   0: manifest.json  -> read_sweep_manifest, then sweep_results over its runs. A bad manifest
//                        throws std::runtime_error, which collect turns into an InputError.
//   1: results.csv    -> parse_csv (std::runtime_error on a malformed file, as read_csv_file),
//                        every column as text and numbers, and csv_text must parse back the same.
//   2: summary.json   -> one run's summary under a valid manifest: run_is_complete and
//                        sweep_results, which take a bad summary as "not complete", never throw.
// Any other exception, sanitizer report or mismatch is a finding.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "engine/csv_table.h"
#include "engine/input_error.h"
#include "engine/sweep/sweep_plan.h"
#include "engine/sweep/sweep_record.h"
#include "engine/sweep/sweep_spec.h"
#include "tests/fuzz/fuzz_support.h"

namespace vtr::fuzz {
namespace {

// A two-run plan of a shipped scenario, as `vtr sweep` would write it.
SweepPlan small_plan() {
  SweepSpec spec;
  spec.name = "fuzz";
  spec.file = "fuzz_sweep.yaml";
  spec.scenario = "../ground_test_fov30.yaml";
  spec.scenario_path = source_dir() + "/scenarios/ground_test_fov30.yaml";
  spec.set = {"duration_s=2"};
  GridAxis axis;
  axis.path = "sensors.lidar.fov_deg";
  axis.values = {"9", "30"};
  spec.grid = {axis};
  spec.seeds = {1};
  return plan_sweep(spec);
}

const SweepPlan& plan_of_summary_mode() {
  static const SweepPlan plan = small_plan();
  return plan;
}

std::string sweep_dir(const std::string& name) {
  const std::string dir = scratch_dir() + "/" + name;
  std::filesystem::create_directories(dir);
  return dir;
}

void manifest_mode(const std::string& text) {
  const std::string dir = sweep_dir("manifest");
  write_file(dir + "/manifest.json", text);
  SweepPlan plan;
  try {
    plan = read_sweep_manifest(dir);
  } catch (const std::runtime_error&) {
    return;  // collect_command: "not a sweep directory" / KEY: missing or of the wrong type
  }
  std::vector<std::size_t> all;
  for (const SweepRun& run : plan.runs) {
    if (!is_sweep_run_id(run.id)) {
      std::cerr << "fuzz: read_sweep_manifest passed the run id '" << run.id << "'\n";
      std::abort();
    }
    all.push_back(run.index);
  }
  (void)sweep_results(plan, dir, all);
}

void results_mode(const std::string& text) {
  CsvTable table;
  try {
    table = parse_csv(text, "results.csv");
  } catch (const std::runtime_error&) {
    return;
  }
  for (const std::string& column : table.header) {
    (void)table.text(column);
    (void)table.numbers(column);
  }
  if (table.header.empty()) return;  // an empty file: csv_text writes one empty header cell
  const CsvTable back = parse_csv(csv_text(table), "results.csv (written back)");
  if (back.header != table.header || back.rows != table.rows) {
    std::cerr << "fuzz: results.csv does not survive csv_text + parse_csv\n";
    std::abort();
  }
}

void summary_mode(const std::string& text) {
  const SweepPlan& plan = plan_of_summary_mode();
  const std::string dir = sweep_dir("summary");
  static const bool written = (write_sweep_manifest(plan, dir), true);
  (void)written;
  const std::string run_dir = dir + "/" + plan.runs[0].dir();
  std::filesystem::create_directories(run_dir);
  write_file(run_dir + "/summary.json", text);
  nlohmann::json summary;
  (void)run_is_complete(run_dir, &summary);
  (void)sweep_results(plan, dir, {0, 1});
}

}  // namespace

void write_seeds(const std::string& dir) {
  const SweepPlan plan = small_plan();
  const std::string sweep = scratch_dir() + "/seed_sweep";
  write_sweep_manifest(plan, sweep);
  write_seed(dir, "manifest.json", std::string(1, '\0') + read_file(sweep + "/manifest.json"));
  const std::string summary =
      R"({"outcome": "ok", "seed": 1, "steps": 200, "sim_time_s": 2.0, "wall_time_s": 0.5,)"
      R"( "real_time_factor": 4.0, "metrics": {"caught": true, "miss_m": 0.012, "n": 3,)"
      R"( "label": "a,b \"q\""}})";
  write_seed(dir, "summary.json", std::string(1, '\2') + summary);
  write_seed(dir, "summary_error.json",
             std::string(1, '\2') + R"({"outcome": "error", "message": "x", "metrics": {}})");
  // results.csv as collect writes it, from the summary above.
  std::filesystem::create_directories(sweep + "/" + plan.runs[1].dir());
  write_file(sweep + "/" + plan.runs[1].dir() + "/summary.json", summary);
  write_seed(dir, "results.csv",
             std::string(1, '\1') + csv_text(sweep_results(plan, sweep, {0, 1})));
  write_seed(dir, "results_quoted.csv",
             std::string(1, '\1') + "a,\"b,c\",d\r\n1,\"x\"\"y\",\n\"multi\nline\",2e3,nan\n");
}

}  // namespace vtr::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 3) {
      case 0:
        vtr::fuzz::manifest_mode(text);
        break;
      case 1:
        vtr::fuzz::results_mode(text);
        break;
      default:
        vtr::fuzz::summary_mode(text);
        break;
    }
  } catch (const vtr::InputError&) {
  } catch (const std::exception& e) {
    vtr::fuzz::unexpected(data[0] % 3 == 0   ? "reading manifest.json"
                          : data[0] % 3 == 1 ? "reading results.csv"
                                             : "reading a run's summary.json",
                          e);
  }
  return 0;
}
