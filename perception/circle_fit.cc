#include "perception/circle_fit.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>
#include <unsupported/Eigen/NonLinearOptimization>

namespace vtr {
namespace {

// Points shifted to their weighted centroid, with the centroid and sqrt-weights.
struct Centred {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  Eigen::VectorXd x, y, z, sw;  // x, y, z = x^2 + y^2 about the centroid; sw = sqrt(w)
  double total_weight = 0.0;
};

Centred centre_points(const std::vector<WeightedPoint>& points) {
  Centred c;
  const auto n = static_cast<Eigen::Index>(points.size());
  for (const auto& p : points) {
    c.centroid += p.w * Eigen::Vector2d(p.x, p.y);
    c.total_weight += p.w;
  }
  c.centroid /= c.total_weight;
  c.x.resize(n);
  c.y.resize(n);
  c.z.resize(n);
  c.sw.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& p = points[static_cast<std::size_t>(i)];
    c.x[i] = p.x - c.centroid.x();
    c.y[i] = p.y - c.centroid.y();
    c.z[i] = c.x[i] * c.x[i] + c.y[i] * c.y[i];
    c.sw[i] = std::sqrt(p.w);
  }
  return c;
}

// Weighted moments about the centroid.
struct Moments {
  double xx = 0, yy = 0, xy = 0, xz = 0, yz = 0, zz = 0;
};

Moments moments(const Centred& c) {
  Moments m;
  for (Eigen::Index i = 0; i < c.x.size(); ++i) {
    const double w = c.sw[i] * c.sw[i];
    m.xx += w * c.x[i] * c.x[i];
    m.yy += w * c.y[i] * c.y[i];
    m.xy += w * c.x[i] * c.y[i];
    m.xz += w * c.x[i] * c.z[i];
    m.yz += w * c.y[i] * c.z[i];
    m.zz += w * c.z[i] * c.z[i];
  }
  const double W = c.total_weight;
  m.xx /= W;
  m.yy /= W;
  m.xy /= W;
  m.xz /= W;
  m.yz /= W;
  m.zz /= W;
  return m;
}

// Circle from the algebraic parameters A (z) + B x + C y + D = 0 about the centroid.
CircleFit from_algebraic(const Eigen::Vector4d& a, const Eigen::Vector2d& centroid) {
  CircleFit f;
  if (std::abs(a[0]) < 1e-300) return f;
  f.centre = Eigen::Vector2d(-a[1] / a[0] / 2, -a[2] / a[0] / 2) + centroid;
  const double disc = a[1] * a[1] + a[2] * a[2] - 4 * a[0] * a[3];
  if (disc < 0) return f;
  f.radius = std::sqrt(disc) / std::abs(a[0]) / 2;
  f.ok = std::isfinite(f.radius) && f.centre.allFinite();
  return f;
}

CircleFit kasa(const Centred& c) {
  // Weighted linear least squares of z = -(B x + C y + D) with A = 1.
  const Eigen::Index n = c.x.size();
  Eigen::MatrixXd M(n, 3);
  Eigen::VectorXd rhs(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    M.row(i) << c.sw[i] * c.x[i], c.sw[i] * c.y[i], c.sw[i];
    rhs[i] = -c.sw[i] * c.z[i];
  }
  const Eigen::Vector3d p = M.colPivHouseholderQr().solve(rhs);
  return from_algebraic(Eigen::Vector4d(1.0, p[0], p[1], p[2]), c.centroid);
}

// Newton iteration on a characteristic polynomial from x = 0 (Chernov): stops when |P| stops
// decreasing. Returns the root.
template <class Poly, class Derivative>
double newton_root(Poly poly, Derivative derivative) {
  double x = 0.0, y = poly(0.0);
  for (int iter = 0; iter < 99; ++iter) {
    const double dy = derivative(x);
    const double x_new = x - y / dy;
    if (x_new == x || !std::isfinite(x_new)) break;
    const double y_new = poly(x_new);
    if (std::abs(y_new) >= std::abs(y)) break;
    x = x_new;
    y = y_new;
  }
  return x;
}

CircleFit from_newton(const Moments& m, double x, double radius_extra,
                      const Eigen::Vector2d& centroid) {
  CircleFit f;
  const double mz = m.xx + m.yy;
  const double cov_xy = m.xx * m.yy - m.xy * m.xy;
  const double det = x * x - x * mz + cov_xy;
  if (std::abs(det) < 1e-300) return f;
  const Eigen::Vector2d centre((m.xz * (m.yy - x) - m.yz * m.xy) / det / 2,
                               (m.yz * (m.xx - x) - m.xz * m.xy) / det / 2);
  f.centre = centre + centroid;
  f.radius = std::sqrt(centre.squaredNorm() + mz + radius_extra);
  f.ok = std::isfinite(f.radius) && f.centre.allFinite();
  return f;
}

CircleFit taubin_newton(const Centred& c) {
  const Moments m = moments(c);
  const double mz = m.xx + m.yy, cov_xy = m.xx * m.yy - m.xy * m.xy, var_z = m.zz - mz * mz;
  const double a3 = 4 * mz, a2 = -3 * mz * mz - m.zz;
  const double a1 = var_z * mz + 4 * cov_xy * mz - m.xz * m.xz - m.yz * m.yz;
  const double a0 =
      m.xz * (m.xz * m.yy - m.yz * m.xy) + m.yz * (m.yz * m.xx - m.xz * m.xy) - var_z * cov_xy;
  const double x = newton_root([&](double t) { return a0 + t * (a1 + t * (a2 + t * a3)); },
                               [&](double t) { return a1 + t * (2 * a2 + 3 * a3 * t); });
  return from_newton(m, x, 0.0, c.centroid);
}

CircleFit pratt_newton(const Centred& c) {
  const Moments m = moments(c);
  const double mz = m.xx + m.yy, cov_xy = m.xx * m.yy - m.xy * m.xy;
  const double a2 = 4 * cov_xy - 3 * mz * mz - m.zz;
  const double a1 = m.zz * mz + 4 * cov_xy * mz - m.xz * m.xz - m.yz * m.yz - mz * mz * mz;
  const double a0 = m.xz * m.xz * m.yy + m.yz * m.yz * m.xx - m.zz * cov_xy -
                    2 * m.xz * m.yz * m.xy + mz * mz * cov_xy;
  const double x = newton_root([&](double t) { return a0 + t * (a1 + t * (a2 + 4 * t * t)); },
                               [&](double t) { return a1 + t * (2 * a2 + 16 * t * t); });
  return from_newton(m, x, 2 * x, c.centroid);
}

// Rows sqrt(w) [z x y 1] about the centroid.
Eigen::MatrixXd zxy1(const Centred& c) {
  Eigen::MatrixXd M(c.x.size(), 4);
  for (Eigen::Index i = 0; i < c.x.size(); ++i)
    M.row(i) << c.sw[i] * c.z[i], c.sw[i] * c.x[i], c.sw[i] * c.y[i], c.sw[i];
  return M;
}

// Generalised eigenproblem via the SVD (Chernov's PrattSVD / HyperSVD): the eigenvector of
// Y N^-1 Y with the smallest positive eigenvalue, mapped back through Y^-1.
CircleFit constrained_svd(const Centred& c, const Eigen::Matrix4d& n_inverse) {
  const Eigen::MatrixXd M = zxy1(c);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeThinV);
  const Eigen::Vector4d s = svd.singularValues();
  const Eigen::Matrix4d V = svd.matrixV();
  if (s[3] / s[0] < 1e-12) return from_algebraic(V.col(3), c.centroid);  // exact fit
  const Eigen::Matrix4d Y = V * s.asDiagonal() * V.transpose();
  const Eigen::Matrix4d Q = Y * n_inverse * Y;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(0.5 * (Q + Q.transpose()));
  Eigen::Vector4d a_star = eig.eigenvectors().col(0);
  for (int k = 0; k < 4; ++k) {
    if (eig.eigenvalues()[k] > 0) {
      a_star = eig.eigenvectors().col(k);
      break;
    }
  }
  const Eigen::Vector4d a = Y.ldlt().solve(a_star);
  return from_algebraic(a, c.centroid);
}

