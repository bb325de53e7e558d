// Circle fits on synthetic arcs against the known circle and a brute-force geometric reference.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "perception/circle_fit.h"

namespace vtr {
namespace {

const Eigen::Vector2d kCentre(64.3, 61.7);
constexpr double kRadius = 20.0;

// n points on an arc from 0 to `span_rad` with Gaussian radial noise (fixed seed).
std::vector<WeightedPoint> arc(double span_rad, int n, double sigma, std::uint32_t seed = 7) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<WeightedPoint> pts;
  for (int i = 0; i < n; ++i) {
    const double a = span_rad * i / n + 0.3;
    const double r = kRadius + (sigma > 0 ? noise(gen) : 0.0);
    pts.push_back({kCentre.x() + r * std::cos(a), kCentre.y() + r * std::sin(a), 1.0});
  }
  return pts;
}

// Brute-force geometric fit: for a centre c the best radius is the weighted mean distance; scan
// c on successively finer grids around the centroid.
Eigen::Vector2d brute_force_geometric_centre(const std::vector<WeightedPoint>& pts,
                                             Eigen::Vector2d guess) {
  auto cost = [&](const Eigen::Vector2d& c) {
    double sw = 0, sd = 0;
    for (const auto& p : pts) {
      sd += p.w * std::hypot(p.x - c.x(), p.y - c.y());
      sw += p.w;
    }
    const double r = sd / sw;
    double s = 0;
    for (const auto& p : pts) s += p.w * std::pow(std::hypot(p.x - c.x(), p.y - c.y()) - r, 2);
    return s;
  };
  double step = 4.0;
  for (int level = 0; level < 12; ++level, step /= 4) {
    Eigen::Vector2d best = guess;
    double best_cost = cost(guess);
    for (int i = -8; i <= 8; ++i) {
      for (int j = -8; j <= 8; ++j) {
        const Eigen::Vector2d c = guess + step * Eigen::Vector2d(i, j);
        const double k = cost(c);
        if (k < best_cost) {
          best_cost = k;
          best = c;
        }
      }
    }
    guess = best;
  }
  return guess;
}

TEST(CircleFit, EveryMethodIsExactOnNoiseFreeArcs) {
  for (double span : {2 * M_PI, M_PI, M_PI / 2}) {
    const auto pts = arc(span, 60, 0.0);
    for (const CircleFitMethod m : all_circle_fit_methods()) {
      const CircleFit f = fit_circle(pts, m);
      ASSERT_TRUE(f.ok) << circle_fit_method_name(m);
      EXPECT_LT((f.centre - kCentre).norm(), 1e-7) << circle_fit_method_name(m) << " span " << span;
      EXPECT_NEAR(f.radius, kRadius, 1e-7) << circle_fit_method_name(m);
    }
  }
}

TEST(CircleFit, NoisyArcsRecoverTheCentre) {
  // 0.3 px radial noise, 200 points. Bounds: full and half circles well under a pixel; the
  // quarter arc is ill-conditioned (error grows roughly as sigma / (n^0.5 span^2)).
  const struct { double span, bound; } cases[] = {{2 * M_PI, 0.1}, {M_PI, 0.3}, {M_PI / 2, 2.0}};
  for (const auto& c : cases) {
    const auto pts = arc(c.span, 200, 0.3);
    for (const CircleFitMethod m :
         {CircleFitMethod::kPrattNewton, CircleFitMethod::kPrattSvd, CircleFitMethod::kTaubinNewton,
          CircleFitMethod::kTaubinSvd, CircleFitMethod::kHyperSvd,
          CircleFitMethod::kLevenbergMarquardt}) {
      const CircleFit f = fit_circle(pts, m);
      ASSERT_TRUE(f.ok);
      EXPECT_LT((f.centre - kCentre).norm(), c.bound)
          << circle_fit_method_name(m) << " span " << c.span;
    }
  }
}

TEST(CircleFit, KasaIsBiasedTowardsSmallCirclesOnShortArcsTaubinIsNot) {
  // Published property (Chernov, seed 000 ref. [58]): on short noisy arcs Kasa shrinks the
  // circle; Taubin and Pratt do not.
  double kasa_radius = 0, taubin_radius = 0;
  const int trials = 20;
  for (int t = 0; t < trials; ++t) {
    const auto pts = arc(M_PI / 2, 100, 1.0, 100 + t);
    kasa_radius += fit_circle(pts, CircleFitMethod::kKasa).radius / trials;
    taubin_radius += fit_circle(pts, CircleFitMethod::kTaubinNewton).radius / trials;
  }
  EXPECT_LT(kasa_radius, kRadius - 1.0);
  EXPECT_NEAR(taubin_radius, kRadius, 1.0);
}

TEST(CircleFit, LevenbergMarquardtMatchesBruteForceGeometricMinimum) {
  auto pts = arc(M_PI, 80, 0.5, 3);
  for (std::size_t i = 0; i < pts.size(); ++i) pts[i].w = 0.5 + (i % 5) * 0.25;  // uneven weights
  const CircleFit lm = fit_circle(pts, CircleFitMethod::kLevenbergMarquardt);
  const Eigen::Vector2d reference = brute_force_geometric_centre(pts, Eigen::Vector2d(60, 60));
  EXPECT_LT((lm.centre - reference).norm(), 1e-4);
}

TEST(CircleFit, NewtonAndSvdFormsOfTheSameFitAgree) {
  const auto pts = arc(M_PI * 1.3, 150, 0.4, 11);
  const CircleFit tn = fit_circle(pts, CircleFitMethod::kTaubinNewton);
  const CircleFit ts = fit_circle(pts, CircleFitMethod::kTaubinSvd);
  const CircleFit pn = fit_circle(pts, CircleFitMethod::kPrattNewton);
  const CircleFit ps = fit_circle(pts, CircleFitMethod::kPrattSvd);
  EXPECT_LT((tn.centre - ts.centre).norm(), 1e-8);
  EXPECT_NEAR(tn.radius, ts.radius, 1e-8);
  EXPECT_LT((pn.centre - ps.centre).norm(), 1e-8);
  EXPECT_NEAR(pn.radius, ps.radius, 1e-8);
}

TEST(CircleFit, WeightsDecideBetweenTwoCircles) {
  auto pts = arc(2 * M_PI, 100, 0.0);
  for (int i = 0; i < 100; ++i) {  // a second, far circle with tiny weight
    const double a = 2 * M_PI * i / 100;
    pts.push_back({10 + 5 * std::cos(a), 10 + 5 * std::sin(a), 1e-9});
  }
  const CircleFit f = fit_circle(pts, CircleFitMethod::kTaubinNewton);
  EXPECT_LT((f.centre - kCentre).norm(), 1e-4);
}

TEST(CircleFit, TooFewOrCollinearPointsAreNotACircle) {
  EXPECT_FALSE(fit_circle({{0, 0, 1}, {1, 1, 1}}, CircleFitMethod::kTaubinNewton).ok);
  const std::vector<WeightedPoint> line = {{0, 0, 1}, {1, 1, 1}, {2, 2, 1}, {3, 3, 1}};
  for (const CircleFitMethod m : all_circle_fit_methods()) {
    const CircleFit f = fit_circle(line, m);
    EXPECT_TRUE(!f.ok || f.radius > 1e6)
        << circle_fit_method_name(m) << " r=" << f.radius << " c=" << f.centre.transpose();
  }
}

}  // namespace
}  // namespace vtr
