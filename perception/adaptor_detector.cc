#include "perception/adaptor_detector.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "interfaces/refuelling_adaptor.h"

namespace vtr {
namespace {

namespace ra = refuelling_adaptor;

constexpr double kTwoPi = 2.0 * ra::kPi;
constexpr int kProfileSamples = 720;                         // lug profile: 0.5 deg per sample
constexpr int kLugPeriodSamples = kProfileSamples / 3;       // 120 deg
constexpr double kLugExclusionRad = 20.0 * ra::kPi / 180.0;  // half-width around a lug, rad
constexpr double kPreTemplateSlack = 0.2;  // circular template gate below min_template_score

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("detect_adaptor: " + what);
}

void check_params(const AdaptorDetectorParams& p) {
  require(std::isfinite(p.min_distance_m) && p.min_distance_m > 0.0, "min_distance_m must be > 0");
  require(std::isfinite(p.max_distance_m) && p.max_distance_m > p.min_distance_m,
          "max_distance_m must be > min_distance_m");
  require(std::isfinite(p.blur_sigma_px) && p.blur_sigma_px >= 0.0, "blur_sigma_px must be >= 0");
  require(std::isfinite(p.hough_dp) && p.hough_dp >= 1.0, "hough_dp must be >= 1");
  require(std::isfinite(p.hough_canny_high) && p.hough_canny_high > 0.0,
          "hough_canny_high must be > 0");
  require(
      std::isfinite(p.hough_perfectness) && p.hough_perfectness > 0.0 && p.hough_perfectness <= 1.0,
      "hough_perfectness must be in (0, 1]");
  require(std::isfinite(p.min_template_score) && p.min_template_score >= -1.0 &&
              p.min_template_score <= 1.0,
          "min_template_score must be in [-1, 1]");
  require(std::isfinite(p.min_lug_score) && p.min_lug_score >= -1.0 && p.min_lug_score <= 1.0,
          "min_lug_score must be in [-1, 1]");
  require(std::isfinite(p.poppet_level) && p.poppet_level >= 0.0 && p.poppet_level <= 1.0,
          "poppet_level must be in [0, 1]");
  require(p.max_candidates > 0, "max_candidates must be > 0");
}

void check_K(const Eigen::Matrix3d& K) {
  require(K.allFinite() && K(0, 0) > 0.0 && K(1, 1) > 0.0 && K(2, 2) == 1.0 && K(2, 0) == 0.0 &&
              K(2, 1) == 0.0,
          "K must be a finite pinhole matrix with fx, fy > 0");
}

cv::Mat blurred(const cv::Mat& grey, double sigma) {
  if (sigma <= 0.0) return grey.clone();
  cv::Mat out;
  cv::GaussianBlur(grey, out, cv::Size(0, 0), sigma, sigma, cv::BORDER_REPLICATE);
  return out;
}

// A point of the ellipse e (OpenCV RotatedRect, full axes) at parameter t, its axes scaled by s:
// c + s (w/2 cos t u + h/2 sin t v), u = (cos angle, sin angle), v = (-sin angle, cos angle).
cv::Point2d ellipse_point(const cv::RotatedRect& e, double t, double s) {
  const double phi = e.angle * ra::kPi / 180.0;
  const double a = 0.5 * s * e.size.width * std::cos(t), b = 0.5 * s * e.size.height * std::sin(t);
  return {e.center.x + a * std::cos(phi) - b * std::sin(phi),
          e.center.y + a * std::sin(phi) + b * std::cos(phi)};
}

// Normalised radius of image point q in ellipse e's coordinates (1 on the ellipse).
double ellipse_rho(const cv::RotatedRect& e, const cv::Point2d& q) {
  const double phi = e.angle * ra::kPi / 180.0;
  const double dx = q.x - e.center.x, dy = q.y - e.center.y;
  const double x = dx * std::cos(phi) + dy * std::sin(phi);
  const double y = -dx * std::sin(phi) + dy * std::cos(phi);
  return std::hypot(x / (0.5 * e.size.width), y / (0.5 * e.size.height));
}

// Depth of the face from its ellipse: the semi-major axis a is the least foreshortened,
// d = fx R / a (pinhole, the face circle's diameter nearly parallel to the image plane).
double face_depth_m(const Eigen::Matrix3d& K, const cv::RotatedRect& e) {
  return K(0, 0) * ra::kFaceOuterRadius_m / (0.5 * std::max(e.size.width, e.size.height));
}

// Scale of the image of a circle of radius rho at height z_A (< 0: behind the face) relative to
// the face ellipse, weak perspective at the face depth d: (rho / R) d / (d - z_A).
double circle_scale(const Eigen::Matrix3d& K, const cv::RotatedRect& e, double rho, double z_A) {
  const double d = face_depth_m(K, e);
  return rho / ra::kFaceOuterRadius_m * d / (d - z_A);
}

// The image of the circle of a parallel plane |z_A| behind the face, for a face ellipse e: its
// centre lies on the ray of a point z_A behind the face centre, so it moves towards the
// principal point by the factor d / (d - z_A) (perspective; 4 px for the lug circle 0.18 m off
// the axis at 0.57 m), and its size scales by circle_scale.
cv::RotatedRect behind_face(const Eigen::Matrix3d& K, const cv::RotatedRect& e, double z_A) {
  const double d = face_depth_m(K, e);
  const double f = d / (d - z_A);
  cv::RotatedRect out = e;
  out.center.x = static_cast<float>(K(0, 2) + (e.center.x - K(0, 2)) * f);
  out.center.y = static_cast<float>(K(1, 2) + (e.center.y - K(1, 2)) * f);
  return out;
}

struct LugFit {
  double score = -1.0;
  double phase_rad = 0.0;  // in [0, 2 pi / 3)
};

// Step 4: Pearson correlation of the grey profile on the image of the lug-centre circle (the face
// ellipse e scaled by circle_scale for radius 0.0503 m at z = -0.016 m, sampled on e's
// parametrisation t: under weak perspective the circle's polar angle maps to t plus a constant,
// so the lugs stay 120 deg apart in t also for a tilted face) with the ideal pattern (1 within
// 15 deg of a lug, else 0), best over the phase, parabola-refined.
LugFit fit_lugs(const cv::Mat& grey_blurred, const Eigen::Matrix3d& K, const cv::RotatedRect& e) {
  const double scale = circle_scale(K, e, ra::kLugCentreRadius_m, ra::kLugCentreZ_m);
  const cv::RotatedRect e_lug = behind_face(K, e, ra::kLugCentreZ_m);
  cv::Mat map_x(1, kProfileSamples, CV_32FC1), map_y(1, kProfileSamples, CV_32FC1);
  for (int i = 0; i < kProfileSamples; ++i) {
    const cv::Point2d q = ellipse_point(e_lug, kTwoPi * i / kProfileSamples, scale);
    map_x.at<float>(0, i) = static_cast<float>(q.x);
    map_y.at<float>(0, i) = static_cast<float>(q.y);
  }
  cv::Mat profile8;
  cv::remap(grey_blurred, profile8, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
            cv::Scalar(0));
  std::vector<double> profile(kProfileSamples);
  double mean = 0.0;
  for (int i = 0; i < kProfileSamples; ++i) mean += profile[i] = profile8.at<uchar>(0, i);
  mean /= kProfileSamples;
  double var = 0.0;
  for (double& v : profile) var += (v - mean) * (v - mean), v -= mean;
  LugFit fit;
  if (var <= 0.0) return fit;
  // Pattern: samples within half a lug width of a lug centre.
  const int half_width =
      static_cast<int>(std::lround(0.5 * ra::kLugWidth_rad / kTwoPi * kProfileSamples));
  std::vector<double> pattern(kProfileSamples, 0.0);
  for (int k = 0; k < 3; ++k)
    for (int d = -half_width; d <= half_width; ++d)
      pattern[(k * kLugPeriodSamples + d + kProfileSamples) % kProfileSamples] = 1.0;
  double pmean = 0.0;
  for (double v : pattern) pmean += v;
  pmean /= kProfileSamples;
  double pvar = 0.0;
  for (double& v : pattern) pvar += (v - pmean) * (v - pmean), v -= pmean;
  std::vector<double> corr(kLugPeriodSamples);
  for (int s = 0; s < kLugPeriodSamples; ++s) {
    double sum = 0.0;
    for (int i = 0; i < kProfileSamples; ++i)
      sum += profile[i] * pattern[(i - s + kProfileSamples) % kProfileSamples];
    corr[s] = sum / std::sqrt(var * pvar);
  }
  const int best = static_cast<int>(std::max_element(corr.begin(), corr.end()) - corr.begin());
  const double cm = corr[(best + kLugPeriodSamples - 1) % kLugPeriodSamples];
  const double cp = corr[(best + 1) % kLugPeriodSamples];
  const double denom = cm - 2.0 * corr[best] + cp;
  const double offset = denom < 0.0 ? std::clamp(0.5 * (cm - cp) / denom, -0.5, 0.5) : 0.0;
  fit.score = corr[best];
  fit.phase_rad =
      std::fmod((best + offset) * kTwoPi / kProfileSamples + kTwoPi / 3.0, kTwoPi / 3.0);
  return fit;
}

double angular_distance(double a, double b) {
  const double d = std::fmod(std::abs(a - b), kTwoPi);
  return std::min(d, kTwoPi - d);
}

// Step 5 (rendered faces): the face ellipse. When the face is tilted the body's bright side wall
// joins the face ring on the side the camera leans to and hides that part of its outer edge, and
// the bore's lit inner wall the far part of the bore edge; the clean, high-contrast edge is the
// dark inner disc's (the poppet, or the bore gap in front of it): its ellipse has the face's
// shape (parallel circles: the same axis ratio and angle, up to perspective) but is set back by
// up to 10 mm and of uncertain radius (the poppet's 0.030 m at z = -0.010 m or the bore's
// 0.0318 m at z = 0). So: (a) the inner disc's ellipse P from the strongest dark-to-bright radial
// edge; (b) outer-edge points (strongest bright-to-dark edge between 1.22 and 1.75 P, inside the
// lugs at 1.76 and the side wall's silhouette beyond); (c) in P's normalised coordinates (P the
// unit circle) a circle fitted to them gives the face ellipse's centre and scale with P's shape.
//
// Edge points: along kEdgeRays rays of ellipse e (its parametrisation t), the blurred grey
// sampled at 0.25 px steps within scales [lo, hi] of e; the edge is the strongest radial
// derivative of the given sign (+1: dark to bright outwards), parabola-refined, kept when it is at
// least max(4 grey levels / px, 0.35 x the 75th-percentile strength). Rays within
// kLugExclusionRad of an image direction in `skip_dirs` (radians, atan2) are left out: a lug
// continues the bright ring outwards.
std::vector<cv::Point2d> radial_edge_points(const cv::Mat& grey_f, const cv::RotatedRect& e,
                                            double lo, double hi, double sign,
                                            const std::vector<double>& skip_dirs) {
  constexpr int kEdgeRays = 180;
  const double ds = 0.25 / (0.5 * std::max(e.size.width, e.size.height));
  // cv::remap takes maps below SHRT_MAX; an outline that large is no adaptor face in any image.
  if (!(std::isfinite(ds) && ds > 0.0 && (hi - lo) / ds < 8192.0)) return {};
  const int n = static_cast<int>(std::ceil((hi - lo) / ds)) + 1;
  cv::Mat map_x(kEdgeRays, n, CV_32FC1), map_y(kEdgeRays, n, CV_32FC1);
  for (int i = 0; i < kEdgeRays; ++i)
    for (int j = 0; j < n; ++j) {
      const cv::Point2d q = ellipse_point(e, kTwoPi * i / kEdgeRays, lo + j * ds);
      map_x.at<float>(i, j) = static_cast<float>(q.x);
      map_y.at<float>(i, j) = static_cast<float>(q.y);
    }
  cv::Mat prof;
  cv::remap(grey_f, prof, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(-1));
  std::vector<std::pair<cv::Point2d, double>> raw;
  std::vector<double> deriv(n, 0.0);
  for (int i = 0; i < kEdgeRays; ++i) {
    const double t = kTwoPi * i / kEdgeRays;
    const cv::Point2d dir = ellipse_point(e, t, 1.0) - cv::Point2d(e.center);
    const double psi = std::atan2(dir.y, dir.x);
    bool skip = false;
    for (double a : skip_dirs) skip = skip || angular_distance(psi, a) < kLugExclusionRad;
    if (skip) continue;
    const float* row = prof.ptr<float>(i);
    bool outside = false;
    for (int j = 0; j < n; ++j) outside = outside || row[j] < 0.0f;
    if (outside) continue;
    int best = -1;
    double best_d = 0.0;
    for (int j = 1; j + 1 < n; ++j) {
      deriv[j] = sign * (row[j + 1] - row[j - 1]) / (2.0 * 0.25);  // grey levels / px
      if (deriv[j] > best_d) best_d = deriv[j], best = j;
    }
    if (best < 2 || best > n - 3) continue;
    const double dm = deriv[best - 1], dp = deriv[best + 1];
    const double den = dm - 2.0 * best_d + dp;
    const double off = den < 0.0 ? std::clamp(0.5 * (dm - dp) / den, -0.5, 0.5) : 0.0;
    raw.push_back({ellipse_point(e, t, lo + (best + off) * ds), best_d});
  }
  std::vector<cv::Point2d> out;
  if (raw.empty()) return out;
  std::vector<double> strengths;
  for (const auto& g : raw) strengths.push_back(g.second);
  const std::size_t q75 = strengths.size() * 3 / 4;
  std::nth_element(strengths.begin(), strengths.begin() + static_cast<std::ptrdiff_t>(q75),
                   strengths.end());
  const double min_strength = std::max(4.0, 0.35 * strengths[q75]);
  for (const auto& g : raw)
    if (g.second >= min_strength) out.push_back(g.first);
  return out;
}

// cv::fitEllipse with outlier rejection: points off the fit by more than max(0.75 px, 2.5 x the
// median residual) are dropped and the fit repeated (3 rounds). False with fewer than 12 points.
bool robust_ellipse_fit(const std::vector<cv::Point2d>& pts, cv::RotatedRect& out) {
  std::vector<char> keep(pts.size(), 1);
  for (int round = 0; round < 3; ++round) {
    std::vector<cv::Point2f> use;
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (keep[i]) use.emplace_back(pts[i]);
    if (use.size() < 12) return false;
    const cv::RotatedRect f = cv::fitEllipse(use);
    // An ellipse much larger than its points' extent (nearly collinear points) is no outline.
    const cv::Rect extent = cv::boundingRect(use);
    const double reach = 2.0 * std::max(extent.width, extent.height) + 4.0;  // px
    if (!(std::isfinite(f.size.width) && std::isfinite(f.size.height) && f.size.width > 2.0 &&
          f.size.height > 2.0 && f.size.width <= reach && f.size.height <= reach &&
          std::isfinite(f.center.x) && std::isfinite(f.center.y)))
      return false;
    out = f;
    const double a = 0.25 * (f.size.width + f.size.height);
    std::vector<double> res(pts.size()), kept;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      res[i] = std::abs(ellipse_rho(f, pts[i]) - 1.0) * a;
      if (keep[i]) kept.push_back(res[i]);
    }
    std::nth_element(kept.begin(), kept.begin() + static_cast<std::ptrdiff_t>(kept.size() / 2),
                     kept.end());
    const double tol = std::max(0.75, 2.5 * kept[kept.size() / 2]);
    for (std::size_t i = 0; i < pts.size(); ++i) keep[i] = res[i] <= tol;
  }
  return true;
}

