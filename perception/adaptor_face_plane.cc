#include "perception/adaptor_face_plane.h"

#include <open3d/geometry/PointCloud.h>
#include <open3d/utility/Random.h>
#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "perception/single_thread_openmp.h"

namespace vtr {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("adaptor face plane: " + what);
}

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

struct PlaneFit {
  Eigen::Vector3d normal;
  Eigen::Vector3d centroid;
  double rms = 0.0;
  double normal_sigma = 0.0;  // sqrt(lambda_0 / (n lambda_1)), rad
  bool ok = false;
};

// Total least squares on the points whose `keep` flag is set.
PlaneFit fit_plane(const std::vector<Eigen::Vector3d>& points, const std::vector<char>& keep) {
  PlaneFit fit;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (keep[i]) sum += points[i], ++n;
  }
  if (n < 3) return fit;
  fit.centroid = sum / n;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!keep[i]) continue;
    const Eigen::Vector3d d = points[i] - fit.centroid;
    scatter += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  if (eig.info() != Eigen::Success) return fit;
  const Eigen::Vector3d values = eig.eigenvalues();  // ascending
  // Collinear (or coincident) points: the two largest spreads must both be non-zero.
  if (!(values[1] > 1e-12 * std::max(values[2], 1e-300))) return fit;
  fit.normal = eig.eigenvectors().col(0).normalized();
  fit.rms = std::sqrt(std::max(values[0], 0.0) / n);
  fit.normal_sigma = std::sqrt(std::max(values[0], 0.0) / (static_cast<double>(n) * values[1]));
  fit.ok = true;
  return fit;
}

}  // namespace

std::optional<AdaptorFacePlane> fit_adaptor_face_plane(const cv::Mat& depth,
                                                       const Eigen::Matrix3d& K,
                                                       const cv::RotatedRect& face_ellipse_px,
                                                       const AdaptorFacePlaneParams& params) {
  require(!depth.empty() && depth.type() == CV_16UC1, "depth must be a non-empty CV_16UC1 image");
  require(K.allFinite() && K(0, 0) > 0.0 && K(1, 1) > 0.0 && K(2, 0) == 0.0 && K(2, 1) == 0.0 &&
              K(2, 2) == 1.0,
          "K must be a finite pinhole matrix with fx, fy > 0");
  const double a = 0.5 * face_ellipse_px.size.width, b = 0.5 * face_ellipse_px.size.height;
  require(std::isfinite(face_ellipse_px.center.x) && std::isfinite(face_ellipse_px.center.y) &&
              std::isfinite(face_ellipse_px.angle) && std::isfinite(a) && std::isfinite(b) &&
              a > 0.0 && b > 0.0,
          "face ellipse must be finite with axes > 0");
  require(std::isfinite(params.depth_unit_m) && params.depth_unit_m > 0.0,
          "depth_unit_m must be > 0");
  require(params.min_valid_pixels >= 3, "min_valid_pixels must be >= 3");
  require(std::isfinite(params.outer_fraction) && params.outer_fraction > 0.0 &&
              params.outer_fraction <= 1.0,
          "outer_fraction must be in (0, 1]");
  require(std::isfinite(params.inner_fraction) && params.inner_fraction >= 0.0 &&
              params.inner_fraction < params.outer_fraction,
          "inner_fraction must be in [0, outer_fraction)");
  require(std::isfinite(params.gate_margin_m) && params.gate_margin_m >= 0.0,
          "gate_margin_m must be >= 0");
  require(std::isfinite(params.inlier_threshold_m_at_1m) && params.inlier_threshold_m_at_1m > 0.0,
          "inlier_threshold_m_at_1m must be > 0");
  require(params.ransac_iterations >= 1, "ransac_iterations must be >= 1");

  const double cx = face_ellipse_px.center.x, cy = face_ellipse_px.center.y;
  const double c = std::cos(face_ellipse_px.angle * kDegToRad);
  const double s = std::sin(face_ellipse_px.angle * kDegToRad);
  const double outer2 = params.outer_fraction * params.outer_fraction;
  const double inner2 = params.inner_fraction * params.inner_fraction;
  const double reach = std::max(a, b) * params.outer_fraction;
  const int v0 = std::max(0, static_cast<int>(std::ceil(cy - reach)));
  const int v1 = std::min(depth.rows - 1, static_cast<int>(std::floor(cy + reach)));
  const int u0 = std::max(0, static_cast<int>(std::ceil(cx - reach)));
  const int u1 = std::min(depth.cols - 1, static_cast<int>(std::floor(cx + reach)));
  const double fx = K(0, 0), fy = K(1, 1), skew = K(0, 1), ppx = K(0, 2), ppy = K(1, 2);

  AdaptorFacePlane out;
  std::vector<Eigen::Vector3d> points;
  for (int v = v0; v <= v1; ++v) {
    const std::uint16_t* row = depth.ptr<std::uint16_t>(v);
    for (int u = u0; u <= u1; ++u) {
      // The pixel in the ellipse's axes (RotatedRect: width along `angle`, clockwise on screen).
      const double du = u - cx, dv = v - cy;
      const double x = (c * du + s * dv) / a, y = (-s * du + c * dv) / b;
      const double rho2 = x * x + y * y;
      if (rho2 > outer2 || rho2 < inner2) continue;
      ++out.ring_pixels;
      if (row[u] == 0) continue;
      const double z = row[u] * params.depth_unit_m;
      const double yn = (v - ppy) / fy;
      const double xn = (u - ppx - skew * yn) / fx;
      points.emplace_back(z * xn, z * yn, z);
    }
  }
  out.valid_pixels = static_cast<int>(points.size());
  if (out.valid_pixels < params.min_valid_pixels) return std::nullopt;

  // The depth gate: a face ring of radius R spans at most +-R in depth about its median.
  std::vector<double> z(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) z[i] = points[i].z();
  const auto mid = z.begin() + static_cast<std::ptrdiff_t>(z.size() / 2);
  std::nth_element(z.begin(), mid, z.end());
  const double gate_m =
      params.outer_fraction * refuelling_adaptor::kFaceOuterRadius_m + params.gate_margin_m;
  open3d::geometry::PointCloud cloud;
  for (const Eigen::Vector3d& X : points)
    if (std::abs(X.z() - *mid) <= gate_m) cloud.points_.push_back(X);
  if (static_cast<int>(cloud.points_.size()) < params.min_valid_pixels) return std::nullopt;
  // RANSAC: the dominant plane of the ring, with an inlier band that grows as z^2 like the
  // stereo depth error.
  const double threshold_m =
      std::max(params.inlier_threshold_m_at_1m * *mid * *mid, 2.0 * params.depth_unit_m);
  Eigen::Vector4d model;
  {
    const SingleThreadOpenMp one_thread;
    open3d::utility::random::Seed(static_cast<int>(params.seed & 0x7fffffff));
    model = std::get<0>(cloud.SegmentPlane(threshold_m, 3, params.ransac_iterations));
  }
  if (!model.head<3>().allFinite() || model.head<3>().norm() == 0.0) return std::nullopt;
  PlaneFit fit;
  fit.normal = model.head<3>().normalized();
  fit.centroid = -model[3] / model.head<3>().norm() * fit.normal;
  fit.ok = true;
  // Least squares on the RANSAC inliers, then once more on the refit's inliers.
  std::vector<char> keep(cloud.points_.size(), 0);
  for (int round = 0; round < 2 && fit.ok; ++round) {
    for (std::size_t i = 0; i < cloud.points_.size(); ++i)
      keep[i] = std::abs((cloud.points_[i] - fit.centroid).dot(fit.normal)) <= threshold_m;
    fit = fit_plane(cloud.points_, keep);
  }
  if (!fit.ok) return std::nullopt;
  out.inlier_pixels = static_cast<int>(std::count(keep.begin(), keep.end(), 1));
  if (out.inlier_pixels < params.min_valid_pixels) return std::nullopt;
  // Towards the camera: the camera (origin) lies on the normal's side of the plane.
  out.normal_C = fit.normal.dot(fit.centroid) > 0.0 ? -fit.normal : fit.normal;
  out.centroid_C_m = fit.centroid;
  out.rms_residual_m = fit.rms;
  out.normal_sigma_rad = fit.normal_sigma;
  return out;
}

