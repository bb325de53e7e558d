// Seed 001 Sec. V-B: the scores of the refuelling-adaptor pose estimate (PosEst) against the
// truth, and the Intersection over Union of a detected box with its ground-truth box.
//
// Both positions are the adaptor in the camera frame C, metres. Seed 001 takes them from the
// RealSense SDK's rs2_deproject_pixel_to_point, whose frame is the camera optical frame (vtr's
// convention too): x right, y down, z forward along the optical axis (the depth). So Eq. 29's
// "lateral" components are x and y, the offsets across the image plane, and LE ignores the error
// along the line of sight that ADE measures.
#pragma once

#include <Eigen/Core>

namespace vtr {

/// Eq. 28, the absolute distance error, metres: | |p_CA_estimate| - |p_CA_true| |, the
/// difference of the two ranges from the camera (positions of the adaptor A in the camera
/// optical frame C, metres). A NaN component gives NaN.
double absolute_distance_error_m(const Eigen::Vector3d& p_CA_estimate_m,
                                 const Eigen::Vector3d& p_CA_true_m);

/// Eq. 29, the lateral error, metres: | sqrt(x^2 + y^2) - sqrt(x0^2 + y0^2) | with x, y the
/// camera optical frame's right and down components of the estimate and x0, y0 of the truth
/// (z, the depth, is not used). A NaN x or y gives NaN.
double lateral_error_m(const Eigen::Vector3d& p_CA_estimate_m, const Eigen::Vector3d& p_CA_true_m);

/// An axis-aligned box in continuous pixel coordinates (pixels; x right, y down): it covers
/// [x_min, x_max] x [y_min, y_max] and its area is (x_max - x_min) (y_max - y_min), with no
/// "+1" for inclusive integer corners.
struct PixelBox {
  double x_min = 0.0;  ///< left edge, px
  double y_min = 0.0;  ///< top edge, px
  double x_max = 0.0;  ///< right edge, px (>= x_min)
  double y_max = 0.0;  ///< bottom edge, px (>= y_min)
};

/// Sec. V-B's Intersection over Union of two boxes: area(a and b) / area(a or b), in [0, 1];
/// symmetric. 0 when the boxes are disjoint or only touch, or when either has zero area. Throws
/// std::invalid_argument for a box with a non-finite coordinate or x_max < x_min or y_max < y_min.
double intersection_over_union(const PixelBox& a, const PixelBox& b);

}  // namespace vtr
