#include "apps/report_command.h"

#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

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
  // A report that fails leaves nothing behind: no empty report/ folder, no half of the figures.
  const std::string figures = command.dir + "/report";
  const bool had_figures = fs::exists(figures);
  struct RemoveOnFailure {
    std::string path;
    bool armed;
    ~RemoveOnFailure() {
      std::error_code ec;
      if (armed) fs::remove_all(path, ec);
    }
  } cleanup{figures, !had_figures};
  try {
    if (is_run) {
      const std::string page = write_run_report(command.dir);
      cleanup.armed = false;
      std::cout << page << std::endl;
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
      options.success_column_given = true;
    }
    if (!command.metric.empty()) {
      options.error_metric = command.metric;
      options.error_metric_given = true;
    }
    const std::string page = write_sweep_report(command.dir, options);
    cleanup.armed = false;
    std::cout << page << std::endl;
  } catch (const InputError&) {
    throw;
  } catch (const nlohmann::json::exception&) {
    // A manifest or summary of the wrong shape that a reader did not check: name the directory,
    // not the JSON library's text.
    SourceLocation loc;
    loc.file = command.dir;
    throw InputError(loc, "", "a JSON file here does not have the shape vtr writes");
  } catch (const std::runtime_error& e) {
    SourceLocation loc;
    loc.file = command.dir;
    throw InputError(loc, "", e.what());
  }
  return 0;
}

}  // namespace vtr
