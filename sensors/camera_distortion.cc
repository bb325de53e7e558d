#include "sensors/camera_distortion.h"

#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

namespace vtr {
namespace {

constexpr double kMarginPx = 2.0;         // render pixels kept beyond the outermost sample
constexpr double kUndistortEpsPx = 1e-6;  // undistortPoints stops at this reprojection error
constexpr int kUndistortMaxIter = 200;    // ... or after this many fixed-point iterations
constexpr double kConvergedPx = 1e-3;     // a re-distorted point must land this close

cv::Matx33d cv_camera(const PinholeCamera& c) {
  return {c.fx, 0.0, c.cx - 0.5, 0.0, c.fy, c.cy - 0.5, 0.0, 0.0, 1.0};
}

cv::Mat cv_distortion(const DistortionCoefficients& d) {
  return (cv::Mat_<double>(1, 5) << d[0], d[1], d[2], d[3], d[4]);
}

// Undistorted normalised coordinates of `pixels` (OpenCV pixel coordinates of `camera`), and for
// each whether re-distorting it (cv::projectPoints) lands back within kConvergedPx.
void undistort_normalised(const std::vector<cv::Point2d>& pixels, const PinholeCamera& camera,
                          const DistortionCoefficients& d, std::vector<cv::Point2d>& normalised,
                          std::vector<bool>& converged) {
  const cv::Matx33d k = cv_camera(camera);
  const cv::Mat dist = cv_distortion(d);
  normalised.clear();
  converged.assign(pixels.size(), false);
  if (pixels.empty()) return;
  cv::undistortPoints(pixels, normalised, k, dist, cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
                                       kUndistortMaxIter, kUndistortEpsPx));
  std::vector<cv::Point3d> rays(normalised.size());
  for (std::size_t i = 0; i < normalised.size(); ++i) {
    rays[i] = {normalised[i].x, normalised[i].y, 1.0};
  }
  std::vector<cv::Point2d> reprojected;
  cv::projectPoints(rays, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), k, dist, reprojected);
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const double err = std::hypot(reprojected[i].x - pixels[i].x, reprojected[i].y - pixels[i].y);
    converged[i] =
        std::isfinite(normalised[i].x) && std::isfinite(normalised[i].y) && err < kConvergedPx;
  }
}

bool same_geometry(const PinholeCamera& a, const PinholeCamera& b) {
  return a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy &&
         a.cx == b.cx && a.cy == b.cy;
}

}  // namespace

bool is_zero_distortion(const DistortionCoefficients& d) {
  for (const double c : d) {
    if (c != 0.0) return false;
  }
  return true;
}

Eigen::Matrix3d opencv_camera_matrix(const PinholeCamera& c) {
  Eigen::Matrix3d k;
  k << c.fx, 0.0, c.cx - 0.5, 0.0, c.fy, c.cy - 0.5, 0.0, 0.0, 1.0;
  return k;
}

PinholeCamera covering_render_camera(const PinholeCamera& output, const DistortionCoefficients& d) {
  if (is_zero_distortion(d) || output.width <= 0 || output.height <= 0) return output;
  std::vector<cv::Point2d> border;
  for (int c = 0; c < output.width; ++c) {
    border.emplace_back(c, 0.0);
    border.emplace_back(c, output.height - 1.0);
  }
  for (int r = 1; r + 1 < output.height; ++r) {
    border.emplace_back(0.0, r);
    border.emplace_back(output.width - 1.0, r);
  }
  std::vector<cv::Point2d> n;
  std::vector<bool> ok;
  undistort_normalised(border, output, d, n, ok);
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
  double y_min = x_min, y_max = -x_min;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!ok[i]) continue;
    x_min = std::min(x_min, n[i].x);
    x_max = std::max(x_max, n[i].x);
    y_min = std::min(y_min, n[i].y);
    y_max = std::max(y_max, n[i].y);
  }
  if (!(x_min <= x_max) || !(y_min <= y_max)) return output;  // nothing converged
  // OpenCV coordinates s = x fx + cx_cv: the outermost sample sits kMarginPx inside the edge.
  PinholeCamera r = output;
  const double cx_cv = kMarginPx - x_min * output.fx;
  const double cy_cv = kMarginPx - y_min * output.fy;
  r.width = static_cast<int>(std::ceil(x_max * output.fx + cx_cv + kMarginPx)) + 1;
  r.height = static_cast<int>(std::ceil(y_max * output.fy + cy_cv + kMarginPx)) + 1;
  r.cx = cx_cv + 0.5;
  r.cy = cy_cv + 0.5;
  return r;
}