// The affine map of ellipse P onto the unit circle: n = N (q - c), N = diag(2/w, 2/h) R(-angle).
Eigen::Matrix2d normalising_map(const cv::RotatedRect& P) {
  const double phi = P.angle * ra::kPi / 180.0;
  Eigen::Matrix2d R;
  R << std::cos(phi), std::sin(phi), -std::sin(phi), std::cos(phi);
  return Eigen::Vector2d(2.0 / P.size.width, 2.0 / P.size.height).asDiagonal() * R;
}

// Algebraic (Kasa) circle fit x^2 + y^2 + D x + E y + F = 0 with outlier rejection as
// robust_ellipse_fit (tolerance in the same units: max(tol_floor, 2.5 x the median residual)).
bool robust_circle_fit(const std::vector<Eigen::Vector2d>& pts, double tol_floor,
                       Eigen::Vector2d& centre, double& radius) {
  std::vector<char> keep(pts.size(), 1);
  for (int round = 0; round < 3; ++round) {
    int m = 0;
    for (char k : keep) m += k;
    if (m < 12) return false;
    Eigen::MatrixXd A(m, 3);
    Eigen::VectorXd b(m);
    int row = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (!keep[i]) continue;
      A.row(row) << pts[i].x(), pts[i].y(), 1.0;
      b(row++) = -pts[i].squaredNorm();
    }
    const Eigen::Vector3d x = A.colPivHouseholderQr().solve(b);
    centre = -0.5 * x.head<2>();
    const double r2 = centre.squaredNorm() - x(2);
    if (!(r2 > 0.0) || !std::isfinite(r2)) return false;
    radius = std::sqrt(r2);
    std::vector<double> res(pts.size()), kept;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      res[i] = std::abs((pts[i] - centre).norm() - radius);
      if (keep[i]) kept.push_back(res[i]);
    }
    std::nth_element(kept.begin(), kept.begin() + static_cast<std::ptrdiff_t>(kept.size() / 2),
                     kept.end());
    const double tol = std::max(tol_floor, 2.5 * kept[kept.size() / 2]);
    for (std::size_t i = 0; i < pts.size(); ++i) keep[i] = res[i] <= tol;
  }
  return true;
}

