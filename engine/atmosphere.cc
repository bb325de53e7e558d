#include "engine/atmosphere.h"

#include <cassert>
#include <cmath>

namespace vtr {
namespace {

constexpr double kSeaLevelTemperatureK = 288.15;
constexpr double kSeaLevelPressurePa = 101325.0;
constexpr double kLapseRateKpm = 0.0065;
constexpr double kTropopauseM = 11000.0;
constexpr double kGasConstantJpkgK = 287.05287;
constexpr double kGravityMps2 = 9.80665;
constexpr double kSutherlandC1 = 1.458e-6;  // kg / (m s sqrt(K))
constexpr double kSutherlandS = 110.4;      // K

}  // namespace

AirProperties isa_air(double altitude_m) {
  assert(altitude_m >= 0.0 && altitude_m <= 20000.0);
  AirProperties air;
  const double exponent = kGravityMps2 / (kGasConstantJpkgK * kLapseRateKpm);
  if (altitude_m <= kTropopauseM) {
    air.temperature_k = kSeaLevelTemperatureK - kLapseRateKpm * altitude_m;
    air.pressure_pa =
        kSeaLevelPressurePa * std::pow(air.temperature_k / kSeaLevelTemperatureK, exponent);
  } else {
    const double t11 = kSeaLevelTemperatureK - kLapseRateKpm * kTropopauseM;
    const double p11 = kSeaLevelPressurePa * std::pow(t11 / kSeaLevelTemperatureK, exponent);
    air.temperature_k = t11;
    air.pressure_pa =
        p11 * std::exp(-kGravityMps2 * (altitude_m - kTropopauseM) / (kGasConstantJpkgK * t11));
  }
  air.density_kgpm3 = air.pressure_pa / (kGasConstantJpkgK * air.temperature_k);
  air.dynamic_viscosity_pas =
      kSutherlandC1 * std::pow(air.temperature_k, 1.5) / (air.temperature_k + kSutherlandS);
  air.kinematic_viscosity_m2ps = air.dynamic_viscosity_pas / air.density_kgpm3;
  return air;
}

}  // namespace vtr
