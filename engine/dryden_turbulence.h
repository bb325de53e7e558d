// Dryden continuous turbulence after MIL-F-8785C (para. 3.7): intensities and scale lengths from
// altitude and severity, and the forming filters H_u, H_v, H_w driven by white noise from the
// disturbance's own seeded stream. Components are along the flight path (u), to the right of it
// (v) and down (w), as in the specification; callers turn them into world vectors.
#pragma once

#include <Eigen/Core>
#include <string>

#include "engine/random_stream.h"

namespace vtr {

/// Turbulence severity; the medium/high-altitude intensities are the exceedance-probability
/// curves 1e-2 (light), 1e-3 (moderate) and 1e-5 (severe); W20 is 15, 30 and 45 kt.
enum class TurbulenceSeverity { kLight, kModerate, kSevere };

/// "light", "moderate" or "severe".
const char* turbulence_severity_name(TurbulenceSeverity severity);

/// RMS intensities and scale lengths of the three components.
struct DrydenScales {
  Eigen::Vector3d sigma_mps = Eigen::Vector3d::Zero();  ///< sigma_u, sigma_v, sigma_w, m/s
  Eigen::Vector3d length_m = Eigen::Vector3d::Ones();   ///< L_u, L_v, L_w, metres
};

/// Lowest altitude the MIL-F-8785C low-altitude scales are defined at (10 ft), metres.
inline constexpr double kDrydenMinAltitude_m = 3.0;  // 10 ft is 3.048 m; 3 m kept

/// MIL-F-8785C scales at `altitude_m` (above ground; >= 3 m, the low-altitude model's 10 ft
/// floor). Below 1000 ft the low-altitude model (L_w = h, L_u = L_v = h / (0.177 + 0.000823 h)^1.2,
/// sigma_w = 0.1 W20, sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4); above 2000 ft
/// L = 1750 ft and sigma from the exceedance table; linear in altitude between the two.
DrydenScales dryden_scales(double altitude_m, TurbulenceSeverity severity);

/// The three forming filters, discretised exactly (the discrete process has the continuous
/// filter's autocovariance at the sample times for any step), started in the stationary state.
class DrydenGust {
 public:
  /// scales: from dryden_scales; airspeed_mps: V (> 0), which sets the time constants L / V;
  /// step_s: the sample interval (> 0); seed and stream_name: the stream of white noise.
  DrydenGust(const DrydenScales& scales, double airspeed_mps, double step_s, std::uint64_t seed,
             const std::string& stream_name);

  /// Advances one step and returns the new gust (u, v, w), m/s.
  const Eigen::Vector3d& step();
  /// The current gust (u, v, w), m/s.
  const Eigen::Vector3d& gust_mps() const { return gust_; }

 private:
  // H_u: a first-order (Ornstein-Uhlenbeck) process.
  struct FirstOrder {
    double a = 0.0, noise = 0.0, x = 0.0;
  };
  // H_v, H_w: K (1 + sqrt(3) tau s) / (1 + tau s)^2 as two first-order stages x1 -> x2, output
  // sqrt(3) x1 + (1 - sqrt(3)) x2.
  struct SecondOrder {
    Eigen::Matrix2d phi = Eigen::Matrix2d::Zero();
    Eigen::Matrix2d noise = Eigen::Matrix2d::Zero();  // Cholesky factor of the step covariance
    Eigen::Vector2d x = Eigen::Vector2d::Zero();
    double output() const;
  };
  static SecondOrder make_second_order(double sigma, double tau, double h, RandomStream& rng);

  RandomStream rng_;
  FirstOrder u_;
  SecondOrder v_, w_;
  Eigen::Vector3d gust_ = Eigen::Vector3d::Zero();
};

}  // namespace vtr