// Steps (a)-(c) above from the current face ellipse e (a circle at first); `lug_dirs` are image
// directions (atan2, radians) of the lugs to leave out of (b). False when a fit fails or the
// mean radius moves by more than 30 %.
bool fit_face_ellipse(const cv::Mat& grey_f, const std::vector<double>& lug_dirs,
                      cv::RotatedRect& e) {
  const double r0 = 0.25 * (e.size.width + e.size.height);
  cv::RotatedRect P;
  if (!robust_ellipse_fit(radial_edge_points(grey_f, e, 0.45, 0.95, 1.0, {}), P)) return false;
  const std::vector<cv::Point2d> outer = radial_edge_points(grey_f, P, 1.22, 1.75, -1.0, lug_dirs);
  const Eigen::Matrix2d N = normalising_map(P);
  std::vector<Eigen::Vector2d> normalised;
  for (const cv::Point2d& q : outer)
    normalised.push_back(N * Eigen::Vector2d(q.x - P.center.x, q.y - P.center.y));
  Eigen::Vector2d c_n;
  double rho = 0.0;
  const double px = 2.0 / (P.size.width + P.size.height);  // one pixel in normalised units
  if (!robust_circle_fit(normalised, 0.75 * px, c_n, rho)) return false;
  const Eigen::Vector2d c = Eigen::Vector2d(P.center.x, P.center.y) + N.inverse() * c_n;
  cv::RotatedRect f(
      cv::Point2f(static_cast<float>(c.x()), static_cast<float>(c.y())),
      cv::Size2f(static_cast<float>(rho * P.size.width), static_cast<float>(rho * P.size.height)),
      P.angle);
  // (d) The outer points within max(1 px, 4 %) of that constrained ellipse (the side wall's and
  // the lugs' points lie further out) fitted freely: the face's own axis ratio and angle.
  std::vector<cv::Point2f> inliers;
  const double a_f = 0.25 * (f.size.width + f.size.height);
  for (const cv::Point2d& q : outer)
    if (std::abs(ellipse_rho(f, q) - 1.0) * a_f <= std::max(1.0, 0.04 * a_f))
      inliers.emplace_back(q);
  if (inliers.size() >= 24) {
    const cv::RotatedRect g = cv::fitEllipse(inliers);
    if (std::isfinite(g.size.width) && std::isfinite(g.size.height) &&
        std::abs(0.25 * (g.size.width + g.size.height) - a_f) <= 0.05 * a_f &&
        cv::norm(cv::Point2d(g.center - f.center)) <= 0.1 * a_f)
      f = g;
  }
  const double rf = 0.25 * (f.size.width + f.size.height);
  if (!(std::abs(rf - r0) <= 0.3 * r0) || std::min(f.size.width, f.size.height) < 4.0) return false;
  e = f;
  return true;
}

