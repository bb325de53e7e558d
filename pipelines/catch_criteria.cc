#include "pipelines/catch_criteria.h"

namespace vtr {

void CatchJudge::update(double t_s, const Eigen::Vector3d& p_W_probe,
                        const Eigen::Isometry3d& X_WD) {
  const Eigen::Vector3d axis = X_WD.linear().col(0);
  const Eigen::Vector3d d = p_W_probe - X_WD.translation();
  const double along = d.dot(axis);
  const double radial = (d - along * axis).norm();
  if (!crossing_s_) {
    if (along > 0.0 && along <= params_.tube_length_m && radial >= params_.capture_radius_m)
      left_tube_ = true;
    if (has_previous_ && along_m_ > 0.0 && along <= 0.0) {
      const double f = along_m_ / (along_m_ - along);  // where along reaches 0
      miss_distance_m_ = radial_m_ + f * (radial - radial_m_);
      crossing_s_ = t_s_ + f * (t_s - t_s_);
    }
  }
  has_previous_ = true;
  t_s_ = t_s;
  along_m_ = along;
  radial_m_ = radial;
}

std::string CatchJudge::outcome() const {
  if (!crossing_s_) return "timeout";
  return (!left_tube_ && *miss_distance_m_ < params_.capture_radius_m) ? "captured" : "missed";
}

std::optional<double> CatchJudge::time_to_capture_s() const {
  if (outcome() != "captured") return std::nullopt;
  return crossing_s_;
}

}  // namespace vtr
