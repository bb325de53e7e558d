// Circle fits to weighted 2-D points, the family compared in seed 000 Sec. 2.4 / Fig. 7-8
// (after Chernov's formulations, seed 000 refs. [58, 65-69]). All minimise a weighted criterion
// over points (x_i, y_i) with weights w_i > 0; seed 000 Sec. 3.4 uses w_i = 1 / range_i.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace vtr {

/// A 2-D point with a weight (pixels; weight dimensionless, > 0).
struct WeightedPoint {
  double x = 0.0;  ///< e.g. pixel column + 0.5
  double y = 0.0;  ///< e.g. pixel row + 0.5
  double w = 1.0;  ///< weight
};

/// Which fit.
enum class CircleFitMethod {
  kKasa,                ///< algebraic, minimises sum w (x^2 + y^2 + D x + E y + F)^2
  kPrattNewton,         ///< Pratt's algebraic fit, Newton on its characteristic polynomial
  kPrattSvd,            ///< Pratt's fit via SVD (numerically robust variant)
  kTaubinNewton,        ///< Taubin's algebraic fit, Newton (the one seed 000 flies, Sec. 3.4)
  kTaubinSvd,           ///< Taubin's fit via SVD (the cross-hair of seed 000 Fig. 7)
  kHyperSvd,            ///< Al-Sharadqah & Chernov's "hyper" fit (no essential bias)
  kLevenbergMarquardt,  ///< geometric: minimises sum w (|p - c| - r)^2, started from Kasa
  kKarimaki,  ///< Karimaki's non-iterative fit about the coordinate origin, without correction
};

/// All methods, in the order above.
std::vector<CircleFitMethod> all_circle_fit_methods();
/// Short name ("kasa", "pratt_newton", ..., "levenberg_marquardt").
std::string circle_fit_method_name(CircleFitMethod method);

/// Result of a fit.
struct CircleFit {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< same units as the points
  double radius = 0.0;                               ///< same units as the points
  bool ok = false;  ///< false for fewer than 3 points, collinear points or divergence
};

/// Fits a circle with the chosen method.
CircleFit fit_circle(const std::vector<WeightedPoint>& points, CircleFitMethod method);

/// Weighted RMS of the geometric residuals |p - c| - r (quality of a fit).
double circle_rms_residual(const std::vector<WeightedPoint>& points, const CircleFit& fit);

}  // namespace vtr
