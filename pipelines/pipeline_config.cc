#include "pipelines/pipeline_config.h"

#include <algorithm>
#include <cmath>

#include "models/hose_drogue.h"
#include "models/ma3_drogue.h"
#include "models/mock_drogue.h"

namespace vtr {
namespace {

std::vector<std::string> method_names() {
  std::vector<std::string> names;
  for (CircleFitMethod m : all_circle_fit_methods()) names.push_back(circle_fit_method_name(m));
  return names;
}

CircleFitMethod method_from_name(const std::string& name) {
  for (CircleFitMethod m : all_circle_fit_methods())
    if (circle_fit_method_name(m) == name) return m;
  return CircleFitMethod::kTaubinNewton;
}

}  // namespace

void visit_params(ParamVisitor& v, DrogueCentreParams& p) {
  std::string method = circle_fit_method_name(p.method);
  v.choice("method", method, method_names(), "circle fit of Sec. 3.4 line 15");
  p.method = method_from_name(method);
  v.number("intensity_floor_counts", p.intensity_floor_counts, "counts",
           "line 7 threshold: clamp(intensity_at_1m_counts / r^2, floor, cap)")
      .at_least(0);
  v.number("intensity_at_1m_counts", p.intensity_at_1m_counts, "counts m^2",
           "range-dependent threshold c / r^2; 0 = the constant floor")
      .at_least(0);
  v.number("intensity_cap_counts", p.intensity_cap_counts, "counts",
           "the threshold never exceeds this (saturation)")
      .at_least(0);
  v.integer("min_pixels", p.min_pixels, "px", "fewer pixels: skip the frame (line 13)")
      .within(3, 1 << 24);
  v.flag("ransac_centre", p.ransac_centre, "RANSAC on the 2-D circle (Sec. 2.4)");
  v.number("ransac_centre_tolerance_px", p.ransac_centre_tolerance_px, "px",
           "inlier distance to the circle")
      .above(0);
  v.flag("ransac_range", p.ransac_range, "RANSAC on the ranges before averaging (Sec. 2.4)");
  v.number("ransac_range_tolerance_m", p.ransac_range_tolerance_m, "m",
           "inlier distance to the consensus range")
      .above(0);
  v.integer("ransac_iterations", p.ransac_iterations, "", "hypotheses per RANSAC stage")
      .within(1, 1000000);
  v.integer("clipped_border_pixels", p.clipped_border_pixels, "px",
            "close range: this many passed pixels on the image border switch the centre to a "
            "RANSAC fit on the band's edges inside the image (0: off)")
      .within(0, 1 << 24);
  v.number("clipped_edge_tolerance_px", p.clipped_edge_tolerance_px, "px",
           "edge-fit inlier distance to the circle")
      .above(0);
  v.integer("clipped_edge_iterations", p.clipped_edge_iterations, "",
            "RANSAC hypotheses of the edge fit")
      .within(1, 1000000);
}

void visit_params(ParamVisitor& v, CatchCriteriaParams& p) {
  v.number("capture_radius_m", p.capture_radius_m, "m",
           "R_c (default: the drogue's outer radius - 4 in, Sec. 3.6)")
      .above(0);
  v.number("tube_length_m", p.tube_length_m, "m", "tube length ahead of the drogue plane").above(0);
  v.number("hold_depth_m", p.hold_depth_m, "m",
           "hold stage: the probe must go this far past the drogue plane inside R_c (0: judge the "
           "crossing alone)")
      .at_least(0);
  std::string from =
      p.hold_depth_from == HoldDepthFrom::kDroguePlane ? "drogue_plane" : "crossing_point";
  v.choice("hold_depth_from", from, {"drogue_plane", "crossing_point"},
           "the hold depth is measured past the drogue plane now (a drogue that stays), or along "
           "the drogue axis from where the probe crossed it (a drogue the probe pushes ahead)");
  p.hold_depth_from =
      from == "drogue_plane" ? HoldDepthFrom::kDroguePlane : HoldDepthFrom::kCrossingPoint;
}

double drogue_outer_diameter_m(const EntitySpec& drogue) {
  if (drogue.params.holds<MockDrogueParams>())
    return drogue.params.get<MockDrogueParams>().outer_diameter_m;
  if (drogue.params.holds<Ma3DrogueParams>())
    return drogue.params.get<Ma3DrogueParams>().outer_diameter_m;
  return drogue.params.get<HoseDrogueParams>().drogue_diameter_m;
}

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

double percentile_of(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const double rank = std::ceil(q * static_cast<double>(v.size()));
  const std::size_t k = std::min(static_cast<std::size_t>(std::max(rank, 1.0)) - 1, v.size() - 1);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

double p95_of(std::vector<double> v) {
  return percentile_of(std::move(v), 0.95);
}

nlohmann::json number_or_null(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace vtr