// One standard normal pair by Box-Muller from two 53-bit uniforms.
std::array<double, 2> normal_pair(std::mt19937_64& gen) {
  const double u1 = (static_cast<double>(gen() >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
  const double u2 = static_cast<double>(gen() >> 11) * 0x1.0p-53;          // [0, 1)
  const double m = std::sqrt(-2.0 * std::log(u1));
  return {m * std::cos(kTwoPi * u2), m * std::sin(kTwoPi * u2)};
}

}  // namespace

cv::Mat adaptor_grey_image(const cv::Mat& image) {
  require(
      !image.empty() && image.depth() == CV_8U && (image.channels() == 1 || image.channels() == 3),
      "image must be a non-empty 8-bit RGB (CV_8UC3) or grey (CV_8UC1) image");
  if (image.channels() == 1) return image.clone();
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_RGB2GRAY);
  return grey;
}

std::vector<AdaptorCircleCandidate> adaptor_hough_candidates(const cv::Mat& image,
                                                             const Eigen::Matrix3d& K,
                                                             const AdaptorDetectorParams& params) {
  check_params(params);
  check_K(K);
  const cv::Mat grey = blurred(adaptor_grey_image(image), params.blur_sigma_px);
  const double fx = K(0, 0);
  const double r_face_min = fx * ra::kFaceOuterRadius_m / params.max_distance_m;
  const double r_face_max = fx * ra::kFaceOuterRadius_m / params.min_distance_m;
  const int min_r = std::max(
      3, static_cast<int>(std::floor(r_face_min * ra::kPoppetRadius_m / ra::kFaceOuterRadius_m)));
  const int max_r = std::max(min_r + 1, static_cast<int>(std::ceil(r_face_max)));
  std::vector<cv::Vec3f> circles;
  cv::HoughCircles(grey, circles, cv::HOUGH_GRADIENT_ALT, params.hough_dp,
                   std::max(2.0, 0.5 * min_r), params.hough_canny_high, params.hough_perfectness,
                   min_r, max_r);
  std::vector<AdaptorCircleCandidate> out;
  for (const cv::Vec3f& c : circles) {
    if (static_cast<int>(out.size()) >= params.max_candidates) break;
    out.push_back({cv::Point2d(c[0], c[1]), c[2]});
  }
  return out;
}

