// Shared by the sweep tests (sweep_test, sweep_slurm_test, slurm_cluster_test): a small sweep
// file over the ground test, results.csv without its wall-clock columns, complete runs. Link
// vtr_sweep.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "engine/csv_table.h"
#include "engine/sweep/sweep_record.h"

namespace vtr::test {

/// Writes DIR/sweep.yaml: the ground test (scenarios/ground_test_fov30.yaml, named relative to
/// DIR) with runs of `duration_s` simulated seconds, no frames or overlays recorded, over the
/// lens FOVs `fovs` (a YAML list) x `seeds` seeds. Returns its path.
inline std::string write_ground_test_sweep(const std::string& dir, double duration_s,
                                           const std::string& fovs = "[30, 45]", int seeds = 3) {
  const std::string scenario =
      std::filesystem::relative(VTR_SOURCE_DIR "/scenarios/ground_test_fov30.yaml", dir).string();
  std::ofstream(dir + "/sweep.yaml")
      << "name: small\nscenario: " << scenario << "\nset: {duration_s: " << duration_s
      << ", sensors.lidar.record: false, record.overlay: false}\n"
      << "grid:\n  sensors.lidar.fov_deg: " << fovs << "\nseeds: " << seeds << "\n";
  return dir + "/sweep.yaml";
}

/// A results table without the columns that hold wall-clock measurements (is_wall_clock_column):
/// what two runs of the same sweep must agree on.
inline CsvTable results_without_wall_clock(const std::string& path) {
  CsvTable table = read_csv_file(path);
  for (int c = static_cast<int>(table.header.size()) - 1; c >= 0; --c) {
    if (!is_wall_clock_column(table.header[c])) continue;
    table.header.erase(table.header.begin() + c);
    for (auto& row : table.rows) row.erase(row.begin() + c);
  }
  return table;
}

/// How many run directories under DIR/runs hold a complete run (run_is_complete).
inline std::size_t complete_run_count(const std::string& sweep_dir) {
  std::size_t n = 0;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(sweep_dir + "/runs", ec))
    n += run_is_complete(entry.path().string());
  return n;
}

}  // namespace vtr::test
