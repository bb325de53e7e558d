// The refuelling adaptor's face plane from the depth stream aligned to the colour image: the
// tilt of the face that a monocular PnP on a nearly flat, nearly symmetric target resolves badly
// (perception/adaptor_pnp.h; vtr's addition to seed 001 Sec. IV-C, which reads only the 3-D
// position from depth). The valid depth pixels on the face ring (between the bore and the outer
// edge of the detected face ellipse) are back-projected through K, X = z K^-1 [u, v, 1]^T; those
// within the ring's depth extent (its radius plus gate_margin_m) of the median depth are kept
// (gross outliers: spikes, the panel, a near occluder); Open3D's RANSAC plane segmentation
// (PointCloud::SegmentPlane, 3-point samples, on one OpenMP thread with a fixed seed so that it
// is deterministic: perception/single_thread_openmp.h) finds the ring's dominant plane with an
// inlier band of max(inlier_threshold_m_at_1m z^2, 2 depth units) at the median depth z (the band
// grows like the stereo depth error); that leaves out what the detected ellipse takes in besides
// the face (the body wall beside a tilted face, the bore's wall, the flange). Then a
// total-least-squares refit on the inliers (the centroid and the eigenvector of the smallest
// eigenvalue of their scatter matrix), twice, re-selecting the inliers of each refit. The
// result orients the PnP pose: adaptor_orientation_with_normal keeps
// PnP's roll about the face normal (the lug assignment) and takes the normal from depth.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>

#include "interfaces/refuelling_adaptor.h"

namespace vtr {

/// Parameters of the face-plane fit.
struct AdaptorFacePlaneParams {
  double depth_unit_m = 0.001;  ///< metres per depth count (RealSense default 1 mm; > 0)
  int min_valid_pixels = 30;    ///< fewest inlier pixels for a plane (>= 3)
  /// Inner edge of the annulus read, as a fraction of the face ellipse, in [0, outer_fraction):
  /// default the bore plus 10 % of the ring width (0.0331 / 0.0445), clear of the bore's edge.
  double inner_fraction =
      (refuelling_adaptor::kBoreRadius_m +
       0.1 * (refuelling_adaptor::kFaceOuterRadius_m - refuelling_adaptor::kBoreRadius_m)) /
      refuelling_adaptor::kFaceOuterRadius_m;
  /// Outer edge of the annulus as a fraction of the face ellipse, in (inner_fraction, 1]:
  /// default 0.95, clear of the outer edge (depth discontinuity, body wall).
  double outer_fraction = 0.95;
  /// Depth gate: points further than outer_fraction x 0.0445 m + gate_margin_m from the median
  /// depth are left out before the first fit, m (>= 0).
  double gate_margin_m = 0.02;
  /// RANSAC inlier band at 1 m, m (> 0); it scales as z^2. Default 0.01 m: about twice the D435's
  /// depth error at 640 x 480 (0.08 px / (337 px x 0.05 m) = 4.7 mm at 1 m).
  double inlier_threshold_m_at_1m = 0.01;
  int ransac_iterations = 200;  ///< RANSAC samples drawn (>= 1)
  std::uint64_t seed = 1;       ///< seed of Open3D's random engine for the samples
};

/// A plane fitted to the face ring, in the colour optical frame C (x right, y down, z forward).
struct AdaptorFacePlane {
  Eigen::Vector3d normal_C = Eigen::Vector3d::UnitZ();     ///< unit normal, towards the camera
  Eigen::Vector3d centroid_C_m = Eigen::Vector3d::Zero();  ///< centroid of the inliers, m
  double rms_residual_m = 0.0;  ///< RMS distance of the inliers from the plane, m
  /// Standard error of the normal's direction about the worse in-plane axis, rad: the residual
  /// variance over the scatter along that axis, sqrt(lambda_0 / (n lambda_1)) (lambda: the
  /// scatter matrix's eigenvalues, ascending; n: inliers), the least-squares normal's spread
  /// under independent depth noise.
  double normal_sigma_rad = 0.0;
  int ring_pixels = 0;    ///< pixels inside the annulus (within the image)
  int valid_pixels = 0;   ///< of those, with a depth (non-zero)
  int inlier_pixels = 0;  ///< of those, kept by the last fit
};

/// The face plane from the valid pixels of `depth` (CV_16UC1, counts of depth_unit_m, 0 = no
/// data; aligned with the image of K, OpenCV pixel centres at integers) inside the annulus
/// between inner_fraction and outer_fraction of face_ellipse_px (OpenCV RotatedRect: centre,
/// full axes, angle in degrees; the detector's face ellipse). None with fewer than
/// min_valid_pixels inliers or degenerate (collinear) points. Throws std::invalid_argument for
/// a bad image, K, ellipse or params.
std::optional<AdaptorFacePlane> fit_adaptor_face_plane(const cv::Mat& depth,
                                                       const Eigen::Matrix3d& K,
                                                       const cv::RotatedRect& face_ellipse_px,
                                                       const AdaptorFacePlaneParams& params = {});

/// Parameters of AdaptorNormalFilter.
struct AdaptorNormalFilterParams {
  double gate_rad = 0.087;  ///< a normal further than this from the estimate is an outlier, rad
  double gain = 0.3;        ///< weight of an accepted normal in the running mean, (0, 1]
  int reset_after = 3;      ///< this many outliers in a row replace the estimate (>= 1)
};

/// Smoothing of the face normal over frames in a frame where the adaptor does not move (the
/// arm's base for a parked aircraft): a gated exponential mean on the unit sphere. The first
/// normal is taken as it is; later ones within gate_rad of the estimate move it by `gain`
/// (n <- normalise((1 - gain) n + gain n_new)); others are outliers, left out, until reset_after
/// of them in a row, when the latest replaces the estimate (the adaptor did move, or the first
/// one was the outlier).
class AdaptorNormalFilter {
 public:
  /// Throws std::invalid_argument for bad params.
  explicit AdaptorNormalFilter(const AdaptorNormalFilterParams& params = {});
  /// Takes one normal (finite, non-zero; normalised here); returns the estimate after it.
  Eigen::Vector3d update(const Eigen::Vector3d& normal);
  bool has_estimate() const { return has_estimate_; }            ///< a normal was taken
  const Eigen::Vector3d& estimate() const { return estimate_; }  ///< unit normal (valid if has_)
  int outliers() const { return outliers_; }  ///< outliers left out so far, in all

 private:
  AdaptorNormalFilterParams params_;
  Eigen::Vector3d estimate_ = Eigen::Vector3d::UnitZ();
  bool has_estimate_ = false;
  int run_ = 0;       // outliers in a row
  int outliers_ = 0;  // outliers in all
};

/// The orientation R_CA (rotation A -> C) turned by the smallest rotation that carries its +z
/// axis (the face normal) onto normal_C (unit): the roll about the face normal is kept. normal_C
/// must be finite and non-zero (it is normalised); R_CA is returned unchanged when the two are
/// already parallel, and turned about R_CA's x axis when they are opposite.
Eigen::Matrix3d adaptor_orientation_with_normal(const Eigen::Matrix3d& R_CA,
                                                const Eigen::Vector3d& normal_C);

}  // namespace vtr
