// The unit constants and angle conversions every folder shares (header-only, no dependencies):
// one kPi, one inch, one foot, one knot. (Degree conversions at the YAML boundary are
// engine/rotation.h deg_to_rad / rad_to_deg.)
#pragma once

namespace vtr {

inline constexpr double kPi = 3.141592653589793;  ///< pi (the double nearest to it, as M_PI)
inline constexpr double kInch = 0.0254;           ///< one inch, metres (exact)
inline constexpr double kFoot = 0.3048;           ///< one foot, metres (exact)
inline constexpr double kKnot = 0.514444;         ///< one knot, m/s (1852 m / 3600 s, rounded)

}  // namespace vtr
