#include "engine/report/run_report.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "engine/atomic_file.h"
#include "engine/csv_table.h"
#include "engine/input_error.h"
#include "engine/number_format.h"
#include "engine/plot/line_plot.h"
#include "engine/report/html_report.h"
#include "engine/report/registration_figures.h"
#include "engine/report/report_figure.h"

namespace vtr {
namespace {

namespace fs = std::filesystem;

const std::array<std::array<int, 3>, 6> kColours = {
    {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {148, 103, 189}, {255, 127, 14}, {0, 0, 0}}};

// The part of every entity that travelled farthest in truth.csv ("robot/head", "drogue/drogue");
// the first recorded part when none moved.
std::vector<std::string> entity_roots(const CsvTable& truth) {
  std::vector<std::string> roots, entities;
  std::vector<double> travelled;
  for (const std::string& column : truth.header) {
    const std::size_t dot = column.rfind(".x_m");
    if (dot == std::string::npos || dot + 4 != column.size()) continue;
    const std::string body = column.substr(0, dot);
    const std::string entity = body.substr(0, body.find('/'));
    const std::vector<double> x = truth.numbers(body + ".x_m"), y = truth.numbers(body + ".y_m"),
                              z = truth.numbers(body + ".z_m");
    double path = 0.0;
    for (std::size_t i = 1; i < x.size(); ++i)
      path += std::sqrt(std::pow(x[i] - x[i - 1], 2) + std::pow(y[i] - y[i - 1], 2) +
                        std::pow(z[i] - z[i - 1], 2));
    const auto known = std::find(entities.begin(), entities.end(), entity);
    if (known == entities.end()) {
      entities.push_back(entity);
      roots.push_back(body);
      travelled.push_back(path);
    } else if (path > travelled[known - entities.begin()] + 1e-9) {
      roots[known - entities.begin()] = body;
      travelled[known - entities.begin()] = path;
    }
  }
  return roots;
}

std::vector<double> every(const std::vector<double>& v, std::size_t stride) {
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); i += stride) out.push_back(v[i]);
  return out;
}

void trajectory_figures(const CsvTable& truth, const std::string& fig_dir, HtmlReport& report) {
  const std::vector<std::string> roots = entity_roots(truth);
  if (roots.empty()) return;
  const std::size_t stride = std::max<std::size_t>(1, truth.rows.size() / 2000);
  // Side view along the line from the first entity's start to the last one's.
  const std::vector<double> x0 = truth.numbers(roots.front() + ".x_m"),
                            y0 = truth.numbers(roots.front() + ".y_m"),
                            x1 = truth.numbers(roots.back() + ".x_m"),
                            y1 = truth.numbers(roots.back() + ".y_m");
  double ux = 1.0, uy = 0.0;
  if (!x0.empty() && std::hypot(x1[0] - x0[0], y1[0] - y0[0]) > 1e-6) {
    const double d = std::hypot(x1[0] - x0[0], y1[0] - y0[0]);
    ux = (x1[0] - x0[0]) / d, uy = (y1[0] - y0[0]) / d;
  }
  LinePlot top{"Trajectories, top view", "x (m, world)", "y (m, world)", {}, true, false, true};
  LinePlot side{"Trajectories, side view",
                "along-track (m, from the first entity's start)",
                "z (m, world)",
                {},
                false,
                false};
  for (std::size_t k = 0; k < roots.size(); ++k) {
    const std::vector<double> x = every(truth.numbers(roots[k] + ".x_m"), stride),
                              y = every(truth.numbers(roots[k] + ".y_m"), stride),
                              z = every(truth.numbers(roots[k] + ".z_m"), stride);
    std::vector<double> along(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) along[i] = (x[i] - x0[0]) * ux + (y[i] - y0[0]) * uy;
    const auto& rgb = kColours[k % kColours.size()];
    top.series.push_back({roots[k], x, y, rgb, false});
    side.series.push_back({roots[k], along, z, rgb, false});
  }
  report.heading("Trajectories");
  add_line_figure(report, top, fig_dir, "trajectories_top",
                  "Top view of each entity's most-travelled part (truth.csv)");
  add_line_figure(report, side, fig_dir, "trajectories_side",
                  "Side view along the line between the entities' start points");
}