double adaptor_template_score(const cv::Mat& grey, const cv::Point2d& centre_px, double radius_px,
                              double poppet_level) {
  require(std::isfinite(radius_px) && radius_px >= 2.0, "template radius must be >= 2 px");
  return adaptor_template_score_ellipse(
      grey,
      cv::RotatedRect(
          centre_px,
          cv::Size2f(static_cast<float>(2 * radius_px), static_cast<float>(2 * radius_px)), 0.0f),
      poppet_level);
}

double adaptor_template_score_ellipse(const cv::Mat& grey, const cv::RotatedRect& face_ellipse_px,
                                      double poppet_level) {
  require(!grey.empty() && grey.type() == CV_8UC1, "template score needs a CV_8UC1 image");
  const cv::RotatedRect& e = face_ellipse_px;
  require(std::isfinite(e.size.width) && std::isfinite(e.size.height) && e.size.width >= 4.0 &&
              e.size.height >= 4.0 && std::isfinite(e.angle) && std::isfinite(e.center.x) &&
              std::isfinite(e.center.y),
          "template ellipse axes must be >= 4 px");
  const int h = static_cast<int>(std::ceil(0.5 * std::max(e.size.width, e.size.height))) + 1;
  const int ix = static_cast<int>(std::lround(e.center.x));
  const int iy = static_cast<int>(std::lround(e.center.y));
  const cv::Rect roi(ix - h, iy - h, 2 * h + 1, 2 * h + 1);
  if (roi.x < 0 || roi.y < 0 || roi.x + roi.width > grey.cols || roi.y + roi.height > grey.rows)
    return -1.0;
  constexpr int kShift = 4;  // sub-pixel drawing: 1/16 px
  const double scale = 1 << kShift;
  const cv::Point c(static_cast<int>(std::lround((h + e.center.x - ix) * scale)),
                    static_cast<int>(std::lround((h + e.center.y - iy) * scale)));
  auto axes = [&](double r_m) {
    const double f = r_m / ra::kFaceOuterRadius_m * 0.5 * scale;
    return cv::Size(static_cast<int>(std::lround(e.size.width * f)),
                    static_cast<int>(std::lround(e.size.height * f)));
  };
  cv::Mat templ(roi.size(), CV_8UC1, cv::Scalar(0)), mask(roi.size(), CV_8UC1, cv::Scalar(0));
  cv::ellipse(mask, c, axes(ra::kFaceOuterRadius_m), e.angle, 0, 360, cv::Scalar(255), cv::FILLED,
              cv::LINE_8, kShift);
  cv::ellipse(templ, c, axes(ra::kFaceOuterRadius_m), e.angle, 0, 360, cv::Scalar(255), cv::FILLED,
              cv::LINE_AA, kShift);
  cv::ellipse(templ, c, axes(ra::kBoreRadius_m), e.angle, 0, 360, cv::Scalar(0), cv::FILLED,
              cv::LINE_AA, kShift);
  cv::ellipse(templ, c, axes(ra::kPoppetRadius_m), e.angle, 0, 360,
              cv::Scalar(255.0 * poppet_level), cv::FILLED, cv::LINE_AA, kShift);
  // The gap between the poppet's edge and the bore edge is left out of the mask: it looks into
  // the 10 mm recess (dark when its floor is open, bright where the bore's floor or wall is lit)
  // and, the poppet being recessed, moves against the face under tilt (the mask keeps the
  // poppet within 0.92 of its radius).
  cv::ellipse(mask, c, axes(ra::kBoreRadius_m), e.angle, 0, 360, cv::Scalar(0), cv::FILLED,
              cv::LINE_8, kShift);
  cv::ellipse(mask, c, axes(0.92 * ra::kPoppetRadius_m), e.angle, 0, 360, cv::Scalar(255),
              cv::FILLED, cv::LINE_8, kShift);
  cv::Mat result;
  cv::matchTemplate(grey(roi), templ, result, cv::TM_CCOEFF_NORMED, mask);
  const double s = result.at<float>(0, 0);
  return std::isfinite(s) ? std::clamp(s, -1.0, 1.0) : -1.0;
}

