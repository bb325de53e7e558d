// Seed 001 Sec. IV-B/IV-C: finding the refuelling adaptor in the colour image. The seed detects
// the adaptor with a trained network (YOLO) and hands its box to the depth stream; vtr's flight
// code offers (a) a classical detector with no training, and (b) an `oracle` box, the
// ground-truth box with configurable noise, so that the pose error can be studied apart from
// detection. Users who want a learned detector train it on vtr's dataset writers.
//
// The classical detector (adaptor geometry: interfaces/refuelling_adaptor.h):
//  1. grey (RGB -> grey) and a Gaussian blur;
//  2. cv::HoughCircles (HOUGH_GRADIENT_ALT) for circles whose radius fits the face ring's outer
//     edge (0.0445 m) seen at a distance in [min_distance_m, max_distance_m] with focal length
//     fx: r in [fx R / d_max, fx R / d_min] pixels, widened by the bore/poppet ratios because
//     the strongest concentric circle can be the bore edge;
//  3. each candidate, read as the face edge, the bore edge, the poppet edge or the flange edge,
//     its radius searched within +-15 % for the best score, is checked by an appearance test: the
//     normalised cross-correlation (cv::matchTemplate, TM_CCOEFF_NORMED, masked to the face disc
//     less the poppet-bore gap) of the grey patch against a synthetic template of the ring and
//     the darker poppet (bright annulus from the bore radius to the outer radius, poppet disc at
//     poppet_level) drawn at the candidate's radius (a first gate 0.2 below min_template_score,
//     for tilted faces that a circle fits poorly);
//  4. the face ellipse (rendered faces: the face ring is only modestly brighter than the flange,
//     and a tilted face's bright body wall hides part of its outer edge): the dark inner disc's
//     ellipse from radial edge profiles, the outer edge's radial points fitted as a circle in
//     that ellipse's normalised coordinates (the face's shape), then the inliers fitted freely
//     (cv::fitEllipse); see fit_face_ellipse in the .cc;
//  5. the lug test: the grey profile on the image of the lug-centre circle (radius 0.0503 m,
//     0.016 m behind the face: the face ellipse scaled by radius and depth, on the ellipse's
//     parametrisation) is correlated with the ideal three-lug pattern (30 deg bright sectors
//     120 deg apart); the best phase gives the lugs; the ellipse is refitted without the lug
//     sectors, and both tests are repeated on the final ellipse (template drawn as ellipses);
//  6. the PnP features (AdaptorDetectorParams::ellipse_features) and the box (the flange rim's
//     ellipse), and the highest-scoring candidate is returned.
// Assumptions: the face is seen from its front (+z of frame A towards the camera); the ring is
// brighter than the poppet and than the flange around it, the lugs brighter than what lies behind
// them; no lens distortion (undistort the image first). Reach measured on the rendered
// ground_refuel_adaptor scene (D435 colour, fx 466 px): 0.2-2 m face-on; tilted faces up to 15
// deg found (the fitted ellipse is then biased by the body wall: PnP errors of 10-20 deg), not
// at 30 deg. On synthetic drawings tilted faces up to 20 deg are found with their ellipse.
#pragma once

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <random>
#include <vector>

