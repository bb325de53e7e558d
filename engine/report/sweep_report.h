// `vtr report` for a sweep directory: success heat map, error against each parameter and a
// sortable results table, as SWEEP/report/*.png|svg and SWEEP/report.html.
#pragma once

#include <string>

namespace vtr {

/// What to draw.
struct SweepReportOptions {
  std::string x_axis;  ///< heat-map columns: an axis path; empty = the first axis
  std::string y_axis;  ///< heat-map rows: an axis path; empty = the second axis
  std::string success_column = "outcome";  ///< results column that says whether a run succeeded
  std::string success_value = "captured";  ///< ... and the value that means success
  std::string error_metric = "center_error_px_mean";  ///< metric drawn against each parameter
  /// True when the user named success_column / error_metric: then a missing column is an error
  /// (with did-you-mean), not a fallback to `status` or to no error plots.
  bool success_column_given = false;
  bool error_metric_given = false;
};

/// Writes the sweep report from DIR/manifest.json and DIR/results.csv. Runs without the success
/// column count as successful when their status is "ok". Returns the path of report.html.
/// Throws std::runtime_error when DIR is not a collected sweep directory or an axis is unknown.
std::string write_sweep_report(const std::string& sweep_dir, const SweepReportOptions& options);

}  // namespace vtr
