#include "engine/report/sweep_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "engine/atomic_file.h"
#include "engine/csv_table.h"
#include "engine/did_you_mean.h"
#include "engine/input_error.h"
#include "engine/number_format.h"
#include "engine/plot/heat_map.h"
#include "engine/plot/line_plot.h"
#include "engine/report/html_report.h"
#include "engine/report/report_figure.h"
#include "engine/sweep/sweep_record.h"

namespace vtr {
namespace {

// The levels of one axis: its distinct values in run order, or 5 equal-width bins when a
// numeric axis has more than 8 distinct values (random axes).
struct AxisLevels {
  std::vector<std::string> labels;
  std::vector<double> centres;            ///< numeric position of each level (NaN for text)
  std::vector<std::size_t> level_of_row;  ///< results row -> level
};

AxisLevels axis_levels(const CsvTable& results, const std::string& axis) {
  AxisLevels levels;
  const std::vector<std::string> text = results.text(axis);
  const std::vector<double> numbers = results.numbers(axis);
  std::vector<std::string> distinct;
  for (const std::string& v : text)
    if (std::find(distinct.begin(), distinct.end(), v) == distinct.end()) distinct.push_back(v);
  const bool numeric =
      std::all_of(numbers.begin(), numbers.end(), [](double v) { return std::isfinite(v); });
  if (numeric && distinct.size() > 8) {
    const double lo = *std::min_element(numbers.begin(), numbers.end());
    const double hi = *std::max_element(numbers.begin(), numbers.end());
    const int bins = 5;
    const double width = (hi - lo) / bins;
    for (int b = 0; b < bins; ++b) {
      char label[64];
      std::snprintf(label, sizeof label, "%.2g-%.2g", lo + b * width, lo + (b + 1) * width);
      levels.labels.push_back(label);
      levels.centres.push_back(lo + (b + 0.5) * width);
    }
    for (double v : numbers)
      levels.level_of_row.push_back(
          static_cast<std::size_t>(std::clamp(static_cast<int>((v - lo) / width), 0, bins - 1)));
    return levels;
  }
  if (numeric) {
    std::sort(distinct.begin(), distinct.end(), [](const std::string& a, const std::string& b) {
      return std::stod(a) < std::stod(b);
    });
  }
  levels.labels = distinct;
  for (const std::string& v : distinct) levels.centres.push_back(numeric ? std::stod(v) : NAN);
  for (const std::string& v : text)
    levels.level_of_row.push_back(static_cast<std::size_t>(
        std::find(distinct.begin(), distinct.end(), v) - distinct.begin()));
  return levels;
}

std::string percent(double fraction) {
  char text[16];
  std::snprintf(text, sizeof text, "%.0f%%", 100.0 * fraction);
  return text;
}

// The mean of the error metric in each cell of the success map's grid, small values green.
void error_heat_map(HeatMap map, const std::vector<std::vector<double>>& sum,
                    const std::vector<std::vector<double>>& n, const std::string& metric,
                    const std::string& fig_dir, HtmlReport& report) {
  map.title = "Mean " + metric;
  map.low_is_good = true;
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < map.values.size(); ++i) {
    for (std::size_t j = 0; j < map.values[i].size(); ++j) {
      map.values[i][j] = n[i][j] > 0 ? sum[i][j] / n[i][j] : NAN;
      char text[32] = "";
      if (n[i][j] > 0) std::snprintf(text, sizeof text, "%.3g", map.values[i][j]);
      map.text[i][j] = text;
      if (n[i][j] > 0) lo = std::min(lo, map.values[i][j]), hi = std::max(hi, map.values[i][j]);
    }
  }
  if (!std::isfinite(lo)) return;  // no run has the metric
  map.value_min = lo;
  map.value_max = hi;
  write_heat_map(map, fig_dir + "/error_heat_map.svg");
  write_heat_map(map, fig_dir + "/error_heat_map.png");
  report.heading("Mean " + metric + " over " + map.x_label + " and " + map.y_label);
  report.figure(fig_dir + "/error_heat_map.png",
                "Mean " + metric + " of the runs in each cell (green: smallest, red: largest)",
                fig_dir + "/error_heat_map.svg");
}

}  // namespace

