// `vtr report` for one run directory: figures (PNG + SVG) under RUN/report/ and RUN/report.html.
#pragma once

#include <string>

namespace vtr {

/// What to draw.
struct RunReportOptions {
  int strip_frames = 8;  ///< overlay frames in the strip (evenly spaced over the run)
};

/// Writes RUN/report/*.png|svg and RUN/report.html from summary.json, truth.csv and, when the
/// run has them, estimates.csv and overlay frames. Returns the path of report.html. Throws
/// std::runtime_error when RUN is not a finished run directory.
std::string write_run_report(const std::string& run_dir, const RunReportOptions& options = {});

}  // namespace vtr