namespace vtr {

/// Parameters of the classical adaptor detector.
struct AdaptorDetectorParams {
  double min_distance_m = 0.3;      ///< nearest face distance searched, m (> 0)
  double max_distance_m = 3.0;      ///< furthest face distance searched, m (> min_distance_m)
  double blur_sigma_px = 1.0;       ///< Gaussian blur sigma before Hough, pixels (>= 0; 0: none)
  double hough_dp = 1.5;            ///< HoughCircles accumulator resolution ratio (>= 1)
  double hough_canny_high = 150.0;  ///< HoughCircles param1: Canny high threshold, grey levels
  double hough_perfectness = 0.8;   ///< HoughCircles param2 (ALT): circle perfectness in (0, 1]
  double min_template_score = 0.6;  ///< least template NCC to accept a candidate, in [-1, 1]
  double min_lug_score = 0.5;       ///< least lug-profile correlation to accept, in [-1, 1]
  double poppet_level = 0.35;  ///< poppet grey level in the template, ring = 1, gap = 0, [0, 1]
  int max_candidates = 12;     ///< Hough circles examined at most (> 0)
  /// PnP feature model: false (default) projects the lug centres and face-edge points under the
  /// fronto-parallel model (exact face-on, biased towards face-on when tilted: the better of the
  /// two on the rendered scene, whose fitted ellipses are too noisy in shape); true takes them
  /// from the fitted face ellipse's parametrisation (weak perspective; the lug circle's image
  /// centre moved along the minor axis for its 16 mm set-back, the side chosen by the lug
  /// profile): tilt-aware, the tilt resting on the ellipse's axis ratio (ill-conditioned near
  /// face-on).
  bool ellipse_features = false;
};

/// One detected adaptor face in pixel coordinates (u right, v down; OpenCV pixel centres at
/// integers, as K).
struct AdaptorDetection {
  /// Box x, y, width, height of the whole adaptor outline, px: the bounding box of the flange
  /// rim's ellipse (radius 0.075 m at z = -0.063 m), approximated as the face ellipse scaled
  /// about its centre by circle ratio and depth (weak perspective; the rim's centre offset along
  /// the tilted normal, 63 mm x sin(tilt), is not modelled).
  cv::Rect2d box_px;
  cv::Point2d centre_px;        ///< face ring centre, px (the face ellipse's centre)
  double radius_px = 0.0;       ///< face ring outer radius, px (mean of the ellipse semi-axes)
  cv::RotatedRect ellipse_px;   ///< the fitted face-edge ellipse (full axes), px
  double template_score = 0.0;  ///< template NCC of the accepted reading, [-1, 1]
  double lug_score = 0.0;       ///< lug-profile correlation, [-1, 1]
  double score = 0.0;           ///< min(template_score, lug_score), [-1, 1]
  /// Angles of the three lugs, radians: on the face ellipse's parametrisation, plus the
  /// ellipse's angle, so that for a face-on view they are the image angles atan2(v - v_c, u -
  /// u_c) (clockwise on screen as the image v axis points down); lug_angles_rad[k] =
  /// lug_angles_rad[0] + k 2 pi / 3 with
  /// lug_angles_rad[0] in [0, 2 pi / 3). Which physical lug is which is not observable (120 deg
  /// symmetry).
  std::array<double, 3> lug_angles_rad{};
  std::array<cv::Point2d, 3> lug_centres_px{};  ///< projected lug centres at those angles, px
  std::array<cv::Point2d, 3> face_edge_px{};    ///< face-edge points at those angles, px
};

/// One raw Hough circle (before the appearance and lug tests).
struct AdaptorCircleCandidate {
  cv::Point2d centre_px;   ///< circle centre, px
  double radius_px = 0.0;  ///< circle radius, px
};

/// Grey CV_8UC1 image of an 8-bit RGB (CV_8UC3, RGB order) or grey (CV_8UC1) image. Throws
/// std::invalid_argument otherwise.
cv::Mat adaptor_grey_image(const cv::Mat& image);

/// Steps 1-2 only: the Hough circles of `image` (RGB or grey 8-bit) in the radius range that
/// `params` and the focal length fx (K(0, 0), px) give, at most params.max_candidates, in
/// HoughCircles' order (strongest first). Throws std::invalid_argument on bad params or image.
std::vector<AdaptorCircleCandidate> adaptor_hough_candidates(const cv::Mat& image,
                                                             const Eigen::Matrix3d& K,
                                                             const AdaptorDetectorParams& params);

/// Step 3: the masked NCC (TM_CCOEFF_NORMED) of the grey image's patch around centre_px against
/// the ring-bore-poppet template drawn with face outer radius radius_px (pixels) and the given
/// poppet level. -1 when the face disc leaves the image or the patch is uniform.
double adaptor_template_score(const cv::Mat& grey, const cv::Point2d& centre_px, double radius_px,
                              double poppet_level);

/// adaptor_template_score for a tilted face: the template's ring, bore and poppet drawn as
/// ellipses concentric with face_ellipse_px (OpenCV RotatedRect, full axes, px; each >= 4 px),
/// scaled by their radii (the weak-perspective image of the concentric circles), and the mask its
/// face ellipse. -1 when it leaves the image or the patch is uniform.
double adaptor_template_score_ellipse(const cv::Mat& grey, const cv::RotatedRect& face_ellipse_px,
                                      double poppet_level);

/// The whole detector on an 8-bit RGB or grey image with intrinsics K (pixels; fx = K(0, 0)):
/// the best candidate that passes both tests, or none. Throws std::invalid_argument on bad
/// params or image.
std::optional<AdaptorDetection> detect_adaptor(const cv::Mat& image, const Eigen::Matrix3d& K,
                                               const AdaptorDetectorParams& params = {});

/// Noise of the oracle box: each of the four edges (x_min, y_min, x_max, y_max) moves by an
/// independent zero-mean Gaussian sample.
struct OracleBoxNoise {
  double corner_sigma_px = 0.0;  ///< standard deviation of each edge's shift, px (>= 0)
};

/// The `oracle` detector: the ground-truth box truth_px (x, y, width, height, px; width and
/// height >= 0) with each edge shifted by N(0, corner_sigma_px^2), drawn from `gen` by
/// Box-Muller on the top 53 bits of its draws (no std:: distribution, whose algorithm the
/// standard leaves to the library, so a seed gives the same box everywhere). Edges that cross
/// are swapped. Exactly 4 draws of gen (two Box-Muller pairs) per call, also for sigma 0. Throws
/// std::invalid_argument for a negative or non-finite sigma or a bad box.
cv::Rect2d oracle_adaptor_box(const cv::Rect2d& truth_px, const OracleBoxNoise& noise,
                              std::mt19937_64& gen);

}  // namespace vtr
