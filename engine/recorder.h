// The run directory: summary.json, scenario.resolved.yaml, truth.csv and events.jsonl.
#pragma once

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

#include "engine/atomic_file.h"
#include "engine/scenario.h"
#include "engine/world.h"

namespace vtr {

/// What summary.json reports about a finished (or failed) run.
struct RunSummary {
  std::string outcome = "ok";                          ///< "ok", "error" or "interrupted"
  std::string message;                                 ///< why it is not ok; empty when ok
  double sim_time_s = 0.0;                             ///< simulated seconds
  double wall_time_s = 0.0;                            ///< wall-clock seconds (not deterministic)
  std::int64_t steps = 0;                              ///< physics steps taken
  nlohmann::json metrics = nlohmann::json::object();   ///< scenario metrics
  nlohmann::json frames = nlohmann::json::object();    ///< frames written per sensor
  nlohmann::json warnings = nlohmann::json::object();  ///< warnings counted per kind
};

/// Writes one run directory. Every file is complete under its final name or absent:
/// streams go to *.partial and are renamed by finish(); summary.json is written last, so its
/// presence marks a finished run.
class RunRecorder {
 public:
  /// Creates the files in `run_dir` (which must exist) and writes scenario.resolved.yaml and the
  /// truth.csv header. Records every non-static body of `world`.
  RunRecorder(const std::string& run_dir, const Scenario& scenario, const World& world);

  /// Appends one truth.csv row at the world's current time.
  void record_truth(const World& world);
  /// Appends one line to events.jsonl: {"t_s": t, "type": type, ...fields}.
  void record_event(double t_s, const std::string& type,
                    const nlohmann::json& fields = nlohmann::json::object());
  /// Commits the streams and writes summary.json. Call exactly once. A stream that could not
  /// be written turns `summary` into outcome "error" with the file and the OS reason; a
  /// summary.json that cannot be written throws WriteError.
  void finish(RunSummary& summary);

 private:
  std::string run_dir_;
  const Scenario& scenario_;
  std::vector<std::size_t> recorded_bodies_;
  StreamedFile truth_;
  StreamedFile events_;
};

/// Version string of this build ("0.1.0").
const char* vtr_version();

}  // namespace vtr