CircleFit pratt_svd(const Centred& c) {
  Eigen::Matrix4d n_inv;
  n_inv << 0, 0, 0, -0.5, 0, 1, 0, 0, 0, 0, 1, 0, -0.5, 0, 0, 0;
  return constrained_svd(c, n_inv);
}

CircleFit hyper_svd(const Centred& c) {
  double z_mean = 0.0;
  for (Eigen::Index i = 0; i < c.z.size(); ++i) z_mean += c.sw[i] * c.sw[i] * c.z[i];
  z_mean /= c.total_weight;
  Eigen::Matrix4d n_inv;
  n_inv << 0, 0, 0, 0.5, 0, 1, 0, 0, 0, 0, 1, 0, 0.5, 0, 0, -2 * z_mean;
  return constrained_svd(c, n_inv);
}

CircleFit taubin_svd(const Centred& c) {
  double z_mean = 0.0;
  for (Eigen::Index i = 0; i < c.z.size(); ++i) z_mean += c.sw[i] * c.sw[i] * c.z[i];
  z_mean /= c.total_weight;
  const double scale = 2 * std::sqrt(z_mean);
  Eigen::MatrixXd M(c.x.size(), 3);
  for (Eigen::Index i = 0; i < c.x.size(); ++i) {
    M.row(i) << c.sw[i] * (c.z[i] - z_mean) / scale, c.sw[i] * c.x[i], c.sw[i] * c.y[i];
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeThinV);
  Eigen::Vector3d v = svd.matrixV().col(2);
  v[0] /= scale;
  return from_algebraic(Eigen::Vector4d(v[0], v[1], v[2], -z_mean * v[0]), c.centroid);
}

