#include "perception/marker_matching.h"

#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "perception/hungarian_assignment.h"

namespace vtr {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// 4-marker bases of the layout, ranked by the second singular value of the centred points (how
// far from collinear; ties to the lexicographically first), chosen to cover (see below).
std::vector<std::array<int, 4>> ranked_bases(const std::vector<Eigen::Vector3d>& model, int count) {
  const int m = static_cast<int>(model.size());
  std::vector<std::pair<double, std::array<int, 4>>> all;
  for (int a = 0; a < m; ++a) {
    for (int b = a + 1; b < m; ++b) {
      for (int c = b + 1; c < m; ++c) {
        for (int d = c + 1; d < m; ++d) {
          const std::array<int, 4> idx{a, b, c, d};
          Eigen::Matrix<double, 3, 4> X;
          for (int k = 0; k < 4; ++k) X.col(k) = model[idx[k]];
          X.colwise() -= X.rowwise().mean();
          const Eigen::JacobiSVD<Eigen::Matrix<double, 3, 4>> svd(X);
          all.push_back({svd.singularValues()(1), idx});
        }
      }
    }
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const auto& x, const auto& y) { return x.first > y.first; });
  // Cover first: each next basis keeps as few as possible of the markers that all chosen bases
  // contain (ties to the better spread), until no marker is in every basis, so that one missing
  // marker cannot defeat all of them (three bases suffice for 7 markers); then the best spread.
  std::vector<std::array<int, 4>> out;
  std::vector<bool> taken(all.size(), false);
  std::vector<bool> in_all(m, true);
  const auto contains = [](const std::array<int, 4>& b, int i) {
    return std::find(b.begin(), b.end(), i) != b.end();
  };
  const auto kept = [&](const std::array<int, 4>& b) {
    int c = 0;
    for (int i = 0; i < m; ++i) c += in_all[i] && contains(b, i);
    return c;
  };
  while (static_cast<int>(out.size()) < count &&
         std::find(in_all.begin(), in_all.end(), true) != in_all.end()) {
    std::size_t pick = all.size();
    for (std::size_t k = 0; k < all.size(); ++k) {
      if (!taken[k] && (pick == all.size() || kept(all[k].second) < kept(all[pick].second)))
        pick = k;
    }
    if (pick == all.size()) break;
    taken[pick] = true;
    out.push_back(all[pick].second);
    for (int i = 0; i < m; ++i) in_all[i] = in_all[i] && contains(all[pick].second, i);
  }
  for (std::size_t k = 0; k < all.size() && static_cast<int>(out.size()) < count; ++k) {
    if (!taken[k]) out.push_back(all[k].second);
  }
  return out;
}

std::vector<Eigen::Vector2d> to_pixels(const std::vector<Eigen::Vector2d>& xy,
                                       const Eigen::Matrix3d& K) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(xy.size());
  for (const Eigen::Vector2d& p : xy) out.push_back(normalised_to_pixel(p, K));
  return out;
}

// A pose scored against the detections (see match_first_frame).
struct Scored {
  double score = kInf;
  MarkerPose pose;
  std::vector<MarkerMatch> matches;
};

Scored score_pose(const std::vector<Eigen::Vector3d>& model, const MarkerPose& pose,
                  const RigCamera& camera, const std::vector<Eigen::Vector2d>& detected_px,
                  double gate_px, double truncation_px) {
  Scored s;
  s.pose = pose;
  s.matches = match_projected_markers(project_markers(model, pose, camera), detected_px, gate_px);
  const double g2 = truncation_px * truncation_px;
  s.score = g2 * static_cast<double>(model.size() - s.matches.size());
  for (const MarkerMatch& mm : s.matches) s.score += std::min(mm.distance_px * mm.distance_px, g2);
  return s;
}

std::vector<MarkerObservation> observations(const std::vector<MarkerMatch>& matches,
                                            const std::vector<Eigen::Vector2d>& detected_xy) {
  std::vector<MarkerObservation> obs;
  for (const MarkerMatch& mm : matches)
    obs.push_back({mm.model_index, detected_xy[mm.detection_index]});
  return obs;
}

}  // namespace

std::vector<Eigen::Vector2d> project_markers(const std::vector<Eigen::Vector3d>& model_points_m,
                                             const MarkerPose& pose, const RigCamera& camera) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(model_points_m.size());
  for (const Eigen::Vector3d& p : model_points_m) out.push_back(project_marker(p, pose, camera));
  return out;
}

Eigen::MatrixXd projection_distance_matrix(const std::vector<Eigen::Vector2d>& projected_px,
                                           const std::vector<Eigen::Vector2d>& detected_px) {
  const int m = static_cast<int>(projected_px.size());
  const int n = static_cast<int>(detected_px.size());
  Eigen::MatrixXd err(m, n);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j) {
      err(i, j) = projected_px[i].allFinite() ? (projected_px[i] - detected_px[j]).norm() : kInf;
    }
  }
  return err;
}

