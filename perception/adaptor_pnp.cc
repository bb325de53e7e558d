#include "perception/adaptor_pnp.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace vtr {
namespace {

namespace ra = refuelling_adaptor;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("adaptor PnP: " + what);
}

}  // namespace

double rotation_angle_between_rad(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b) {
  return Eigen::AngleAxisd(R_a.transpose() * R_b).angle();
}

std::optional<AdaptorPose> solve_adaptor_pnp(
    const std::array<cv::Point2d, ra::kPnpPointCount>& image_points_px, const Eigen::Matrix3d& K,
    const Eigen::Matrix<double, 5, 1>& D, const AdaptorPnpParams& params) {
  require(K.allFinite() && K(0, 0) > 0.0 && K(1, 1) > 0.0 && K(2, 0) == 0.0 && K(2, 1) == 0.0 &&
              K(2, 2) == 1.0,
          "K must be a finite pinhole matrix with fx, fy > 0");
  require(D.allFinite(), "D must be finite");
  require(std::isfinite(params.max_rms_reprojection_px) && params.max_rms_reprojection_px > 0.0,
          "max_rms_reprojection_px must be > 0");
  // Solved for R_CF = R_CA R_FA^T with the model points in the "facing" frame F, X_F = R_FA X_A,
  // R_FA = diag(1, -1, -1) (frame A seen face-on: z_A along -z_C): the poses met in practice then
  // have rotations far from 180 deg, where cv::Rodrigues (and the LM on its rotation vector)
  // loses precision (about 1e-8 rad at exactly 180 deg, the face-on pose in frame A).
  const Eigen::Matrix3d R_FA = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (const Eigen::Vector3d& p_A : ra::pnp_object_points_A_m()) {
    const Eigen::Vector3d p = R_FA * p_A;
    object.emplace_back(p.x(), p.y(), p.z());
  }
  for (const cv::Point2d& q : image_points_px) {
    require(std::isfinite(q.x) && std::isfinite(q.y), "image points must be finite");
    image.push_back(q);
  }
  cv::Matx33d Kcv;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) Kcv(r, c) = K(r, c);
  cv::Matx<double, 5, 1> Dcv;
  for (int i = 0; i < 5; ++i) Dcv(i, 0) = D(i);
  const cv::TermCriteria lm_criteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-14);
  auto reprojection_rms = [&](const cv::Mat& rv, const cv::Mat& tv) {
    std::vector<cv::Point2d> q;
    cv::projectPoints(object, rv, tv, Kcv, Dcv, q);
    double sum2 = 0.0;
    for (std::size_t i = 0; i < q.size(); ++i) sum2 += (q[i] - image[i]).dot(q[i] - image[i]);
    return std::sqrt(sum2 / static_cast<double>(q.size()));
  };
  // The Necker partner of a pose: the nearly flat set (16 mm deep) seen tilted has a second
  // reprojection minimum with the face normal mirrored about the line of sight.
  auto necker_flip = [](const cv::Mat& rv, const cv::Mat& tv) {
    cv::Matx33d Rs;
    cv::Rodrigues(rv, Rs);
    Eigen::Matrix3d R0;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R0(r, c) = Rs(r, c);
    const Eigen::Vector3d v =
        Eigen::Vector3d(tv.at<double>(0), tv.at<double>(1), tv.at<double>(2)).normalized();
    const Eigen::Vector3d n = R0.col(2);  // face normal (F's z) in C
    const Eigen::Matrix3d R1 =
        Eigen::Quaterniond::FromTwoVectors(n, 2.0 * n.dot(v) * v - n).toRotationMatrix() * R0;
    cv::Matx33d R1cv;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R1cv(r, c) = R1(r, c);
    cv::Mat out;
    cv::Rodrigues(R1cv, out);
    return out;
  };
  // Starts: SQPNP and EPnP, each as found and Necker-flipped; LM from each, the lowest
  // reprojection error wins. (SQPNP alone, although globally optimal in its object-space error,
  // leaves the reprojection error in the wrong basin for about 3.5 % of 0.5 px noise draws at
  // 40 deg tilt and 1 m, with 3 px RMS instead of 0.5 px.)
  cv::Mat rvec, tvec;
  double best_rms = std::numeric_limits<double>::infinity();
  try {
    for (const int method : {cv::SOLVEPNP_SQPNP, cv::SOLVEPNP_EPNP}) {
      cv::Mat rv, tv;
      if (!cv::solvePnP(object, image, Kcv, Dcv, rv, tv, false, method)) continue;
      if (!cv::checkRange(rv) || !cv::checkRange(tv)) continue;
      std::vector<std::pair<cv::Mat, cv::Mat>> starts = {{rv, tv}};
      if (params.refine_lm) starts.emplace_back(necker_flip(rv, tv), tv.clone());
      for (auto& [r0, t0] : starts) {
        if (params.refine_lm) cv::solvePnPRefineLM(object, image, Kcv, Dcv, r0, t0, lm_criteria);
        const double rms = reprojection_rms(r0, t0);
        if (rms < best_rms) best_rms = rms, rvec = r0, tvec = t0;
      }
    }
  } catch (const cv::Exception&) {
    return std::nullopt;
  }
  if (!std::isfinite(best_rms)) return std::nullopt;
  cv::Matx33d Rcv;
  cv::Rodrigues(rvec, Rcv);
  AdaptorPose pose;
  Eigen::Matrix3d R_CF;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R_CF(r, c) = Rcv(r, c);
    pose.p_CA_m(r) = tvec.at<double>(r);
  }
  pose.R_CA = R_CF * R_FA;
  if (!pose.R_CA.allFinite() || !pose.p_CA_m.allFinite()) return std::nullopt;
  for (const cv::Point3d& X : object)
    if ((R_CF * Eigen::Vector3d(X.x, X.y, X.z) + pose.p_CA_m).z() <= 0.0)
      return std::nullopt;  // behind the camera
  pose.rms_reprojection_px = reprojection_rms(rvec, tvec);
  if (!(pose.rms_reprojection_px <= params.max_rms_reprojection_px)) return std::nullopt;
  return pose;
}

