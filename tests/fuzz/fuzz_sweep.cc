// Sweep file text -> plan, as `vtr sweep FILE` does before it runs anything
// (apps/sweep_commands.cc): load_sweep_text, plan_sweep, each run's --set list; for plans of up to
// 64 runs also the manifest that `vtr sweep` writes and `vtr collect` reads back, which must give
// the same runs. The base scenario path resolves against the shipped scenarios/sweeps/ folder.
// Expected: a plan or vtr::InputError; anything else (or a manifest that reads back differently) is
// a finding.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include "engine/input_error.h"
#include "engine/sweep/sweep_plan.h"
#include "engine/sweep/sweep_record.h"
#include "engine/sweep/sweep_spec.h"
#include "tests/fuzz/fuzz_support.h"

namespace vtr::fuzz {

void write_seeds(const std::string& dir) {
  for (const std::string& path : files_in(source_dir() + "/scenarios/sweeps", {".yaml"}))
    write_seed(dir, std::filesystem::path(path).filename().string(), read_file(path));
  const std::string head = "name: s\nscenario: ../ground_test_fov30.yaml\n";
  write_seed(dir, "random_normal_choice.yaml",
             head +
                 "set: [duration_s=3]\nrandom:\n  samples: 4\n  seed: 3\n  axes:\n"
                 "    sensors.lidar.noise.range_sigma_m: {normal: [0.1, 0.02]}\n"
                 "    environment.turbulence.model: {choice: [none, dryden]}\nseeds: [5, 9]\n");
  write_seed(dir, "grid_lists.yaml",
             head +
                 "grid:\n  entities.drogue.position_m: [[0, 0, 1], [1, 0, 1]]\n"
                 "  sensors.lidar.fov_deg: [9, 30]\n");
}

}  // namespace vtr::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string base_dir = vtr::fuzz::source_dir() + "/scenarios/sweeps";
  const std::string text(reinterpret_cast<const char*>(data), size);
  vtr::SweepPlan plan;
  try {
    const vtr::SweepSpec spec = vtr::load_sweep_text(text, "fuzz_sweep.yaml", base_dir);
    // Valid plans of 10^5 to 10^6 runs take tens of seconds under ASan: a "hang" of the harness,
    // not of vtr. Larger ones must be refused by plan_sweep, at once.
    const std::uint64_t runs = vtr::sweep_run_count(spec);
    if (runs > 100000 && runs <= vtr::kMaxSweepRuns) return 0;
    plan = vtr::plan_sweep(spec);
  } catch (const vtr::InputError&) {
    return 0;
  } catch (const std::exception& e) {
    vtr::fuzz::unexpected("load_sweep_text / plan_sweep", e);
  }
  for (const vtr::SweepRun& run : plan.runs) {
    if (!vtr::is_sweep_run_id(run.id)) std::abort();
    (void)run.overrides(plan.spec);
  }
  if (plan.runs.size() > 64) return 0;
  const std::string dir = vtr::fuzz::scratch_dir() + "/sweep";
  try {
    vtr::write_sweep_manifest(plan, dir);
    const vtr::SweepPlan back = vtr::read_sweep_manifest(dir);
    bool same = back.spec.name == plan.spec.name && back.spec.set == plan.spec.set &&
                back.axes == plan.axes && back.runs.size() == plan.runs.size();
    for (std::size_t i = 0; same && i < plan.runs.size(); ++i)
      same = back.runs[i].id == plan.runs[i].id && back.runs[i].seed == plan.runs[i].seed &&
             back.runs[i].params == plan.runs[i].params;
    if (!same) {
      std::cerr << "fuzz: the manifest of a valid plan reads back differently\n";
      std::abort();
    }
  } catch (const std::exception& e) {
    vtr::fuzz::unexpected("write_sweep_manifest / read_sweep_manifest of a valid plan", e);
  }
  return 0;
}
