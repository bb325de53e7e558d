#include "perception/lhm_pose.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace vtr {
namespace {

// One line of sight of seed 004 Eq. 2: the model point, the camera centre t^c in L and
// F = I - V_i^c, the projector onto the plane normal to the line.
struct SightLine {
  Eigen::Vector3d P;       // model point, M
  Eigen::Vector3d centre;  // t^c, L
  Eigen::Matrix3d V;       // V_i^c
  Eigen::Matrix3d F;       // I - V_i^c
};

std::vector<SightLine> sight_lines(const std::vector<Eigen::Vector3d>& model,
                                   const std::vector<CameraView>& views) {
  std::vector<SightLine> lines;
  std::set<int> distinct;
  for (const CameraView& view : views) {
    for (const MarkerObservation& obs : view.markers) {
      if (obs.model_index < 0 || obs.model_index >= static_cast<int>(model.size())) {
        throw std::invalid_argument("lhm_pose: model_index out of range");
      }
      // v = R^c p_i^c, the line-of-sight direction in L (Eq. 2).
      const Eigen::Vector3d v = view.camera.R_LC * Eigen::Vector3d(obs.xy.x(), obs.xy.y(), 1.0);
      SightLine line;
      line.P = model[obs.model_index];
      line.centre = view.camera.p_LC_m;
      line.V = v * v.transpose() / v.squaredNorm();
      line.F = Eigen::Matrix3d::Identity() - line.V;
      lines.push_back(line);
      distinct.insert(obs.model_index);
    }
  }
  if (lines.size() < 3 || distinct.size() < 3) {
    throw std::invalid_argument("lhm_pose: need >= 3 observations of >= 3 distinct markers");
  }
  return lines;
}

// Closed-form optimal translation for a given R (Lu et al. 2000 Eq. 20, with camera centres):
// dE/dt = 0 gives t(R) = (sum F)^-1 sum F (t^c - R P_i), F symmetric and idempotent.
Eigen::Vector3d optimal_translation(const std::vector<SightLine>& lines, const Eigen::Matrix3d& R,
                                    const Eigen::Matrix3d& sum_F_inverse) {
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const SightLine& l : lines) b += l.F * (l.centre - R * l.P);
  return sum_F_inverse * b;
}

// Eq. 2's objective, m^2.
double object_space_error(const std::vector<SightLine>& lines, const Eigen::Matrix3d& R,
                          const Eigen::Vector3d& t) {
  double e = 0.0;
  for (const SightLine& l : lines) e += (l.F * (R * l.P + t - l.centre)).squaredNorm();
  return e;
}

// Absolute orientation (Lu et al. 2000 Sec. 4.1, after Horn / Arun et al.): the rotation R
// minimising sum |R P_i + t - q_i|^2 over R and t, from the SVD of the cross-covariance.
Eigen::Matrix3d absolute_orientation(const std::vector<SightLine>& lines,
                                     const std::vector<Eigen::Vector3d>& q) {
  Eigen::Vector3d p_bar = Eigen::Vector3d::Zero(), q_bar = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < lines.size(); ++k) {
    p_bar += lines[k].P;
    q_bar += q[k];
  }
  p_bar /= static_cast<double>(lines.size());
  q_bar /= static_cast<double>(lines.size());
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < lines.size(); ++k) {
    M += (q[k] - q_bar) * (lines[k].P - p_bar).transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

// Weak-perspective start (Lu et al. 2000 Sec. 4.3): each image point placed on its line of sight
// at the common depth s that matches the model's spread, then absolute orientation.
Eigen::Matrix3d weak_perspective_rotation(const std::vector<Eigen::Vector3d>& model,
                                          const std::vector<CameraView>& views,
                                          const std::vector<SightLine>& lines) {
  Eigen::Vector3d p_bar = Eigen::Vector3d::Zero();
  Eigen::Vector2d x_bar = Eigen::Vector2d::Zero();
  int n = 0;
  for (const CameraView& view : views) {
    for (const MarkerObservation& obs : view.markers) {
      p_bar += model[obs.model_index];
      x_bar += obs.xy;
      ++n;
    }
  }
  p_bar /= n;
  x_bar /= n;
  double spread_p = 0.0, spread_x = 0.0;
  for (const CameraView& view : views) {
    for (const MarkerObservation& obs : view.markers) {
      spread_p += (model[obs.model_index] - p_bar).squaredNorm();
      spread_x += (obs.xy - x_bar).squaredNorm();
    }
  }
  const double s = spread_x > 0.0 ? std::sqrt(spread_p / spread_x) : 1.0;
  std::vector<Eigen::Vector3d> q;
  for (const CameraView& view : views) {
    for (const MarkerObservation& obs : view.markers) {
      q.push_back(view.camera.p_LC_m +
                  s * (view.camera.R_LC * Eigen::Vector3d(obs.xy.x(), obs.xy.y(), 1.0)));
    }
  }
  return absolute_orientation(lines, q);
}

}  // namespace

RigCamera mono_rig(const Eigen::Matrix3d& K) {
  RigCamera c;
  c.K = K;
  return c;
}

