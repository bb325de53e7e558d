// Marker-to-blob correspondence, seed 004 Sec. 2.2. Later frames: the markers projected with the
// previous pose against the detected blobs, the Euclidean distance matrix of Eq. 1, Kuhn-Munkres
// (perception/hungarian_assignment.h) and a pixel gate. First frame ("according to the known
// geometrical relationship of the 7 points"): pose hypotheses from every assignment of the
// detections to a well-spread 4-marker basis of the layout (LHM, perception/lhm_pose.h), each
// completed by Eq. 1 matching and scored by its truncated reprojection error; the best is kept.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "perception/lhm_pose.h"

namespace vtr {

/// One correspondence between a model marker and a detected blob.
struct MarkerMatch {
  int model_index = 0;       ///< index into the model points
  int detection_index = 0;   ///< index into the detections
  double distance_px = 0.0;  ///< Eq. 1 distance between projection and detection, pixels
};

/// Projections of all model points with `pose` into `camera`'s undistorted image, pixels
/// (project_marker; NaN for a point behind the camera).
std::vector<Eigen::Vector2d> project_markers(const std::vector<Eigen::Vector3d>& model_points_m,
                                             const MarkerPose& pose, const RigCamera& camera);

/// Seed 004 Eq. 1: Err(i, j) = |p_hat_i - p_j|, m projected x n detected points (pixels). A
/// projection that is not finite gets +infinity in its whole row.
Eigen::MatrixXd projection_distance_matrix(const std::vector<Eigen::Vector2d>& projected_px,
                                           const std::vector<Eigen::Vector2d>& detected_px);

/// Eq. 1 + Kuhn-Munkres: the minimum-total-distance assignment of projections to detections
/// (distances above gate_px and infinite ones are capped at 2 gate_px before assigning, so far
/// pairs cannot distort the near ones), then the pairs farther than gate_px (pixels) dropped.
/// Sorted by model_index.
std::vector<MarkerMatch> match_projected_markers(const std::vector<Eigen::Vector2d>& projected_px,
                                                 const std::vector<Eigen::Vector2d>& detected_px,
                                                 double gate_px);

/// Knobs of the first-frame search.
struct FirstFrameOptions {
  double match_gate_px = 8.0;   ///< Eq. 1 gate when completing a hypothesis, pixels
  double inlier_px = 3.0;       ///< truncation of the final score, pixels (<= match_gate_px)
  int max_bases = 3;            ///< 4-marker bases tried, best-spread first (>= 1)
  int refined_hypotheses = 12;  ///< best hypotheses refined with all their matches
  int min_matches = 5;          ///< fewest matched markers for success (>= 4)
  LhmOptions hypothesis_lhm{15, 1e-9, 1e-20};  ///< LHM of a 4-point hypothesis
  LhmOptions refine_lhm{};                     ///< LHM of a refinement
};

/// Result of the first-frame search.
struct FirstFrameMatch {
  bool ok = false;                   ///< at least min_matches markers matched
  std::vector<MarkerMatch> matches;  ///< the correspondences, sorted by model_index
  MarkerPose pose;                   ///< LHM pose from all matches
  double rms_px = 0.0;               ///< RMS reprojection error over the matches, pixels
  int hypotheses = 0;                ///< pose hypotheses evaluated (2 per basis assignment)
};

/// First frame (seed 004 Sec. 2.2): correspondences without a previous pose, from the layout
/// alone. `detected_xy` are undistorted normalised coordinates in `camera`. Deterministic (fixed
/// loop order, ties to the first). Needs >= 4 model points and >= 4 detections, else ok = false.
/// The score of a pose is sum over model markers of min(d^2, g^2), d its Eq. 1 distance (g^2 for
/// an unmatched marker), so clutter blobs and missing markers cost a bounded amount: g is
/// match_gate_px to rank the 4-point hypotheses, inlier_px to pick among the refined ones.
FirstFrameMatch match_first_frame(const std::vector<Eigen::Vector3d>& model_points_m,
                                  const std::vector<Eigen::Vector2d>& detected_xy,
                                  const RigCamera& camera,
                                  const FirstFrameOptions& options = FirstFrameOptions{});

}  // namespace vtr