// estimates.csv of the multicopter_boom pipeline: the marker pose error per frame, the receiver
// relative to the tanker and the formation and boom errors (seed 004).
void marker_pose_figures(const CsvTable& est, const std::string& fig_dir, HtmlReport& report) {
  const std::vector<double> t = est.numbers("t_s"), gated = est.numbers("gated");
  report.heading("Marker pose");
  if (t.empty()) {
    report.paragraph("No camera frames in this run.");
    return;
  }
  std::vector<double> gated_t, gated_y;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (gated[i] > 0.5) gated_t.push_back(t[i]), gated_y.push_back(0.0);
  LinePlot position{"Marker pose position error over time",
                    "time (s)",
                    "position error (m)",
                    {{"|estimated - true| receiver origin (m)", t, est.numbers("position_error_m"),
                      kColours[0], true}}};
  LinePlot angle{"Marker pose angle error over time",
                 "time (s)",
                 "angle error (deg)",
                 {{"rotation angle of R_est R_true^T (deg)", t, est.numbers("angle_error_deg"),
                   kColours[2], true}}};
  if (!gated_t.empty()) {
    position.series.push_back({"gated frame", gated_t, gated_y, kColours[1], true});
    angle.series.push_back({"gated frame", gated_t, gated_y, kColours[1], true});
  }
  add_line_figure(report, position, fig_dir, "marker_pose_position_error",
                  "Binocular LHM pose of the receiver in the left camera against truth, per frame "
                  "that passed the reprojection gate; " +
                      std::to_string(gated_t.size()) + " of " + std::to_string(t.size()) +
                      " frames gated (red, at 0)");
  add_line_figure(report, angle, fig_dir, "marker_pose_angle_error",
                  "Attitude error of the same poses (angle of the error rotation)");
  LinePlot side{
      "Receiver relative to the tanker, side view",
      "x (m, tanker frame, forward)",
      "z (m, tanker frame, up)",
      {{"truth", est.numbers("true_x_m"), est.numbers("true_z_m"), kColours[0], false},
       {"vision estimate", est.numbers("est_x_m"), est.numbers("est_z_m"), kColours[1], true}},
      true,
      false};
  add_line_figure(report, side, fig_dir, "receiver_relative_side",
                  "The receiver's origin in the tanker frame per frame: truth and the estimate "
                  "sent on (the tanker at 0, 0)");
  LinePlot errors{
      "Formation and boom errors over time",
      "time (s)",
      "distance (m)",
      {{"receiver to contact position (m)", t, est.numbers("formation_error_m"), kColours[0],
        false},
       {"boom tip to receptacle (m)", t, est.numbers("boom_error_m"), kColours[2], false}}};
  add_line_figure(report, errors, fig_dir, "formation_boom_errors",
                  "True formation error at the contact position and boom pointing error, per "
                  "frame");
}

