#include "controllers/pid.h"

#include <algorithm>

namespace vtr {

Pid::Pid(const PidGains& gains) : gains_(gains) {}

void Pid::reset() {
  integral_ = 0.0;
  previous_measurement_ = 0.0;
  filtered_derivative_ = 0.0;
  has_previous_ = false;
}

double Pid::update(double setpoint, double measurement, double dt_s) {
  const double error = setpoint - measurement;
  // Derivative on measurement avoids a kick when the setpoint steps.
  double raw_derivative = 0.0;
  if (has_previous_) raw_derivative = -(measurement - previous_measurement_) / dt_s;
  previous_measurement_ = measurement;
  has_previous_ = true;
  const double tau = gains_.derivative_filter_tau_s;
  const double alpha = tau > 0.0 ? dt_s / (tau + dt_s) : 1.0;
  filtered_derivative_ += alpha * (raw_derivative - filtered_derivative_);

  const double candidate_integral = integral_ + error * dt_s;
  const double unclamped =
      gains_.kp * error + gains_.ki * candidate_integral + gains_.kd * filtered_derivative_;
  const double output = std::clamp(unclamped, gains_.output_min, gains_.output_max);
  // Conditional integration: keep integrating only while the output is not pushed further into
  // saturation by the integral term.
  const bool saturated_high = unclamped > gains_.output_max && error > 0.0;
  const bool saturated_low = unclamped < gains_.output_min && error < 0.0;
  if (!saturated_high && !saturated_low) integral_ = candidate_integral;
  return output;
}

}  // namespace vtr
