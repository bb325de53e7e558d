#include "controllers/probe_drogue_guidance.h"

#include <algorithm>
#include <cmath>

namespace vtr {
namespace {

Eigen::Vector3d limit_norm(const Eigen::Vector3d& v, double max_norm) {
  const double n = v.norm();
  return n > max_norm ? Eigen::Vector3d(v * (max_norm / n)) : v;
}

}  // namespace

const char* refuelling_phase_name(RefuellingPhase phase) {
  switch (phase) {
    case RefuellingPhase::kAstern:
      return "astern";
    case RefuellingPhase::kClosure:
      return "closure";
    case RefuellingPhase::kContact:
      return "contact";
    case RefuellingPhase::kDone:
      return "done";
  }
  return "astern";
}

std::optional<Eigen::Vector3d> ProbeDrogueGuidance::drogue_estimate_N_m() const {
  if (!tracking_) return std::nullopt;
  return p_hat_;
}

Eigen::Vector3d ProbeDrogueGuidance::update(const DrogueFix& fix, const ReceiverNavigation& nav) {
  const double t = fix.stamp_s;
  const double dt = last_stamp_s_ ? std::max(t - *last_stamp_s_, 1e-6) : 0.0;
  last_stamp_s_ = t;
  if (fix.valid) {
    if (!tracking_) {
      p_hat_ = fix.p_N_m;
      v_hat_.setZero();
      tracking_ = true;
    } else {
      // Alpha-beta filter; Benedict-Bordner beta = alpha^2 / (2 - alpha).
      const double alpha = std::min(1.0, dt / p_.smoothing_time_s);
      const double beta = alpha * alpha / (2.0 - alpha);
      const Eigen::Vector3d predicted = p_hat_ + v_hat_ * dt;
      const Eigen::Vector3d residual = fix.p_N_m - predicted;
      p_hat_ = predicted + alpha * residual;
      v_hat_ += beta / dt * residual;
    }
  }
  if (!tracking_) return nav.reference_velocity_N_mps;

  const Eigen::Vector3d& x = nav.track_axis_N;
  const Eigen::Vector3d error = p_hat_ - nav.p_probe_tip_N_m;
  const double along = error.dot(x);  // > 0: the drogue is ahead of the probe tip
  const Eigen::Vector3d v_cross_drogue = v_hat_ - v_hat_.dot(x) * x;
  const Eigen::Vector3d cross = error - along * x + p_.lead_time_s * v_cross_drogue;
  Eigen::Vector3d v_cross =
      limit_norm(p_.cross_gain_per_s * cross + v_cross_drogue, p_.max_cross_speed_mps);

  switch (phase_) {
    case RefuellingPhase::kAstern: {
      const double station_error = along - p_.precontact_distance_m;
      const bool at_station =
          std::abs(station_error) < p_.station_tolerance_m && cross.norm() < p_.station_tolerance_m;
      if (!at_station) {
        at_station_since_s_.reset();
      } else if (!at_station_since_s_) {
        at_station_since_s_ = t;
      } else if (t - *at_station_since_s_ >= p_.settle_s) {
        phase_ = RefuellingPhase::kClosure;
        closure_started_s_ = t;
      }
      const double v_along = std::clamp(p_.along_gain_per_s * station_error, -p_.approach_speed_mps,
                                        p_.approach_speed_mps);
      if (phase_ == RefuellingPhase::kAstern)
        return nav.reference_velocity_N_mps + v_along * x + v_cross;
      break;
    }
    case RefuellingPhase::kClosure:
      if (along <= 0.0) {
        phase_ = RefuellingPhase::kContact;
        contact_s_ = t;
      }
      break;
    case RefuellingPhase::kContact:
      if (t - *contact_s_ >= p_.push_in_s) phase_ = RefuellingPhase::kDone;
      break;
    case RefuellingPhase::kDone:
      break;
  }
  if (phase_ == RefuellingPhase::kDone) return nav.reference_velocity_N_mps;
  if (phase_ == RefuellingPhase::kContact) v_cross.setZero();  // the drogue is on the probe
  return nav.reference_velocity_N_mps + p_.closure_speed_mps * x + v_cross;
}

}  // namespace vtr