// Geometric residuals sqrt(w) (|p - c| - r) for Eigen's Levenberg-Marquardt.
struct GeometricResidual {
  using Scalar = double;
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  const Centred* c;
  int inputs() const { return 3; }
  int values() const { return static_cast<int>(c->x.size()); }
  int operator()(const Eigen::VectorXd& p, Eigen::VectorXd& e) const {
    for (Eigen::Index i = 0; i < c->x.size(); ++i)
      e[i] = c->sw[i] * (std::hypot(c->x[i] - p[0], c->y[i] - p[1]) - p[2]);
    return 0;
  }
  int df(const Eigen::VectorXd& p, Eigen::MatrixXd& J) const {
    for (Eigen::Index i = 0; i < c->x.size(); ++i) {
      const double dx = c->x[i] - p[0], dy = c->y[i] - p[1];
      const double d = std::max(std::hypot(dx, dy), 1e-300);
      J(i, 0) = -c->sw[i] * dx / d;
      J(i, 1) = -c->sw[i] * dy / d;
      J(i, 2) = -c->sw[i];
    }
    return 0;
  }
};

CircleFit levenberg_marquardt(const Centred& c) {
  const CircleFit start = kasa(c);
  if (!start.ok) return start;
  Eigen::VectorXd p(3);
  p << start.centre.x() - c.centroid.x(), start.centre.y() - c.centroid.y(), start.radius;
  GeometricResidual functor{&c};
  Eigen::LevenbergMarquardt<GeometricResidual> lm(functor);
  lm.parameters.xtol = 1e-14;
  lm.parameters.ftol = 1e-14;
  lm.parameters.maxfev = 1000;
  const auto status = lm.minimize(p);
  CircleFit f;
  f.centre = Eigen::Vector2d(p[0], p[1]) + c.centroid;
  f.radius = std::abs(p[2]);
  f.ok = status > 0 && status <= 4 && f.centre.allFinite() && std::isfinite(f.radius);
  return f;
}

