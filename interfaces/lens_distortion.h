// Radial (Brown) lens distortion in normalised image coordinates: x_d = x_u (1 + k1 r^2 + k2 r^4),
// r = |x_u|. Barrel distortion (seed 000 Sec. 2.4 notes it on the receiver lens) has k1 < 0.
#pragma once

#include <Eigen/Core>

namespace vtr {

/// Radial distortion coefficients (dimensionless).
struct RadialDistortion {
  double k1 = 0.0;  ///< coefficient of r^2
  double k2 = 0.0;  ///< coefficient of r^4
  bool is_zero() const { return k1 == 0.0 && k2 == 0.0; }
};

/// Distorts an ideal (pinhole) normalised point.
Eigen::Vector2d distort(const Eigen::Vector2d& undistorted, const RadialDistortion& d);

/// Inverse of distort() by fixed-point iteration (converges for the moderate distortion of real
/// lenses: |k1| r^2 + |k2| r^4 well below 1). Returns the undistorted normalised point.
Eigen::Vector2d undistort(const Eigen::Vector2d& distorted, const RadialDistortion& d);

}  // namespace vtr
