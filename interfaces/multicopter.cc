#include "interfaces/multicopter.h"

#include <cassert>
#include <cmath>

#include "interfaces/units.h"

namespace vtr {

std::vector<RotorGeometry> multicopter_rotors(const MulticopterAirframe& airframe) {
  const int n = airframe.rotors;
  assert(n == 4 || n == 6 || n == 8);
  const double spacing = 2.0 * kPi / n;
  const double first = airframe.layout == MulticopterLayout::kPlus ? 0.0 : 0.5 * spacing;
  std::vector<RotorGeometry> rotors(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double azimuth = first + i * spacing;
    RotorGeometry& r = rotors[static_cast<std::size_t>(i)];
    r.p_BR_m = Eigen::Vector3d(airframe.arm_length_m * std::cos(azimuth),
                               airframe.arm_length_m * std::sin(azimuth), 0.0);
    r.spin = i % 2 == 0 ? 1 : -1;
  }
  return rotors;
}

}  // namespace vtr
