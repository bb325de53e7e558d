// `type: laser_range_finder` — a single-beam laser range finder used only by the tests: one
// range per frame along the mount's +x, with Gaussian noise. It exists to measure what adding a
// sensor costs with the typed parameters, typed outputs and render views of the core (issue 14):
// this file, its .cc, one registration line (tests/test_support.cc) and one CMake entry.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "engine/extensions.h"
#include "engine/sensor_outputs.h"

namespace vtr {

/// One reading of the range finder.
struct RangeReading {
  std::uint64_t sequence = 0;  ///< reading counter since sensor start
  double stamp_s = 0.0;        ///< simulation time, seconds
  bool valid = false;          ///< false: nothing within max_range_m
  double range_m = 0.0;        ///< measured range along the beam, metres (valid only)
  double true_range_m = 0.0;   ///< noise-free range, metres (valid only; simulator truth)
};

/// Output kind of a range reading.
template <>
struct OutputKind<RangeReading> {
  static constexpr const char* name = "range_reading";
};

/// Resolved parameters.
struct LaserRangeFinderParams {
  std::string mount_entity;                                 ///< body the sensor rides on
  Eigen::Vector3d mount_xyz_m = Eigen::Vector3d::Zero();    ///< mount position in the body, m
  Eigen::Vector3d mount_rpy_deg = Eigen::Vector3d::Zero();  ///< rpy 0 looks along body +x, deg
  double rate_hz = 10.0;                                    ///< readings per second, Hz
  double max_range_m = 100.0;                               ///< farther: no reading, metres
  double sigma_m = 0.0;                                     ///< Gaussian range noise, metres
};

/// Every key of the sensor item with unit, default, bounds and doc.
void visit_params(ParamVisitor& v, LaserRangeFinderParams& p);

/// Registers `type: laser_range_finder`.
void register_laser_range_finder(Extensions& extensions);

}  // namespace vtr