std::optional<AdaptorDetection> detect_adaptor(const cv::Mat& image, const Eigen::Matrix3d& K,
                                               const AdaptorDetectorParams& params) {
  const std::vector<AdaptorCircleCandidate> candidates = adaptor_hough_candidates(image, K, params);
  if (candidates.empty()) return std::nullopt;
  const cv::Mat grey = adaptor_grey_image(image);
  const cv::Mat grey_blurred = blurred(grey, params.blur_sigma_px);
  cv::Mat grey_f;
  grey_blurred.convertTo(grey_f, CV_32F);
  const double fx = K(0, 0);
  const double r_face_min = fx * ra::kFaceOuterRadius_m / params.max_distance_m;
  const double r_face_max = fx * ra::kFaceOuterRadius_m / params.min_distance_m;

  std::optional<AdaptorDetection> best;
  for (const AdaptorCircleCandidate& cand : candidates) {
    // The candidate read as the face edge, the bore edge, the poppet edge or the flange edge
    // (the flange 0.060-0.066 m behind the face: its image radius read at 1 m).
    for (double ratio : {1.0, ra::kFaceOuterRadius_m / ra::kBoreRadius_m,
                         ra::kFaceOuterRadius_m / ra::kPoppetRadius_m,
                         ra::kFaceOuterRadius_m / ra::kFlangeRadius_m * 1.063}) {
      const double r_read = cand.radius_px * ratio;
      if (r_read < 0.85 * r_face_min || r_read > 1.15 * r_face_max) continue;
      // HOUGH_GRADIENT_ALT's radius is coarse for small circles: the radius within +-15 % that
      // maximises the (circular) template score; a tilted face scores lower on a circle, so
      // this first gate is kPreTemplateSlack below min_template_score.
      double r = r_read, t = -1.0;
      const double step = std::max(0.25, 0.02 * r_read);
      for (double rr = 0.85 * r_read; rr <= 1.15 * r_read; rr += step) {
        if (rr < 2.0) continue;
        const double score = adaptor_template_score(grey, cand.centre_px, rr, params.poppet_level);
        if (score > t) t = score, r = rr;
      }
      if (t < params.min_template_score - kPreTemplateSlack) continue;
      // Step 5: the face ellipse from the radial edges (no lug knowledge), the lug phase on it,
      // the ellipse again with the lug sectors left out, the lug phase again.
      cv::RotatedRect e(cand.centre_px,
                        cv::Size2f(static_cast<float>(2 * r), static_cast<float>(2 * r)), 0.0f);
      if (!fit_face_ellipse(grey_f, {}, e)) continue;
      LugFit lugs = fit_lugs(grey_blurred, K, e);
      std::vector<double> lug_dirs;
      for (int k = 0; k < 3; ++k) {
        const cv::Point2d q =
            ellipse_point(e, lugs.phase_rad + k * kTwoPi / 3.0, 1.0) - cv::Point2d(e.center);
        lug_dirs.push_back(std::atan2(q.y, q.x));
      }
      if (!fit_face_ellipse(grey_f, lug_dirs, e)) continue;
      const double r_e = 0.25 * (e.size.width + e.size.height);
      if (r_e < 0.85 * r_face_min || r_e > 1.15 * r_face_max) continue;
      AdaptorDetection d;
      d.template_score = adaptor_template_score_ellipse(grey, e, params.poppet_level);
      lugs = fit_lugs(grey_blurred, K, e);
      if (d.template_score < params.min_template_score || lugs.score < params.min_lug_score)
        continue;
      d.ellipse_px = e;
      d.centre_px = e.center;
      d.radius_px = r_e;
      d.lug_score = lugs.score;
      d.score = std::min(d.template_score, d.lug_score);
      // The lugs' image angles: t + the ellipse's angle (atan2 of the lug's direction for a
      // face-on view), lug 0's wrapped into [0, 2 pi / 3).
      const double phi = e.angle * ra::kPi / 180.0;
      const double psi0 =
          std::fmod(std::fmod(lugs.phase_rad + phi, kTwoPi / 3.0) + kTwoPi / 3.0, kTwoPi / 3.0);
      for (int k = 0; k < 3; ++k) d.lug_angles_rad[k] = psi0 + k * kTwoPi / 3.0;
      if (params.ellipse_features) {
        // On the ellipse parametrisation (weak perspective: see fit_lugs): the face-edge points
        // on e, the lug centres on e scaled by circle_scale.
        // The lug circle lies 16 mm behind the face: for a face tilted by tau (cos tau = the
        // axis ratio) its image centre moves by 0.016 sin tau fx / d along the minor axis, to
        // one side or the other (the two normals that one ellipse allows): the side whose lug
        // profile correlates better is taken.
        const double major = 0.5 * std::max(e.size.width, e.size.height);
        const double minor = 0.5 * std::min(e.size.width, e.size.height);
        const double sin_tau = std::sqrt(std::max(0.0, 1.0 - (minor / major) * (minor / major)));
        const double shift = -ra::kLugCentreZ_m * sin_tau * K(0, 0) / face_depth_m(K, e);
        const cv::Point2d minor_dir = e.size.width >= e.size.height
                                          ? cv::Point2d(-std::sin(phi), std::cos(phi))
                                          : cv::Point2d(std::cos(phi), std::sin(phi));
        cv::RotatedRect e_lug = e;
        LugFit lug_fit;
        for (const double side : {-1.0, 1.0}) {
          cv::RotatedRect trial = e;
          trial.center += cv::Point2f(static_cast<float>(side * shift * minor_dir.x),
                                      static_cast<float>(side * shift * minor_dir.y));
          const LugFit f = fit_lugs(grey_blurred, K, trial);
          if (f.score > lug_fit.score) lug_fit = f, e_lug = trial;
        }
        const double s_lug = circle_scale(K, e, ra::kLugCentreRadius_m, ra::kLugCentreZ_m);
        for (int k = 0; k < 3; ++k) {
          const double t_k = lug_fit.phase_rad + k * kTwoPi / 3.0;
          d.lug_centres_px[k] = ellipse_point(behind_face(K, e_lug, ra::kLugCentreZ_m), t_k, s_lug);
          d.face_edge_px[k] = ellipse_point(e, t_k, 1.0);
        }
      } else {
        // Fronto-parallel model: the face at the depth fx R / r (r: the mean semi-axis) on the
        // ray through the centre, the points projected through K.
        const double depth = K(0, 0) * ra::kFaceOuterRadius_m / d.radius_px;
        const Eigen::Vector3d centre_C =
            depth * (K.inverse() * Eigen::Vector3d(e.center.x, e.center.y, 1.0));
        auto project = [&](double rho, double psi, double z_A) {
          const Eigen::Vector3d q =
              K * (centre_C + Eigen::Vector3d(rho * std::cos(psi), rho * std::sin(psi), -z_A));
          return cv::Point2d(q.x() / q.z(), q.y() / q.z());
        };
        for (int k = 0; k < 3; ++k) {
          d.lug_centres_px[k] =
              project(ra::kLugCentreRadius_m, d.lug_angles_rad[k], ra::kLugCentreZ_m);
          d.face_edge_px[k] = project(ra::kFaceOuterRadius_m, d.lug_angles_rad[k], ra::kFaceZ_m);
        }
      }
      // The box of the whole outline: the flange rim's ellipse (radius 0.075 m, taken at
      // z = -0.063 m, the middle of its 6 mm edge), as e scaled about its centre.
      const double s_fl =
          circle_scale(K, e, ra::kFlangeRadius_m, 0.5 * (ra::kFlangeTopZ_m + ra::kFlangeBottomZ_m));
      const double a = 0.5 * s_fl * e.size.width, b = 0.5 * s_fl * e.size.height;
      const double hw = std::hypot(a * std::cos(phi), b * std::sin(phi));
      const double hh = std::hypot(a * std::sin(phi), b * std::cos(phi));
      const cv::Point2f c_fl =
          behind_face(K, e, 0.5 * (ra::kFlangeTopZ_m + ra::kFlangeBottomZ_m)).center;
      d.box_px = cv::Rect2d(c_fl.x - hw, c_fl.y - hh, 2 * hw, 2 * hh);
      if (!best || d.score > best->score) best = d;
    }
  }
  return best;
}

cv::Rect2d oracle_adaptor_box(const cv::Rect2d& truth_px, const OracleBoxNoise& noise,
                              std::mt19937_64& gen) {
  if (!(std::isfinite(noise.corner_sigma_px) && noise.corner_sigma_px >= 0.0))
    throw std::invalid_argument("oracle_adaptor_box: corner_sigma_px must be finite and >= 0");
  if (!(std::isfinite(truth_px.x) && std::isfinite(truth_px.y) && std::isfinite(truth_px.width) &&
        std::isfinite(truth_px.height) && truth_px.width >= 0.0 && truth_px.height >= 0.0))
    throw std::invalid_argument(
        "oracle_adaptor_box: truth box must be finite with width, height >= 0");
  const std::array<double, 2> a = normal_pair(gen), b = normal_pair(gen);
  const double s = noise.corner_sigma_px;
  double x0 = truth_px.x + s * a[0], y0 = truth_px.y + s * a[1];
  double x1 = truth_px.x + truth_px.width + s * b[0], y1 = truth_px.y + truth_px.height + s * b[1];
  if (x1 < x0) std::swap(x0, x1);
  if (y1 < y0) std::swap(y0, y1);
  return {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace vtr
