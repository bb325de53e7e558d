#include "apps/report_command.h"

#include <filesystem>
#include <iostream>

#include "engine/input_error.h"
#include "engine/report/run_report.h"
#include "engine/report/sweep_report.h"

namespace vtr {
int report_command(const ReportCommand& command) {
  namespace fs = std::filesystem;
  const bool is_sweep = fs::exists(command.dir + "/manifest.json");
  const bool is_run = fs::exists(command.dir + "/summary.json");
  if (!is_sweep && !is_run)
    throw_option_error("dir",
                       command.dir +
                           " is neither a run directory (summary.json) nor a sweep directory "
                           "(manifest.json)");
  try {
    if (is_run) {
      std::cout << write_run_report(command.dir) << std::endl;
      return 0;
    }
    SweepReportOptions options;
    if (!command.axes.empty()) {
      const std::size_t comma = command.axes.find(',');
      if (comma == std::string::npos) throw_option_error("--axes", "expected X,Y (two axis paths)");
      options.x_axis = command.axes.substr(0, comma);
      options.y_axis = command.axes.substr(comma + 1);
    }
    if (!command.success.empty()) {
      const std::size_t eq = command.success.find('=');
      if (eq == std::string::npos)
        throw_option_error("--success", "expected COLUMN=VALUE, e.g. outcome=captured");
      options.success_column = command.success.substr(0, eq);
      options.success_value = command.success.substr(eq + 1);
    }
    if (!command.metric.empty()) options.error_metric = command.metric;
    std::cout << write_sweep_report(command.dir, options) << std::endl;
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& e) {
    SourceLocation loc;
    loc.file = command.dir;
    throw InputError(loc, "", e.what());
  }
  return 0;
}

}  // namespace vtr