std::vector<MarkerMatch> match_projected_markers(const std::vector<Eigen::Vector2d>& projected_px,
                                                 const std::vector<Eigen::Vector2d>& detected_px,
                                                 double gate_px) {
  std::vector<MarkerMatch> matches;
  if (projected_px.empty() || detected_px.empty()) return matches;
  const Eigen::MatrixXd err = projection_distance_matrix(projected_px, detected_px);  // Eq. 1
  const double cap = 2.0 * gate_px;
  const Eigen::MatrixXd capped = err.unaryExpr([cap](double d) { return std::min(d, cap); });
  const Assignment a = hungarian_assignment(capped);  // Kuhn-Munkres, seed 004 ref. [17]
  for (int i = 0; i < static_cast<int>(projected_px.size()); ++i) {
    const int j = a.row_to_col[i];
    if (j >= 0 && err(i, j) <= gate_px) matches.push_back({i, j, err(i, j)});
  }
  return matches;
}

FirstFrameMatch match_first_frame(const std::vector<Eigen::Vector3d>& model_points_m,
                                  const std::vector<Eigen::Vector2d>& detected_xy,
                                  const RigCamera& camera, const FirstFrameOptions& options) {
  FirstFrameMatch out;
  const int n = static_cast<int>(detected_xy.size());
  if (model_points_m.size() < 4 || n < 4) return out;
  const std::vector<Eigen::Vector2d> detected_px = to_pixels(detected_xy, camera.K);
  const RigCamera own{camera.K, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()};

  // Hypotheses: each ordered choice of 4 distinct detections for each basis, solved by LHM from
  // the weak-perspective start and again from its mirror partner: a nearly planar basis has two
  // poses that fit it about equally (reflect the model about its plane and the camera about
  // the line of sight: R' = S R M, S = I - 2 d d^T, M = I - 2 n n^T); the full layout decides.
  std::vector<std::pair<double, MarkerPose>> hypotheses;
  for (const std::array<int, 4>& basis :
       ranked_bases(model_points_m, std::max(1, options.max_bases))) {
    Eigen::Matrix<double, 3, 4> X;
    for (int k = 0; k < 4; ++k) X.col(k) = model_points_m[basis[k]];
    const Eigen::Vector3d centroid_M = X.rowwise().mean();
    X.colwise() -= centroid_M;
    const Eigen::JacobiSVD<Eigen::Matrix<double, 3, 4>> svd(X, Eigen::ComputeFullU);
    const Eigen::Vector3d normal_M = svd.matrixU().col(2);
    const Eigen::Matrix3d M = Eigen::Matrix3d::Identity() - 2.0 * normal_M * normal_M.transpose();
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        for (int c = 0; c < n; ++c) {
          for (int d = 0; d < n; ++d) {
            if (a == b || a == c || a == d || b == c || b == d || c == d) continue;
            const std::array<int, 4> det{a, b, c, d};
            std::vector<MarkerObservation> obs;
            for (int k = 0; k < 4; ++k) obs.push_back({basis[k], detected_xy[det[k]]});
            const std::vector<CameraView> views{CameraView{own, obs}};
            const LhmResult r =
                lhm_pose(model_points_m, views, std::nullopt, options.hypothesis_lhm);
            const Eigen::Vector3d sight = (r.pose.R_LM * centroid_M + r.pose.p_LM_m).normalized();
            MarkerPose mirror;
            mirror.R_LM =
                (Eigen::Matrix3d::Identity() - 2.0 * sight * sight.transpose()) * r.pose.R_LM * M;
            const LhmResult r2 = lhm_pose(model_points_m, views, mirror, options.hypothesis_lhm);
            for (const LhmResult* h : {&r, &r2}) {
              ++out.hypotheses;
              const Scored s = score_pose(model_points_m, h->pose, own, detected_px,
                                          options.match_gate_px, options.match_gate_px);
              hypotheses.push_back({s.score, h->pose});
            }
          }
        }
      }
    }
  }
  std::stable_sort(hypotheses.begin(), hypotheses.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });

  // Refinement of the best few: LHM on all matches, re-matched once with the refined pose.
  Scored best;
  const int refine =
      std::min<int>(std::max(1, options.refined_hypotheses), static_cast<int>(hypotheses.size()));
  for (int h = 0; h < refine; ++h) {
    Scored s = score_pose(model_points_m, hypotheses[h].second, own, detected_px,
                          options.match_gate_px, options.inlier_px);
    for (int round = 0; round < 2 && s.matches.size() >= 4; ++round) {
      const LhmResult r =
          lhm_pose(model_points_m, {CameraView{own, observations(s.matches, detected_xy)}}, s.pose,
                   options.refine_lhm);
      s = score_pose(model_points_m, r.pose, own, detected_px, options.match_gate_px,
                     options.inlier_px);
    }
    const bool enough = static_cast<int>(s.matches.size()) >= std::max(4, options.min_matches);
    if (enough && s.score < best.score) best = s;
  }
  if (static_cast<int>(best.matches.size()) < std::max(4, options.min_matches)) return out;
  out.ok = true;
  out.matches = best.matches;
  // The pose in the rig frame L: p_L = R_LC p_C + p_LC with p_C = R_CM p_M + p_CM.
  out.pose.R_LM = camera.R_LC * best.pose.R_LM;
  out.pose.p_LM_m = camera.R_LC * best.pose.p_LM_m + camera.p_LC_m;
  out.rms_px =
      reprojection_error(model_points_m,
                         {CameraView{camera, observations(best.matches, detected_xy)}}, out.pose)
          .rms_px;
  return out;
}

}  // namespace vtr
