#include "perception/equivalence_ratio.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace vtr {
namespace {

void require(bool ok, const char* what) {
  if (!ok)
    throw std::invalid_argument(std::string("equivalence ratio (seed 003 Eq. 1-7): ") + what);
}

void check_fov(double fov_rad) {
  require(fov_rad > 0.0 && fov_rad < std::numbers::pi, "fov_rad must be in (0, pi)");
}

}  // namespace

double fov_width_m(double distance_m, double fov_rad) {
  require(distance_m > 0.0, "distance_m must be > 0");
  check_fov(fov_rad);
  return 2.0 * distance_m * std::tan(fov_rad / 2.0);  // Eq. 1
}

double equivalence_ratio(double wingspan_m, double distance_m, double fov_rad) {
  require(wingspan_m >= 0.0, "wingspan_m must be >= 0");
  return wingspan_m / fov_width_m(distance_m, fov_rad);  // Eq. 2-3
}

double equivalence_ratio(double wingspan_m, double distance_m) {
  require(wingspan_m >= 0.0, "wingspan_m must be >= 0");
  require(distance_m > 0.0, "distance_m must be > 0");
  return wingspan_m / (2.0 * distance_m);  // Eq. 4
}

double equivalent_distance_m(double wingspan_m, double ratio) {
  require(wingspan_m >= 0.0, "wingspan_m must be >= 0");
  require(ratio > 0.0, "ratio must be > 0");
  return wingspan_m / (2.0 * ratio);  // Eq. 6
}

double equivalent_distance_m(double wingspan_m, double ratio, double fov_rad) {
  require(wingspan_m >= 0.0, "wingspan_m must be >= 0");
  require(ratio > 0.0, "ratio must be > 0");
  check_fov(fov_rad);
  return wingspan_m / (2.0 * ratio * std::tan(fov_rad / 2.0));  // Eq. 3 solved for d
}

}  // namespace vtr
