// The pressure refuelling adaptor the nozzle mates with (seed 001: the drone inserts its nozzle
// into a refuelling adaptor on the receiver's panel; the seed gives no dimensions): the one
// nominal geometry that the scene model draws, the truth records use and the flight code's
// detector and pose solver take as their model. Nominal approximations of an MS24484-5-class
// 2.5 in adaptor, not figures from the standard. Header-only, Eigen only.
//
// Adaptor frame A: origin at the centre of the mating face, +z out of the face (towards the
// approaching nozzle), +x towards lug 0, y = z x x (right-handed). Every length in metres, every
// angle in radians.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <vector>

namespace vtr {
namespace refuelling_adaptor {

constexpr double kPi = 3.14159265358979323846;  ///< pi (radians in a half turn)

// Face ring: the bright machined aluminium annulus of the mating face, plane z = 0.
constexpr double kFaceOuterRadius_m = 0.0445;  ///< face ring outer radius, m
constexpr double kBoreRadius_m = 0.0318;       ///< face ring inner (bore) radius, m
constexpr double kFaceZ_m = 0.0;               ///< plane of the mating face, m (frame A z)

// Poppet: the darker anodised disc recessed inside the bore.
constexpr double kPoppetRadius_m = 0.0300;  ///< poppet disc radius, m
constexpr double kPoppetZ_m = -0.010;       ///< poppet plane (recessed behind the face), m

// Body: the cylinder behind the face.
constexpr double kBodyRadius_m = 0.0445;   ///< body cylinder radius, m
constexpr double kBodyTopZ_m = 0.0;        ///< body from the face plane ..., m
constexpr double kBodyBottomZ_m = -0.060;  ///< ... down to the flange, m

// Three bayonet lugs (same aluminium as the face), set back behind the face.
constexpr int kLugCount = 3;                                 ///< number of bayonet lugs
constexpr double kLugAngleStep_rad = 2.0 * kPi / kLugCount;  ///< 120 deg between lugs, rad
constexpr double kLugInnerRadius_m = 0.0445;                 ///< lug block inner radius, m
constexpr double kLugOuterRadius_m = 0.0560;                 ///< lug block outer radius, m
constexpr double kLugWidth_rad = 30.0 * kPi / 180.0;         ///< lug angular width, rad (30 deg)
constexpr double kLugTopZ_m = -0.012;                        ///< lug top face (towards +z), m
constexpr double kLugBottomZ_m = -0.020;                     ///< lug bottom face, m
constexpr double kLugCentreRadius_m = 0.0503;                ///< lug centre radius (PnP), m
constexpr double kLugCentreZ_m = -0.016;                     ///< lug centre height (PnP), m

// Flange / base plate: grey disc that sits flush on the refuelling panel.
constexpr double kFlangeRadius_m = 0.075;     ///< flange radius, m
constexpr double kFlangeTopZ_m = -0.060;      ///< flange top face (meets the body), m
constexpr double kFlangeThickness_m = 0.006;  ///< flange thickness, m
constexpr double kFlangeBottomZ_m = -0.066;   ///< flange bottom (panel surface), m

/// Angle of lug `i` (0, 1, 2) about +z from +x, radians: i * 120 deg.
constexpr double lug_angle_rad(int i) {
  return i * kLugAngleStep_rad;
}

/// Centre of lug `i` (0..2) in frame A, metres: radius kLugCentreRadius_m at lug_angle_rad(i),
/// z = kLugCentreZ_m.
inline Eigen::Vector3d lug_centre_A_m(int i) {
  const double a = lug_angle_rad(i);
  return {kLugCentreRadius_m * std::cos(a), kLugCentreRadius_m * std::sin(a), kLugCentreZ_m};
}

/// Point of the face ring's outer edge on the direction of lug `i` (0..2) in frame A, metres:
/// radius kFaceOuterRadius_m at lug_angle_rad(i), z = kFaceZ_m.
inline Eigen::Vector3d face_edge_A_m(int i) {
  const double a = lug_angle_rad(i);
  return {kFaceOuterRadius_m * std::cos(a), kFaceOuterRadius_m * std::sin(a), kFaceZ_m};
}

/// Number of PnP object points (pnp_object_points_A_m).
constexpr int kPnpPointCount = 2 * kLugCount;

/// The PnP model points in frame A, metres, in this fixed order: the three lug centres
/// (lug_centre_A_m(0..2)), then the three face-ring outer-edge points on the lug directions
/// (face_edge_A_m(0..2)). Six points on two parallel planes (z = -0.016 and z = 0): not coplanar,
/// and no three collinear.
inline std::array<Eigen::Vector3d, kPnpPointCount> pnp_object_points_A_m() {
  return {lug_centre_A_m(0), lug_centre_A_m(1), lug_centre_A_m(2),
          face_edge_A_m(0),  face_edge_A_m(1),  face_edge_A_m(2)};
}

}  // namespace refuelling_adaptor
}  // namespace vtr
