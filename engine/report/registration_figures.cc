#include "engine/report/registration_figures.h"

#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "engine/number_format.h"
#include "engine/plot/line_plot.h"
#include "engine/report/report_figure.h"

namespace vtr {
namespace {

const std::array<std::array<int, 3>, 4> kMethodColours = {
    {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {148, 103, 189}}};

// The methods in order of first appearance.
std::vector<std::string> methods_of(const std::vector<std::string>& column) {
  std::vector<std::string> methods;
  for (const std::string& m : column) {
    bool known = false;
    for (const std::string& k : methods) known = known || k == m;
    if (!known) methods.push_back(m);
  }
  return methods;
}

std::array<int, 3> colour(std::size_t k) {
  return kMethodColours[k % kMethodColours.size()];
}

}  // namespace

bool is_registration_estimates(const CsvTable& est) {
  return est.has("method") && est.has("mse_m2") && est.has("range_m") && est.has("registered");
}

void registration_error_figures(const CsvTable& est, const std::string& fig_dir,
                                HtmlReport& report) {
  const std::vector<std::string> method = est.text("method");
  const std::vector<double> range = est.numbers("range_m"), registered = est.numbers("registered"),
                            position = est.numbers("position_error_m"),
                            angle = est.numbers("angle_error_deg"), mse = est.numbers("mse_m2");
  report.heading("Registration");
  if (method.empty()) {
    report.paragraph("No LiDAR frames in this run.");
    return;
  }
  const std::vector<std::string> methods = methods_of(method);
  LinePlot position_plot{
      "Receiver position error against range", "range to the IMU (m)", "position error (m)", {}};
  LinePlot angle_plot{
      "Receiver attitude error against range", "range to the IMU (m)", "attitude error (deg)", {}};
  LinePlot mse_plot{"Algorithm 1 MSE against range", "range to the IMU (m)", "MSE (m^2)", {}};
  LinePlot fraction_plot{
      "Frames registered per 5 m of range", "range to the IMU (m)", "fraction registered", {}};
  std::string counts;
  for (std::size_t k = 0; k < methods.size(); ++k) {
    PlotSeries p{methods[k], {}, {}, colour(k), true}, a = p, m = p;
    std::map<long, std::array<double, 2>> bins;  // 5 m bin -> {frames, registered}
    std::size_t frames = 0, ok = 0;
    for (std::size_t i = 0; i < method.size(); ++i) {
      if (method[i] != methods[k] || !std::isfinite(range[i])) continue;
      ++frames;
      auto& bin = bins[static_cast<long>(std::floor(range[i] / 5.0))];
      bin[0] += 1.0;
      if (registered[i] > 0.5) {
        ++ok;
        bin[1] += 1.0;
        p.x.push_back(range[i]), p.y.push_back(position[i]);
        a.x.push_back(range[i]), a.y.push_back(angle[i]);
      }
      if (std::isfinite(mse[i])) m.x.push_back(range[i]), m.y.push_back(mse[i]);
    }
    PlotSeries f{methods[k], {}, {}, colour(k), false};
    for (const auto& [b, n] : bins) {
      f.x.push_back(5.0 * static_cast<double>(b) + 2.5);
      f.y.push_back(n[1] / n[0]);
    }
    counts += (counts.empty() ? "" : "; ") + methods[k] + " " + std::to_string(ok) + " of " +
              std::to_string(frames);
    if (!p.x.empty()) position_plot.series.push_back(p), angle_plot.series.push_back(a);
    if (!m.x.empty()) mse_plot.series.push_back(m);
    fraction_plot.series.push_back(f);
  }
  if (!position_plot.series.empty()) {
    add_line_figure(report, position_plot, fig_dir, "registration_position_error_vs_range",
                    "Position error of the receiver's IMU per registered frame against the true "
                    "range, per method (frames registered: " +
                        counts + ")");
    add_line_figure(report, angle_plot, fig_dir, "registration_angle_error_vs_range",
                    "Attitude error (angle of the error rotation) of the same frames");
  } else {
    report.paragraph("No method registered a frame (" + counts + ").");
  }
  if (!mse_plot.series.empty())
    add_line_figure(report, mse_plot, fig_dir, "registration_mse_vs_range",
                    "Seed 002 Algorithm 1: the mean squared distance of the sensed voxels to the "
                    "nearest reference point after the registration (the seed pose where none)");
  add_line_figure(report, fraction_plot, fig_dir, "registration_fraction_vs_range",
                  "Fraction of frames each method registered, per 5 m of true range (bin centres)");
}

void registration_cloud_figures(const CsvTable& clouds, const std::string& fig_dir,
                                HtmlReport& report) {
  const std::vector<std::string> method = clouds.text("method"), cloud = clouds.text("cloud");
  const std::vector<double> x = clouds.numbers("x_m"), y = clouds.numbers("y_m"),
                            z = clouds.numbers("z_m"), range = clouds.numbers("range_m"),
                            frame = clouds.numbers("frame");
  const std::vector<std::string> methods = methods_of(method);
  for (std::size_t k = 0; k < methods.size(); ++k) {
    PlotSeries sensed_top{"sensed voxels", {}, {}, {0, 0, 0}, true};
    PlotSeries reference_top{"registered reference", {}, {}, colour(k), true};
    PlotSeries sensed_side = sensed_top, reference_side = reference_top;
    double at_range = 0.0, at_frame = 0.0;
    for (std::size_t i = 0; i < method.size(); ++i) {
      if (method[i] != methods[k]) continue;
      at_range = range[i], at_frame = frame[i];
      const bool sensed = cloud[i] == "sensed";
      (sensed ? sensed_top : reference_top).x.push_back(x[i]);
      (sensed ? sensed_top : reference_top).y.push_back(y[i]);
      (sensed ? sensed_side : reference_side).x.push_back(x[i]);
      (sensed ? sensed_side : reference_side).y.push_back(z[i]);
    }
    if (sensed_top.x.empty()) continue;
    const std::string where = "frame " + format_number(at_frame) + " at " +
                              format_number(std::round(at_range * 10.0) / 10.0) + " m";
    LinePlot top{methods[k] + ": top view, " + where,
                 "x (m, tanker frame, forward)",
                 "y (m, tanker frame, left)",
                 {},
                 true,
                 false};
    LinePlot side{methods[k] + ": side view, " + where,
                  "x (m, tanker frame, forward)",
                  "z (m, tanker frame, up)",
                  {},
                  true,
                  false};
    if (!reference_top.x.empty()) {
      top.series.push_back(reference_top);
      side.series.push_back(reference_side);
    }
    top.series.push_back(sensed_top);
    side.series.push_back(sensed_side);
    const std::string note = reference_top.x.empty()
                                 ? " (no registration in any frame: the sensed voxels alone)"
                                 : " over the reference model's voxels moved by the registration";
    add_line_figure(report, top, fig_dir, "registration_cloud_top_" + methods[k],
                    "The sensed voxels of " + where + note + ", seen from above");
    add_line_figure(report, side, fig_dir, "registration_cloud_side_" + methods[k],
                    "The same from the side");
  }
}

}  // namespace vtr