void estimate_figures(const CsvTable& est, const std::string& fig_dir, HtmlReport& report) {
  if (est.has("position_error_m") && est.has("angle_error_deg") && est.has("gated"))
    return marker_pose_figures(est, fig_dir, report);
  if (!est.has("valid") || !est.has("true_range_m")) return;  // no drogue columns
  const std::vector<double> t = est.numbers("t_s"), valid = est.numbers("valid"),
                            range = est.numbers("true_range_m");
  report.heading("Perception");
  if (est.has("centre_error_px")) {
    const std::vector<double> px = est.numbers("centre_error_px"),
                              metres = est.numbers("centre_error_m");
    LinePlot plot{"Drogue centre error against range",
                  "true range (m)",
                  "centre error (px)",
                  {{"centre error (px)", range, px, kColours[0], true}}};
    add_line_figure(report, plot, fig_dir, "centre_error_vs_range",
                    "Centre error in pixels against the true range, one marker per detection");
    LinePlot m{"Drogue centre error against range (metres)",
               "true range (m)",
               "centre error (m)",
               {{"3-D centre error (m)", range, metres, kColours[2], true}}};
    std::string caption = "Centre error in metres (estimated 3-D centre against truth)";
    if (est.has("lateral_error_m")) {
      // Across the line of sight: the part the pixel error measures (pixel error x range / f).
      m.series.insert(m.series.begin(), {"lateral centre error (m)", range,
                                         est.numbers("lateral_error_m"), kColours[0], true});
      caption =
          "Centre error in metres: across the line of sight (lateral) and in 3-D; the 3-D error "
          "is mostly the range offset below";
    }
    add_line_figure(report, m, fig_dir, "centre_error_m_vs_range", caption);
  }
  if (est.has("range_error_m")) {
    LinePlot plot{
        "Range error against range",
        "true range (m)",
        "range error (m)",
        {{"|estimated - true range| (m)", range, est.numbers("range_error_m"), kColours[1], true}},
        false,
        false};
    std::string caption = "Absolute range error of the estimate against the true range";
    if (est.has("along_error_m")) {
      plot.series.push_back({"estimate - truth along the line of sight (m)", range,
                             est.numbers("along_error_m"), kColours[2], true});
      caption =
          "Range error of the estimate against the true range; signed along the line of sight, "
          "negative when the estimate is nearer the sensor than the canopy centre";
    }
    add_line_figure(report, plot, fig_dir, "range_error_vs_range", caption);
  }
  if (est.has("pixels_passed")) {
    std::vector<double> missed_t, missed_y;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (!(valid[i] > 0.5)) missed_t.push_back(t[i]), missed_y.push_back(0.0);
    LinePlot plot{
        "Detections over time",
        "time (s)",
        "pixels",
        {{"pixels above threshold", t, est.numbers("pixels_passed"), kColours[0], false}}};
    if (est.has("inliers"))
      plot.series.push_back({"circle-fit inliers", t, est.numbers("inliers"), kColours[2], false});
    if (!missed_t.empty())
      plot.series.push_back({"no detection", missed_t, missed_y, kColours[1], true});
    std::size_t detected = 0;
    for (double v : valid) detected += v > 0.5;
    add_line_figure(report, plot, fig_dir, "detections",
                    "Pixels passing the threshold and fit inliers per frame; " +
                        std::to_string(detected) + " of " + std::to_string(valid.size()) +
                        " frames gave an estimate");
  }
}

// The drogue in the last 3 m of the probe's closure (probe_drogue_approach runs): its true centre's
// displacement from where it was when the probe was 3 m short, against the probe's distance to
// the drogue plane: the receiver's bow wave pushing it away (issue 18 item 4).
void closure_figure(const CsvTable& est, const std::string& fig_dir, HtmlReport& report) {
  if (!est.has("probe_along_m") || !est.has("true_y_W_m")) return;
  const std::vector<double> along = est.numbers("probe_along_m"), x = est.numbers("true_x_W_m"),
                            y = est.numbers("true_y_W_m"), z = est.numbers("true_z_W_m");
  std::size_t start = along.size();
  for (std::size_t k = 0; k < along.size(); ++k)
    if (std::isfinite(along[k]) && along[k] <= 3.0 && along[k] > 0.0) {
      start = k;
      break;
    }
  if (start + 2 >= along.size()) return;
  std::vector<double> d, dx, dy, dz;
  for (std::size_t k = start; k < along.size() && std::isfinite(along[k]) && along[k] > 0.0; ++k) {
    d.push_back(along[k]);
    dx.push_back(x[k] - x[start]);
    dy.push_back(y[k] - y[start]);
    dz.push_back(z[k] - z[start]);
  }
  if (d.size() < 2) return;
  LinePlot plot{"Drogue displacement as the probe closes",
                "probe distance to the drogue plane (m)",
                "drogue displacement (m)",
                {{"forward (world x)", d, dx, kColours[0], false},
                 {"left (world y)", d, dy, kColours[1], false},
                 {"up (world z)", d, dz, kColours[2], false}}};
  plot.y_from_zero = true;
  add_line_figure(report, plot, fig_dir, "drogue_closure",
                  "The drogue's true centre from where it was with the probe 3 m short, over the "
                  "closure: in calm air this is the receiver's bow wave pushing it");
}

