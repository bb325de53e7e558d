#include "perception/drogue_centre.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "perception/lidar_point_cloud.h"

namespace vtr {
namespace {

struct Candidate {
  WeightedPoint point;  // (u, v, 1 / range)
  double range_m;
  int pixel;  // row-major index in the frame
};

// Circle through three points, if they are not collinear.
bool circle_through(const WeightedPoint& a, const WeightedPoint& b, const WeightedPoint& c,
                    CircleFit& out) {
  const double d = 2 * (a.x * (b.y - c.y) + b.x * (c.y - a.y) + c.x * (a.y - b.y));
  if (std::abs(d) < 1e-12) return false;
  const double a2 = a.x * a.x + a.y * a.y, b2 = b.x * b.x + b.y * b.y, c2 = c.x * c.x + c.y * c.y;
  out.centre = Eigen::Vector2d((a2 * (b.y - c.y) + b2 * (c.y - a.y) + c2 * (a.y - b.y)) / d,
                               (a2 * (c.x - b.x) + b2 * (a.x - c.x) + c2 * (b.x - a.x)) / d);
  out.radius = std::hypot(a.x - out.centre.x(), a.y - out.centre.y());
  out.ok = true;
  return true;
}

// RANSAC over 3-point circles; keeps the candidates within tolerance of the best hypothesis.
std::vector<Candidate> ransac_circle(const std::vector<Candidate>& in, const DrogueCentreParams& p,
                                     std::mt19937& gen) {
  std::uniform_int_distribution<std::size_t> pick(0, in.size() - 1);
  std::vector<Candidate> best;
  for (int it = 0; it < p.ransac_iterations; ++it) {
    CircleFit h;
    if (!circle_through(in[pick(gen)].point, in[pick(gen)].point, in[pick(gen)].point, h)) continue;
    std::vector<Candidate> inliers;
    for (const Candidate& c : in) {
      const double e =
          std::abs(std::hypot(c.point.x - h.centre.x(), c.point.y - h.centre.y()) - h.radius);
      if (e <= p.ransac_centre_tolerance_px) inliers.push_back(c);
    }
    if (inliers.size() > best.size()) best = std::move(inliers);
  }
  return best.size() >= 3 ? best : in;
}

// RANSAC over single-range hypotheses; keeps the candidates whose range agrees.
std::vector<Candidate> ransac_range(const std::vector<Candidate>& in, const DrogueCentreParams& p,
                                    std::mt19937& gen) {
  std::uniform_int_distribution<std::size_t> pick(0, in.size() - 1);
  std::vector<Candidate> best;
  for (int it = 0; it < p.ransac_iterations; ++it) {
    const double hypothesis = in[pick(gen)].range_m;
    std::vector<Candidate> inliers;
    for (const Candidate& c : in) {
      if (std::abs(c.range_m - hypothesis) <= p.ransac_range_tolerance_m) inliers.push_back(c);
    }
    if (inliers.size() > best.size()) best = std::move(inliers);
  }
  return best.empty() ? in : best;
}

}  // namespace

DrogueCentreEstimate estimate_drogue_centre(const FlashLidarFrame& frame,
                                            const DrogueCentreParams& p) {
  DrogueCentreEstimate estimate;
  // Lines 6-12: keep (x, y, 1/range) of every pixel above its range-dependent threshold.
  std::vector<Candidate> kept;
  for (int row = 0; row < frame.height; ++row) {
    for (int col = 0; col < frame.width; ++col) {
      const std::size_t i = frame.index(row, col);
      if (!frame.is_valid(i)) continue;
      const double range = frame.range_m[i];
      if (!(range > 0.0)) continue;
      const double threshold =
          std::max(p.intensity_floor_counts,
                   std::min(p.intensity_cap_counts, p.intensity_at_1m_counts / (range * range)));
      if (frame.intensity_counts[i] <= threshold) continue;
      kept.push_back({{col + 0.5, row + 0.5, 1.0 / range}, range, static_cast<int>(i)});
      estimate.passed_pixels.push_back(static_cast<int>(i));
    }
  }
  estimate.pixels_passed = static_cast<int>(kept.size());
  if (estimate.pixels_passed < p.min_pixels) return estimate;  // line 13
  std::mt19937 gen(p.ransac_seed);
  if (p.ransac_range) kept = ransac_range(kept, p, gen);
  if (p.ransac_centre) kept = ransac_circle(kept, p, gen);
  // Line 14: the mean range of the pixels used.
  double range_sum = 0.0;
  std::vector<WeightedPoint> points;
  for (const Candidate& c : kept) {
    range_sum += c.range_m;
    points.push_back(c.point);
    estimate.inlier_pixels.push_back(c.pixel);
  }
  estimate.inliers = static_cast<int>(points.size());
  estimate.mean_range_m = range_sum / static_cast<double>(points.size());
  // Line 15: the weighted circle fit.
  const CircleFit fit = fit_circle(points, p.method);
  if (!fit.ok) return estimate;
  estimate.centre_px = fit.centre;
  estimate.radius_px = fit.radius;
  // The centre in 3-D: along the ray of the centre pixel (seed 000 Eq. 1-2), at the mean range.
  const Eigen::Vector3d ray =
      lidar_pixel_ray_at(fit.centre.x(), fit.centre.y(), frame.K, frame.distortion);
  estimate.centre_S_m = estimate.mean_range_m * ray;
  estimate.valid = true;
  return estimate;
}

}  // namespace vtr