std::array<cv::Point2d, ra::kPnpPointCount> adaptor_image_points(const AdaptorDetection& detection,
                                                                 int lug_shift) {
  require(lug_shift >= 0 && lug_shift < 3, "lug_shift must be 0, 1 or 2");
  std::array<cv::Point2d, ra::kPnpPointCount> pts;
  for (int j = 0; j < ra::kLugCount; ++j) {
    const int k = ((lug_shift - j) % 3 + 3) % 3;
    pts[j] = detection.lug_centres_px[k];
    pts[ra::kLugCount + j] = detection.face_edge_px[k];
  }
  return pts;
}

std::vector<AdaptorPose> adaptor_pose_candidates(const AdaptorDetection& detection,
                                                 const Eigen::Matrix3d& K,
                                                 const AdaptorPnpParams& params) {
  std::vector<AdaptorPose> out;
  for (int s = 0; s < ra::kLugCount; ++s) {
    std::optional<AdaptorPose> pose = solve_adaptor_pnp(
        adaptor_image_points(detection, s), K, Eigen::Matrix<double, 5, 1>::Zero(), params);
    if (!pose) continue;
    pose->lug_shift = s;
    out.push_back(*pose);
  }
  return out;
}

std::optional<AdaptorPose> adaptor_pose_from_detection(
    const AdaptorDetection& detection, const Eigen::Matrix3d& K,
    const std::optional<Eigen::Matrix3d>& R_CA_prior, const AdaptorPnpParams& params) {
  if (R_CA_prior) require(R_CA_prior->allFinite(), "R_CA_prior must be finite");
  const std::vector<AdaptorPose> candidates = adaptor_pose_candidates(detection, K, params);
  if (candidates.empty()) return std::nullopt;
  if (!R_CA_prior) return candidates.front();
  const AdaptorPose* best = &candidates.front();
  for (const AdaptorPose& c : candidates)
    if (rotation_angle_between_rad(c.R_CA, *R_CA_prior) <
        rotation_angle_between_rad(best->R_CA, *R_CA_prior))
      best = &c;
  return *best;
}

}  // namespace vtr