// hose.csv of the hose pipelines: where the drogue trails and how hard the hose pulls.
void hose_figures(const CsvTable& hose, const std::string& fig_dir, HtmlReport& report) {
  const std::vector<double> t = hose.numbers("t_s");
  report.heading("Hose and drogue");
  LinePlot trail{"Drogue offset from the hose exit (tanker frame)",
                 "time (s)",
                 "offset (m)",
                 {{"aft", t, hose.numbers("drogue_aft_m"), kColours[0], false},
                  {"below", t, hose.numbers("drogue_below_m"), kColours[1], false},
                  {"right", t, hose.numbers("drogue_right_m"), kColours[2], false}}};
  trail.legend_bottom = true;
  add_line_figure(report, trail, fig_dir, "drogue_trail",
                  "The drogue's coupling relative to the hose exit: aft, below and to the right");
  LinePlot tension{"Hose tension at the tanker",
                   "time (s)",
                   "tension (N)",
                   {{"exit tension (N)", t, hose.numbers("exit_tension_n"), kColours[0], false}}};
  add_line_figure(report, tension, fig_dir, "hose_tension",
                  "Force the hose pulls on the tanker (or on its reel) at the exit");
  if (!hose.has("gust_tanker_z_mps")) return;
  const std::vector<double> at_tanker = hose.numbers("gust_tanker_z_mps");
  if (std::all_of(at_tanker.begin(), at_tanker.end(), [](double g) { return g == 0.0; })) return;
  LinePlot gust{"Vertical gust at the tanker and at the drogue",
                "time (s)",
                "gust, up (m/s)",
                {{"at the tanker", t, at_tanker, kColours[0], false},
                 {"at the drogue", t, hose.numbers("gust_drogue_z_mps"), kColours[1], false}}};
  gust.legend_bottom = true;
  add_line_figure(report, gust, fig_dir, "hose_gust",
                  "Frozen turbulence: the drogue meets the tanker's gust later by its distance aft "
                  "over the airspeed");
}

void overlay_strip(const std::string& run_dir, int count, bool marker_frames, HtmlReport& report) {
  std::vector<std::string> overlays;
  std::error_code ec;
  if (fs::is_directory(run_dir + "/frames", ec)) {
    for (const auto& entry : fs::recursive_directory_iterator(run_dir + "/frames", ec)) {
      const std::string name = entry.path().filename().string();
      if (name.size() > 12 && name.substr(name.size() - 12) == "_overlay.png")
        overlays.push_back(entry.path().string());
    }
  }
  std::sort(overlays.begin(), overlays.end());
  report.heading(marker_frames ? "Camera frames" : "LiDAR frames");
  if (overlays.empty()) {
    report.paragraph(
        "No overlay frames in this run: record the sensor (record: true, record_every: K) and "
        "set record.overlay: true in the scenario to see them here.");
    return;
  }
  std::vector<std::string> chosen, captions;
  const std::size_t n = std::min<std::size_t>(overlays.size(), static_cast<std::size_t>(count));
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = n == 1 ? 0 : k * (overlays.size() - 1) / (n - 1);
    chosen.push_back(overlays[i]);
    captions.push_back(fs::path(overlays[i]).filename().string());
  }
  const std::string of_frames =
      std::to_string(n) + " of " + std::to_string(overlays.size()) + " recorded frames.";
  if (marker_frames) {
    report.paragraph(
        "Left camera: the detected blobs circled, green with the marker index when matched, grey "
        "otherwise. Right camera: the markers reprojected with the estimated pose, yellow for this "
        "frame's pose, orange for the last good one sent on by the gate (seed 004 Fig. 4); " +
        of_frames);
  } else {
    report.paragraph(
        "Left: intensity with the fitted circle and its centre in red. Right: the pixels of the "
        "fit coloured by range, those that passed the threshold but were left out of the fit in "
        "grey, the circle in white (seed 000 Fig. 14 and 17); " +
        of_frames);
  }
  report.image_strip(chosen, captions);
}

