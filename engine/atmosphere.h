// The 1976 US / ICAO standard atmosphere (ISA) in the troposphere and lower stratosphere, and
// air viscosity from Sutherland's law: what the hose, drogue and turbulence models need.
#pragma once

namespace vtr {

/// Air properties at one geometric altitude.
struct AirProperties {
  double temperature_k = 288.15;               ///< static temperature, kelvin
  double pressure_pa = 101325.0;               ///< static pressure, pascal
  double density_kgpm3 = 1.225;                ///< density, kg/m^3
  double dynamic_viscosity_pas = 1.7894e-5;    ///< mu, Pa s (Sutherland)
  double kinematic_viscosity_m2ps = 1.461e-5;  ///< nu = mu / rho, m^2/s
};

/// ISA air at the geopotential `altitude_m` above mean sea level, 0 <= altitude_m <= 20000
/// (troposphere lapse -6.5 K/km to 11 km, isothermal 216.65 K above). Precondition: altitude within
/// that range.
AirProperties isa_air(double altitude_m);

}  // namespace vtr
