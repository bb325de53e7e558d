// The files of a sweep directory: manifest.json, sweep.resolved.yaml, results.csv, and the test
// for a finished run.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "engine/csv_table.h"
#include "engine/sweep/sweep_plan.h"

namespace vtr {

/// True when RUN_DIR/summary.json is a complete summary of a run that ended (outcome "ok" or
/// "error"). An interrupted or half-written run is not complete. Fills `summary` when given.
bool run_is_complete(const std::string& run_dir, nlohmann::json* summary = nullptr);

/// Writes DIR/manifest.json (every run: index, id, dir, seed, params) and DIR/sweep.resolved.yaml
/// (the sweep with every sampled value written out), atomically.
void write_sweep_manifest(const SweepPlan& plan, const std::string& sweep_dir);

/// Reads DIR/manifest.json back into a plan (spec name, scenario, set and axes; the runs).
/// Throws std::runtime_error when DIR is not a sweep directory.
SweepPlan read_sweep_manifest(const std::string& sweep_dir);

/// The results table of the complete runs among `runs`: run_id, index, seed, one column per
/// axis, status, every deterministic summary metric (sorted by name), sim_time_s, steps, then the
/// wall-clock columns wall_time_s and real_time_factor and the wall-clock metrics (names ending
/// in "_wall_ms", sorted). Rows follow the run index.
CsvTable sweep_results(const SweepPlan& plan, const std::string& sweep_dir,
                       const std::vector<std::size_t>& runs);

/// Names of the results columns that hold wall-clock measurements (not deterministic), besides
/// the metrics that is_wall_clock_metric names.
const std::vector<std::string>& wall_clock_columns();

/// True for a summary metric measured on the wall clock (its name ends in "_wall_ms", e.g. a
/// pipeline's run time per frame): not deterministic, kept apart in results.csv.
bool is_wall_clock_metric(const std::string& name);

/// True for any results column holding a wall-clock measurement (either kind above).
bool is_wall_clock_column(const std::string& name);

}  // namespace vtr
