// The air the airborne models fly through, published by the tanker as World port "air".
//
// Airborne scenarios use the tanker's trim frame as the world frame W: the tanker flies straight
// and level at constant velocity, so the frame that moves with it is inertial (Galilean
// invariance: the same physics), and in it the tanker stands still while the air streams past at
// -airspeed along the tanker's heading. Positions in truth.csv are then the formation's geometry,
// bodies stay near the origin (inside small world bounds) and their velocities in W are the
// relative velocities that the guidance and the contact physics work with.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <optional>

#include "models/atmosphere.h"
#include "models/dryden_turbulence.h"

namespace vtr {

/// Air properties and wind in the world (trim) frame W.
struct AirMass {
  AirProperties air;                                     ///< ISA at the tanker's altitude
  double airspeed_mps = 0.0;                             ///< the tanker's true airspeed, m/s
  Eigen::Matrix3d R_WT = Eigen::Matrix3d::Identity();    ///< flight axes (x along the flight path,
                                                         ///< y left, z up) in W
  Eigen::Vector3d gust_W_mps = Eigen::Vector3d::Zero();  ///< turbulence velocity now, m/s
  std::shared_ptr<DrydenGust> turbulence;  ///< null when environment.turbulence is "none"

  /// Air velocity in W, m/s: the free stream -airspeed * x_T plus the gust.
  Eigen::Vector3d wind_W_mps() const { return -airspeed_mps * R_WT.col(0) + gust_W_mps; }
};

}  // namespace vtr