DistortionRemap::DistortionRemap(const PinholeCamera& output, const DistortionCoefficients& d,
                                 const PinholeCamera& render)
    : output_width_(output.width),
      output_height_(output.height),
      render_width_(render.width),
      render_height_(render.height) {
  if (is_zero_distortion(d) && same_geometry(output, render)) {
    identity_ = true;
    return;
  }
  const std::size_t n = static_cast<std::size_t>(output.width) * output.height;
  std::vector<cv::Point2d> pixels;
  pixels.reserve(n);
  for (int r = 0; r < output.height; ++r) {
    for (int c = 0; c < output.width; ++c) pixels.emplace_back(c, r);
  }
  std::vector<cv::Point2d> normalised;
  std::vector<bool> ok;
  if (is_zero_distortion(d)) {
    // No distortion, only a change of camera: the rays are exact.
    normalised.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      normalised[i] = {(pixels[i].x - (output.cx - 0.5)) / output.fx,
                       (pixels[i].y - (output.cy - 0.5)) / output.fy};
    }
    ok.assign(n, true);
  } else {
    undistort_normalised(pixels, output, d, normalised, ok);
  }
  taps_.resize(n);
  nearest_.assign(n, -1);
  points_.assign(2 * n, std::numeric_limits<float>::quiet_NaN());
  const double w = render.width, h = render.height;
  for (std::size_t i = 0; i < n; ++i) {
    if (!ok[i]) {
      ++invalid_;
      continue;
    }
    // Render pixel coordinates, OpenCV convention (centres at integers).
    const double sx = normalised[i].x * render.fx + (render.cx - 0.5);
    const double sy = normalised[i].y * render.fy + (render.cy - 0.5);
    if (!(sx >= -0.5 && sx <= w - 0.5 && sy >= -0.5 && sy <= h - 0.5)) {
      ++invalid_;
      continue;
    }
    points_[2 * i] = static_cast<float>(sx);
    points_[2 * i + 1] = static_cast<float>(sy);
    const int nc = std::clamp(static_cast<int>(std::lround(sx)), 0, render.width - 1);
    const int nr = std::clamp(static_cast<int>(std::lround(sy)), 0, render.height - 1);
    nearest_[i] = nr * render.width + nc;
    // Bilinear taps, clamped at the edges (edge pixel repeated).
    const double cx = std::clamp(sx, 0.0, w - 1.0);
    const double cy = std::clamp(sy, 0.0, h - 1.0);
    const int c0 = std::min(static_cast<int>(std::floor(cx)), render.width - 1);
    const int r0 = std::min(static_cast<int>(std::floor(cy)), render.height - 1);
    Tap& t = taps_[i];
    t.i00 = r0 * render.width + c0;
    t.dx = c0 + 1 < render.width ? 1 : 0;
    t.dy = r0 + 1 < render.height ? render.width : 0;
    t.fx = static_cast<float>(cx - c0);
    t.fy = static_cast<float>(cy - r0);
  }
}

void DistortionRemap::apply_linear(const float* src, int channels, float* dst) const {
  const std::size_t ch = static_cast<std::size_t>(channels);
  const std::size_t n = static_cast<std::size_t>(output_width_) * output_height_;
  if (identity_) {
    std::copy(src, src + n * ch, dst);
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Tap& t = taps_[i];
    float* out = dst + i * ch;
    if (t.i00 < 0) {
      std::fill(out, out + ch, 0.f);
      continue;
    }
    const float* p00 = src + static_cast<std::size_t>(t.i00) * ch;
    const float* p01 = p00 + static_cast<std::ptrdiff_t>(t.dx) * channels;
    const float* p10 = p00 + static_cast<std::ptrdiff_t>(t.dy) * channels;
    const float* p11 = p10 + static_cast<std::ptrdiff_t>(t.dx) * channels;
    const float w00 = (1.f - t.fx) * (1.f - t.fy), w01 = t.fx * (1.f - t.fy);
    const float w10 = (1.f - t.fx) * t.fy, w11 = t.fx * t.fy;
    for (std::size_t c = 0; c < ch; ++c) {
      out[c] = w00 * p00[c] + w01 * p01[c] + w10 * p10[c] + w11 * p11[c];
    }
  }
}

Eigen::Vector2d DistortionRemap::sample_point(std::size_t index) const {
  const std::size_t n = static_cast<std::size_t>(output_width_) * output_height_;
  if (index >= n) return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  if (identity_) {
    return {static_cast<double>(index % output_width_), static_cast<double>(index / output_width_)};
  }
  return {points_[2 * index], points_[2 * index + 1]};
}

}  // namespace vtr