Eigen::Matrix3d adaptor_orientation_with_normal(const Eigen::Matrix3d& R_CA,
                                                const Eigen::Vector3d& normal_C) {
  require(normal_C.allFinite() && normal_C.norm() > 0.0, "normal must be finite and non-zero");
  const Eigen::Vector3d z = R_CA.col(2).normalized();
  const Eigen::Vector3d n = normal_C.normalized();
  const double cos_angle = std::clamp(z.dot(n), -1.0, 1.0);
  const Eigen::Vector3d axis = z.cross(n);
  const double sin_angle = axis.norm();
  if (sin_angle < 1e-15) {
    if (cos_angle > 0.0) return R_CA;
    return Eigen::AngleAxisd(3.14159265358979323846, R_CA.col(0).normalized()).toRotationMatrix() *
           R_CA;
  }
  return Eigen::AngleAxisd(std::atan2(sin_angle, cos_angle), axis / sin_angle).toRotationMatrix() *
         R_CA;
}

AdaptorNormalFilter::AdaptorNormalFilter(const AdaptorNormalFilterParams& params)
    : params_(params) {
  require(std::isfinite(params.gate_rad) && params.gate_rad > 0.0, "gate_rad must be > 0");
  require(std::isfinite(params.gain) && params.gain > 0.0 && params.gain <= 1.0,
          "gain must be in (0, 1]");
  require(params.reset_after >= 1, "reset_after must be >= 1");
}

Eigen::Vector3d AdaptorNormalFilter::update(const Eigen::Vector3d& normal) {
  require(normal.allFinite() && normal.norm() > 0.0, "normal must be finite and non-zero");
  const Eigen::Vector3d n = normal.normalized();
  if (!has_estimate_) {
    estimate_ = n;
    has_estimate_ = true;
    return estimate_;
  }
  const double angle = std::atan2(estimate_.cross(n).norm(), estimate_.dot(n));
  if (angle > params_.gate_rad) {
    ++outliers_;
    if (++run_ >= params_.reset_after) {
      estimate_ = n;
      run_ = 0;
    }
    return estimate_;
  }
  run_ = 0;
  estimate_ = ((1.0 - params_.gain) * estimate_ + params_.gain * n).normalized();
  return estimate_;
}

}  // namespace vtr