std::string write_sweep_report(const std::string& sweep_dir, const SweepReportOptions& options) {
  namespace fs = std::filesystem;
  const SweepPlan plan = read_sweep_manifest(sweep_dir);
  if (!fs::exists(sweep_dir + "/results.csv"))
    throw std::runtime_error(sweep_dir + ": no results.csv (run `vtr collect " + sweep_dir + "`)");
  const CsvTable results = read_csv_file(sweep_dir + "/results.csv");
  if (results.rows.empty()) throw std::runtime_error(sweep_dir + ": results.csv has no runs");
  const auto require_column = [&](const std::string& column, const std::string& option) {
    if (results.has(column)) return;
    SourceLocation loc;
    loc.file = "<command line>";
    std::string known;
    for (const std::string& c : results.header) known += (known.empty() ? "" : ", ") + c;
    throw InputError(loc, option,
                     "results.csv has no column '" + column + "'" +
                         did_you_mean(column, results.header) + "; its columns: " + known);
  };
  if (options.success_column_given) require_column(options.success_column, "--success");
  if (options.error_metric_given) require_column(options.error_metric, "--metric");
  for (const std::string& axis : {options.x_axis, options.y_axis}) {
    if (!axis.empty() && std::find(plan.axes.begin(), plan.axes.end(), axis) == plan.axes.end()) {
      SourceLocation loc;
      loc.file = "<command line>";
      throw InputError(
          loc, "--axes",
          "no sweep axis '" + axis + "' in " + sweep_dir + did_you_mean(axis, plan.axes));
    }
  }
  const std::string fig_dir = sweep_dir + "/report";
  fs::create_directories(fig_dir);

  std::vector<bool> success;
  const bool has_column = results.has(options.success_column);
  const std::vector<std::string> verdict =
      results.text(has_column ? options.success_column : "status");
  for (const std::string& v : verdict)
    success.push_back(has_column ? v == options.success_value : v == "ok");
  const std::string success_text =
      has_column ? options.success_column + " = " + options.success_value : "status = ok";
  std::size_t successes =
      static_cast<std::size_t>(std::count(success.begin(), success.end(), true));

  HtmlReport report("vtr sweep report: " + plan.spec.name);
  report.paragraph(std::to_string(results.rows.size()) + " of " + std::to_string(plan.runs.size()) +
                   " runs complete; base scenario " + plan.spec.scenario + "; success (" +
                   success_text + ") in " + std::to_string(successes) + " runs (" +
                   percent(static_cast<double>(successes) / results.rows.size()) + ").");
  const std::string x_axis = !options.x_axis.empty() ? options.x_axis
                             : plan.axes.empty()     ? ""
                                                     : plan.axes[0];
  std::string y_axis = options.y_axis;
  if (y_axis.empty())
    for (const std::string& a : plan.axes)
      if (a != x_axis) {
        y_axis = a;
        break;
      }
  const bool has_error = results.has(options.error_metric);
  const std::vector<double> error =
      has_error ? results.numbers(options.error_metric) : std::vector<double>{};

  if (!x_axis.empty() && !y_axis.empty()) {
    const AxisLevels xs = axis_levels(results, x_axis), ys = axis_levels(results, y_axis);
    HeatMap map;
    map.title = "Success rate (" + success_text + ")";
    map.x_label = x_axis;
    map.y_label = y_axis;
    map.x_ticks = xs.labels;
    map.y_ticks = ys.labels;
    std::vector<std::vector<double>> hits(ys.labels.size(), std::vector<double>(xs.labels.size()));
    std::vector<std::vector<double>> runs = hits, error_sum = hits, error_n = hits;
    for (std::size_t r = 0; r < results.rows.size(); ++r) {
      const std::size_t i = ys.level_of_row[r], j = xs.level_of_row[r];
      runs[i][j] += 1;
      hits[i][j] += success[r];
      if (has_error && std::isfinite(error[r])) error_sum[i][j] += error[r], error_n[i][j] += 1;
    }
    CsvTable cells;
    cells.header = {x_axis, y_axis, "runs", "success_rate"};
    if (has_error) cells.header.push_back("mean " + options.error_metric);
    map.values.assign(ys.labels.size(), std::vector<double>(xs.labels.size(), NAN));
    map.text.assign(ys.labels.size(), std::vector<std::string>(xs.labels.size()));
    for (std::size_t i = 0; i < ys.labels.size(); ++i) {
      for (std::size_t j = 0; j < xs.labels.size(); ++j) {
        if (runs[i][j] == 0) continue;
        const double rate = hits[i][j] / runs[i][j];
        map.values[i][j] = rate;
        map.text[i][j] = percent(rate) + " (" + format_number(hits[i][j]) + "/" +
                         format_number(runs[i][j]) + ")";
        std::vector<std::string> row = {xs.labels[j], ys.labels[i], format_number(runs[i][j]),
                                        format_number(rate)};
        if (has_error)
          row.push_back(error_n[i][j] > 0 ? format_number(error_sum[i][j] / error_n[i][j]) : "");
        cells.rows.push_back(row);
      }
    }
    write_heat_map(map, fig_dir + "/success_heat_map.svg");
    write_heat_map(map, fig_dir + "/success_heat_map.png");
    report.heading("Success over " + x_axis + " and " + y_axis);
    report.figure(
        fig_dir + "/success_heat_map.png",
        "Share of runs with " + success_text + " in each cell, over every other axis and seed",
        fig_dir + "/success_heat_map.svg");
    report.table(cells, true);
    if (has_error) error_heat_map(map, error_sum, error_n, options.error_metric, fig_dir, report);
  }

  if (has_error) {
    report.heading(options.error_metric + " against each parameter");
    for (std::size_t a = 0; a < plan.axes.size(); ++a) {
      const std::string& axis = plan.axes[a];
      const std::vector<double> x = results.numbers(axis);
      if (!std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); })) continue;
      const AxisLevels levels = axis_levels(results, axis);
      std::vector<double> sum(levels.labels.size()), n(levels.labels.size()), mean_x, mean_y;
      for (std::size_t r = 0; r < results.rows.size(); ++r) {
        if (!std::isfinite(error[r])) continue;
        sum[levels.level_of_row[r]] += error[r];
        n[levels.level_of_row[r]] += 1;
      }
      for (std::size_t k = 0; k < levels.labels.size(); ++k)
        if (n[k] > 0) mean_x.push_back(levels.centres[k]), mean_y.push_back(sum[k] / n[k]);
      LinePlot plot{options.error_metric + " against " + axis.substr(axis.rfind('.') + 1),
                    axis,
                    options.error_metric,
                    {{"each run", x, error, {120, 120, 120}, true},
                     {"mean", mean_x, mean_y, {214, 39, 40}, false}}};
      // Values spread over more than two decades (thresholds, gains) read best on a log axis.
      const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
      plot.log_x = *lo > 0 && *hi / *lo > 100.0;
      const std::string name = "error_vs_axis_" + std::to_string(a);
      add_line_figure(report, plot, fig_dir, name,
                      options.error_metric + " of every run and the mean per value of " + axis);
    }
  }
  report.heading("Every run (click a header to sort)");
  report.table(results, true);
  const std::string path = sweep_dir + "/report.html";
  write_file_atomic(path, report.html());
  return path;
}

}  // namespace vtr
