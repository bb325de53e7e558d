#include "perception/adaptor_depth.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace vtr {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("adaptor depth: " + what);
}

}  // namespace

std::optional<AdaptorDepthPosition> adaptor_position_in_ellipse(const cv::Mat& depth,
                                                                const Eigen::Matrix3d& K,
                                                                const cv::Point2d& centre_px,
                                                                const cv::Point2d& semi_axes_px,
                                                                const AdaptorDepthParams& params) {
  require(!depth.empty() && depth.type() == CV_16UC1, "depth must be a non-empty CV_16UC1 image");
  require(K.allFinite() && K(0, 0) > 0.0 && K(1, 1) > 0.0 && K(2, 0) == 0.0 && K(2, 1) == 0.0 &&
              K(2, 2) == 1.0,
          "K must be a finite pinhole matrix with fx, fy > 0");
  require(std::isfinite(centre_px.x) && std::isfinite(centre_px.y),
          "ellipse centre must be finite");
  require(std::isfinite(semi_axes_px.x) && std::isfinite(semi_axes_px.y) && semi_axes_px.x > 0.0 &&
              semi_axes_px.y > 0.0,
          "ellipse semi-axes must be finite and > 0");
  require(std::isfinite(params.depth_unit_m) && params.depth_unit_m > 0.0,
          "depth_unit_m must be > 0");
  require(params.min_valid_pixels >= 1, "min_valid_pixels must be >= 1");
  require(std::isfinite(params.inner_fraction) && params.inner_fraction >= 0.0 &&
              params.inner_fraction < 1.0,
          "inner_fraction must be in [0, 1)");
  require(std::isfinite(params.box_face_fraction) && params.box_face_fraction > 0.0 &&
              params.box_face_fraction <= 1.0,
          "box_face_fraction must be in (0, 1]");
  require(std::isfinite(params.gate_fraction) && params.gate_fraction > 0.0,
          "gate_fraction must be finite and > 0");
  const double inner2 = params.inner_fraction * params.inner_fraction;
  // The occluder gate around the size-distance depth, in depth counts.
  const double z_expected_m =
      K(0, 0) * refuelling_adaptor::kFaceOuterRadius_m / std::max(semi_axes_px.x, semi_axes_px.y);
  const double gate_lo = (1.0 - params.gate_fraction) * z_expected_m / params.depth_unit_m;
  const double gate_hi = (1.0 + params.gate_fraction) * z_expected_m / params.depth_unit_m;
  int gated = 0;

  const int v0 = std::max(0, static_cast<int>(std::ceil(centre_px.y - semi_axes_px.y)));
  const int v1 =
      std::min(depth.rows - 1, static_cast<int>(std::floor(centre_px.y + semi_axes_px.y)));
  const int u0 = std::max(0, static_cast<int>(std::ceil(centre_px.x - semi_axes_px.x)));
  const int u1 =
      std::min(depth.cols - 1, static_cast<int>(std::floor(centre_px.x + semi_axes_px.x)));
  std::vector<std::uint16_t> valid;
  int disc = 0;
  for (int v = v0; v <= v1; ++v) {
    const std::uint16_t* row = depth.ptr<std::uint16_t>(v);
    const double dv = (v - centre_px.y) / semi_axes_px.y;
    for (int u = u0; u <= u1; ++u) {
      const double du = (u - centre_px.x) / semi_axes_px.x;
      const double rho2 = du * du + dv * dv;
      if (rho2 > 1.0 || rho2 < inner2) continue;
      ++disc;
      if (row[u] == 0) continue;
      if (row[u] < gate_lo || row[u] > gate_hi) {
        ++gated;
        continue;
      }
      valid.push_back(row[u]);
    }
  }
  if (static_cast<int>(valid.size()) < params.min_valid_pixels) return std::nullopt;
  const std::size_t n = valid.size();
  const auto mid = valid.begin() + static_cast<std::ptrdiff_t>(n / 2);
  std::nth_element(valid.begin(), mid, valid.end());
  double median_counts = *mid;
  if (n % 2 == 0) median_counts = 0.5 * (median_counts + *std::max_element(valid.begin(), mid));
  AdaptorDepthPosition out;
  out.median_depth_m = median_counts * params.depth_unit_m;
  out.p_CA_m = out.median_depth_m * (K.inverse() * Eigen::Vector3d(centre_px.x, centre_px.y, 1.0));
  out.valid_pixels = static_cast<int>(n);
  out.disc_pixels = disc;
  out.gated_pixels = gated;
  out.expected_depth_m = z_expected_m;
  return out;
}

std::optional<AdaptorDepthPosition> adaptor_position_in_circle(const cv::Mat& depth,
                                                               const Eigen::Matrix3d& K,
                                                               const cv::Point2d& centre_px,
                                                               double radius_px,
                                                               const AdaptorDepthParams& params) {
  return adaptor_position_in_ellipse(depth, K, centre_px, cv::Point2d(radius_px, radius_px),
                                     params);
}

std::optional<AdaptorDepthPosition> adaptor_position_in_box(const cv::Mat& depth,
                                                            const Eigen::Matrix3d& K,
                                                            const cv::Rect2d& box_px,
                                                            const AdaptorDepthParams& params) {
  return adaptor_position_in_ellipse(
      depth, K, cv::Point2d(box_px.x + 0.5 * box_px.width, box_px.y + 0.5 * box_px.height),
      cv::Point2d(0.5 * params.box_face_fraction * box_px.width,
                  0.5 * params.box_face_fraction * box_px.height),
      params);
}

}  // namespace vtr