// Karimaki (1991), "Effective circle fitting for particle trajectories", NIM A305: the circle
// (rho, phi, d) about a reference point o, where d is the signed distance of closest approach to o,
// from the closed-form minimum of sum w (kappa r^2 - x sin(phi) + y cos(phi) + delta)^2 with
// x, y, r^2 relative to o. The approximation behind the closed form holds only when o lies close
// to the circle, so the fit is biased when o is far from it (seed 000 Fig. 8: "lacking the
// correction technique"). The reference point is the coordinate origin, as in CERN's CLEFIT with
// XREF = YREF = 0: for pixel coordinates, the image corner.
CircleFit karimaki_about(const std::vector<WeightedPoint>& points, const Eigen::Vector2d& o) {
  double W = 0, mx = 0, my = 0, mxx = 0, mxy = 0, myy = 0, mxr = 0, myr = 0, mr = 0, mrr = 0;
  for (const auto& p : points) {
    const double x = p.x - o.x(), y = p.y - o.y(), r2 = x * x + y * y;
    W += p.w;
    mx += p.w * x;
    my += p.w * y;
    mxx += p.w * x * x;
    mxy += p.w * x * y;
    myy += p.w * y * y;
    mxr += p.w * x * r2;
    myr += p.w * y * r2;
    mr += p.w * r2;
    mrr += p.w * r2 * r2;
  }
  mx /= W, my /= W, mxx /= W, mxy /= W, myy /= W, mxr /= W, myr /= W, mr /= W, mrr /= W;
  const double cxx = mxx - mx * mx, cxy = mxy - mx * my, cyy = myy - my * my;
  const double cxr = mxr - mx * mr, cyr = myr - my * mr, crr = mrr - mr * mr;
  CircleFit f;
  if (!(crr > 0)) return f;
  const double q1 = crr * cxy - cxr * cyr;
  const double q2 = crr * (cxx - cyy) - cxr * cxr + cyr * cyr;
  const double phi = 0.5 * std::atan2(2 * q1, q2);
  const double s = std::sin(phi), co = std::cos(phi);
  const double kappa = (s * cxr - co * cyr) / crr;
  const double delta = -kappa * mr + s * mx - co * my;
  const double root = 1 - 4 * delta * kappa;
  if (!(root > 0) || kappa == 0.0) return f;
  const double rho = 2 * kappa / std::sqrt(root);
  const double d = 2 * delta / (1 + std::sqrt(root));
  // The circle is rho/2 r^2 - (1 + rho d)(x sin(phi) - y cos(phi)) + rho d^2/2 + d = 0.
  const double lever = 1 / rho + d;
  f.centre = o + Eigen::Vector2d(lever * s, -lever * co);
  f.radius = 1 / std::abs(rho);
  f.ok = f.centre.allFinite() && std::isfinite(f.radius);
  return f;
}

}  // namespace

std::vector<CircleFitMethod> all_circle_fit_methods() {
  return {CircleFitMethod::kKasa,
          CircleFitMethod::kPrattNewton,
          CircleFitMethod::kPrattSvd,
          CircleFitMethod::kTaubinNewton,
          CircleFitMethod::kTaubinSvd,
          CircleFitMethod::kHyperSvd,
          CircleFitMethod::kLevenbergMarquardt,
          CircleFitMethod::kKarimaki};
}

std::string circle_fit_method_name(CircleFitMethod method) {
  switch (method) {
    case CircleFitMethod::kKasa:
      return "kasa";
    case CircleFitMethod::kPrattNewton:
      return "pratt_newton";
    case CircleFitMethod::kPrattSvd:
      return "pratt_svd";
    case CircleFitMethod::kTaubinNewton:
      return "taubin_newton";
    case CircleFitMethod::kTaubinSvd:
      return "taubin_svd";
    case CircleFitMethod::kHyperSvd:
      return "hyper_svd";
    case CircleFitMethod::kLevenbergMarquardt:
      return "levenberg_marquardt";
    case CircleFitMethod::kKarimaki:
      return "karimaki";
  }
  return "?";
}

CircleFit fit_circle(const std::vector<WeightedPoint>& points, CircleFitMethod method) {
  if (points.size() < 3) return {};
  const Centred c = centre_points(points);
  if (!(c.total_weight > 0)) return {};
  // Collinear points have no circle: the weighted scatter matrix is then rank one.
  const Moments m = moments(c);
  Eigen::Matrix2d scatter;
  scatter << m.xx, m.xy, m.xy, m.yy;
  const Eigen::Vector2d spread = scatter.selfadjointView<Eigen::Lower>().eigenvalues();
  if (!(spread[0] > 1e-12 * spread[1])) return {};
  switch (method) {
    case CircleFitMethod::kKasa:
      return kasa(c);
    case CircleFitMethod::kPrattNewton:
      return pratt_newton(c);
    case CircleFitMethod::kPrattSvd:
      return pratt_svd(c);
    case CircleFitMethod::kTaubinNewton:
      return taubin_newton(c);
    case CircleFitMethod::kTaubinSvd:
      return taubin_svd(c);
    case CircleFitMethod::kHyperSvd:
      return hyper_svd(c);
    case CircleFitMethod::kLevenbergMarquardt:
      return levenberg_marquardt(c);
    case CircleFitMethod::kKarimaki:
      return karimaki_about(points, Eigen::Vector2d::Zero());
  }
  return {};
}

double circle_rms_residual(const std::vector<WeightedPoint>& points, const CircleFit& fit) {
  double sum = 0.0, weight = 0.0;
  for (const auto& p : points) {
    const double e = std::hypot(p.x - fit.centre.x(), p.y - fit.centre.y()) - fit.radius;
    sum += p.w * e * e;
    weight += p.w;
  }
  return weight > 0 ? std::sqrt(sum / weight) : 0.0;
}

}  // namespace vtr
