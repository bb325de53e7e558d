// `vtr report`.
#pragma once

#include <string>

namespace vtr {

/// Options of `vtr report`.
struct ReportCommand {
  std::string dir;      ///< a run directory or a sweep directory
  std::string axes;     ///< "X,Y": heat-map axes of a sweep; empty = the first two axes
  std::string success;  ///< "COLUMN=VALUE" that marks a successful run; empty = outcome=captured
  std::string metric;   ///< error metric drawn against each parameter; empty = the default
};

/// Writes DIR/report.html (and its figures) for a run or a sweep directory; prints its path.
int report_command(const ReportCommand& command);

}  // namespace vtr
