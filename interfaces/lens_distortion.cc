#include "interfaces/lens_distortion.h"

namespace vtr {

Eigen::Vector2d distort(const Eigen::Vector2d& u, const RadialDistortion& d) {
  const double r2 = u.squaredNorm();
  return u * (1.0 + d.k1 * r2 + d.k2 * r2 * r2);
}

Eigen::Vector2d undistort(const Eigen::Vector2d& distorted, const RadialDistortion& d) {
  Eigen::Vector2d u = distorted;
  for (int i = 0; i < 50; ++i) {
    const double r2 = u.squaredNorm();
    const Eigen::Vector2d next = distorted / (1.0 + d.k1 * r2 + d.k2 * r2 * r2);
    if ((next - u).squaredNorm() < 1e-30) return next;
    u = next;
  }
  return u;
}

}  // namespace vtr