std::array<RigCamera, 2> stereo_rig(const StereoCalibration& calibration) {
  std::array<RigCamera, 2> rig;
  rig[0] = mono_rig(calibration.K1);
  rig[1].K = calibration.K2;
  // X_R = R X_L + T  =>  X_L = R^T X_R - R^T T: [R^rl t^rl] of Eq. 2.
  rig[1].R_LC = calibration.R.transpose();
  rig[1].p_LC_m = -calibration.R.transpose() * calibration.T;
  return rig;
}

LhmResult lhm_pose(const std::vector<Eigen::Vector3d>& model_points_m,
                   const std::vector<CameraView>& views, const std::optional<MarkerPose>& initial,
                   const LhmOptions& options) {
  const std::vector<SightLine> lines = sight_lines(model_points_m, views);
  Eigen::Matrix3d sum_F = Eigen::Matrix3d::Zero();
  for (const SightLine& l : lines) sum_F += l.F;
  const Eigen::Matrix3d sum_F_inverse = sum_F.inverse();

  LhmResult result;
  Eigen::Matrix3d R =
      initial ? initial->R_LM : weak_perspective_rotation(model_points_m, views, lines);
  // Lu et al. start from R alone: t is always t(R), so a given initial translation is not used.
  Eigen::Vector3d t = optimal_translation(lines, R, sum_F_inverse);
  double error = object_space_error(lines, R, t);
  std::vector<Eigen::Vector3d> q(lines.size());
  const int max_iterations = std::max(1, options.max_iterations);
  while (result.iterations < max_iterations) {
    if (error < options.absolute_tolerance_m2) {
      result.converged = true;
      break;
    }
    // q_i^c: R P_i + t projected on its line of sight, t^c + V (R P_i + t - t^c) (Eq. 2's V).
    for (std::size_t k = 0; k < lines.size(); ++k) {
      q[k] = lines[k].centre + lines[k].V * (R * lines[k].P + t - lines[k].centre);
    }
    const Eigen::Matrix3d R_next = absolute_orientation(lines, q);
    const Eigen::Vector3d t_next = optimal_translation(lines, R_next, sum_F_inverse);
    const double error_next = object_space_error(lines, R_next, t_next);
    ++result.iterations;
    const double decrease = error - error_next;
    if (error_next <= error) {  // E is non-increasing in exact arithmetic; keep the better pose
      R = R_next;
      t = t_next;
    }
    const bool small_step = decrease <= options.relative_tolerance * error;
    error = std::min(error, error_next);
    if (small_step || error < options.absolute_tolerance_m2) {
      result.converged = true;
      break;
    }
  }
  result.pose.R_LM = R;
  result.pose.p_LM_m = t;
  result.object_space_error_m2 = error;
  return result;
}

LhmResult lhm_pose_mono(const std::vector<Eigen::Vector3d>& model_points_m,
                        const std::vector<MarkerObservation>& markers,
                        const std::optional<MarkerPose>& initial, const LhmOptions& options) {
  return lhm_pose(model_points_m, {CameraView{RigCamera{}, markers}}, initial, options);
}

LhmResult lhm_pose_binocular(const std::vector<Eigen::Vector3d>& model_points_m,
                             const std::vector<MarkerObservation>& left_markers,
                             const std::vector<MarkerObservation>& right_markers,
                             const RigCamera& right_camera,
                             const std::optional<MarkerPose>& initial, const LhmOptions& options) {
  return lhm_pose(model_points_m,
                  {CameraView{RigCamera{}, left_markers}, CameraView{right_camera, right_markers}},
                  initial, options);
}

Eigen::Vector2d project_marker(const Eigen::Vector3d& p_M_m, const MarkerPose& pose,
                               const RigCamera& camera) {
  const Eigen::Vector3d p_C =
      camera.R_LC.transpose() * (pose.R_LM * p_M_m + pose.p_LM_m - camera.p_LC_m);
  if (!(p_C.z() > 0.0)) return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  return normalised_to_pixel(p_C.head<2>() / p_C.z(), camera.K);
}

Eigen::Vector2d normalised_to_pixel(const Eigen::Vector2d& xy, const Eigen::Matrix3d& K) {
  const Eigen::Vector3d h = K * Eigen::Vector3d(xy.x(), xy.y(), 1.0);
  return h.head<2>() / h.z();
}

ReprojectionError reprojection_error(const std::vector<Eigen::Vector3d>& model_points_m,
                                     const std::vector<CameraView>& views, const MarkerPose& pose) {
  ReprojectionError out;
  double sum = 0.0, sum_sq = 0.0;
  for (const CameraView& view : views) {
    for (const MarkerObservation& obs : view.markers) {
      if (obs.model_index < 0 || obs.model_index >= static_cast<int>(model_points_m.size())) {
        throw std::invalid_argument("reprojection_error: model_index out of range");
      }
      const Eigen::Vector2d projected =
          project_marker(model_points_m[obs.model_index], pose, view.camera);
      const double d = projected.allFinite()
                           ? (projected - normalised_to_pixel(obs.xy, view.camera.K)).norm()
                           : std::numeric_limits<double>::infinity();
      sum += d;
      sum_sq += d * d;
      out.max_px = std::max(out.max_px, d);
      ++out.count;
    }
  }
  if (out.count > 0) {
    out.mean_px = sum / out.count;
    out.rms_px = std::sqrt(sum_sq / out.count);
  }
  return out;
}

}  // namespace vtr