// summary.json as vtr writes it: an object whose keys read here have their types. Anything else
// (an edited or foreign file) is bad input, not a crash in the JSON library.
void check_summary_shape(const nlohmann::json& summary, const std::string& file) {
  SourceLocation loc;
  loc.file = file;
  if (!summary.is_object()) throw InputError(loc, "", "expected a JSON object, as vtr writes");
  const auto expect = [&](const char* key, bool ok, const char* what) {
    if (summary.contains(key) && !ok) throw InputError(loc, key, std::string("expected ") + what);
  };
  expect("scenario", summary.value("scenario", nlohmann::json()).is_string(), "a string");
  expect("description", summary.value("description", nlohmann::json()).is_string(), "a string");
  expect("seed", summary.value("seed", nlohmann::json()).is_number_unsigned(), "a whole number");
  expect("metrics", summary.value("metrics", nlohmann::json()).is_object(), "a JSON object");
}

}  // namespace

std::string write_run_report(const std::string& run_dir, const RunReportOptions& options) {
  std::ifstream in(run_dir + "/summary.json");
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json summary = nlohmann::json::parse(text.str(), nullptr, false);
  if (!in || summary.is_discarded())
    throw std::runtime_error(run_dir + ": not a finished run directory (no summary.json)");
  check_summary_shape(summary, run_dir + "/summary.json");
  const std::string fig_dir = run_dir + "/report";
  fs::create_directories(fig_dir);
  HtmlReport report("vtr run report: " + summary.value("scenario", std::string("?")) + ", seed " +
                    std::to_string(summary.value("seed", std::uint64_t{0})));
  report.paragraph(summary.value("description", std::string()));
  CsvTable facts;
  facts.header = {"quantity", "value"};
  for (const char* key : {"outcome", "message", "sim_time_s", "steps", "wall_time_s"})
    if (summary.contains(key))
      facts.rows.push_back(
          {key, summary[key].is_string() ? summary[key].get<std::string>() : summary[key].dump()});
  const nlohmann::json metrics = summary.value("metrics", nlohmann::json::object());
  for (auto it = metrics.begin(); it != metrics.end(); ++it)
    facts.rows.push_back({"metrics." + it.key(), it.value().is_string()
                                                     ? it.value().get<std::string>()
                                                     : it.value().dump()});
  report.heading("Summary");
  report.table(facts, false);
  if (fs::exists(run_dir + "/truth.csv"))
    trajectory_figures(read_csv_file(run_dir + "/truth.csv"), fig_dir, report);
  bool marker_frames = false;
  if (fs::exists(run_dir + "/estimates.csv")) {
    const CsvTable est = read_csv_file(run_dir + "/estimates.csv");
    marker_frames = est.has("gated") && est.has("angle_error_deg");
    if (is_registration_estimates(est))
      registration_error_figures(est, fig_dir, report);
    else
      estimate_figures(est, fig_dir, report);
    closure_figure(est, fig_dir, report);
  }
  if (fs::exists(run_dir + "/registration_clouds.csv"))
    registration_cloud_figures(read_csv_file(run_dir + "/registration_clouds.csv"), fig_dir,
                               report);
  if (fs::exists(run_dir + "/hose.csv"))
    hose_figures(read_csv_file(run_dir + "/hose.csv"), fig_dir, report);
  overlay_strip(run_dir, options.strip_frames, marker_frames, report);
  const std::string path = run_dir + "/report.html";
  write_file_atomic(path, report.html());
  return path;
}

}  // namespace vtr
