// Aerodynamic loads of the refuelling hose and drogue: the lumped link model of the RflySimAAR
// hose-drogue (Beihang, Ch. 10), as specified in issue 6. Every link is a cylinder of radius r and
// length l with axis n; v is its air-relative velocity (link velocity minus wind).
#pragma once

#include <Eigen/Core>
#include <optional>

namespace vtr {

/// Cross-flow drag coefficient of a circular cylinder at Re_d = 2 r |v| / nu:
/// 10 Re^-0.801 (Re <= 1), 10 Re^-0.4083 (<= 180), 1.2 (<= 4e5), 0.002128 Re^0.3522 (<= 4e6),
/// 0.45 above. Precondition: reynolds > 0.
double hose_normal_drag_coefficient(double reynolds);

/// Skin-friction coefficient at Re_f = pi r |v| / (nu sin(alpha)): 4.6409 Re^-0.6667 for
/// Re <= 1e4, else 0.0464 Re^-0.1667. Precondition: reynolds > 0.
double hose_skin_friction_coefficient(double reynolds);

/// One hose link's geometry and air.
struct HoseLinkAero {
  double radius_m = 0.0336;                   ///< outer radius r, metres
  double length_m = 1.0;                      ///< link length l, metres
  double air_density_kgpm3 = 1.225;           ///< rho, kg/m^3
  double kinematic_viscosity_m2ps = 1.46e-5;  ///< nu, m^2/s
  std::optional<double> fixed_normal_cd;      ///< when set, C_d instead of the Reynolds law
};

/// Aerodynamic force on one link, newtons, world frame: normal drag -rho r l C_d |v_n| v_n plus
/// tangential skin friction -rho pi r l C_f |v.n| (v.n) n. v_air_mps: the link's air-relative
/// velocity; axis: unit vector along the link. Zero for |v| = 0.
Eigen::Vector3d hose_link_aero_force(const HoseLinkAero& link, const Eigen::Vector3d& v_air_mps,
                                     const Eigen::Vector3d& axis);

/// Drogue drag, newtons: -1/2 rho |v| v (pi D^2 / 4) C_d with v the air-relative velocity (m/s),
/// diameter_m the canopy diameter D and cd the drogue drag coefficient.
Eigen::Vector3d drogue_drag_force(double air_density_kgpm3, double diameter_m, double cd,
                                  const Eigen::Vector3d& v_air_mps);

}  // namespace vtr
