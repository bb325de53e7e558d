// Discrete PID controller with derivative on measurement, a first-order derivative filter,
// output limits and conditional-integration anti-windup.
#pragma once

#include <limits>

namespace vtr {

/// Gains and limits of a PID loop. Units: the output unit per unit of error (kp),
/// per unit of error-second (ki), per unit of error/second (kd).
struct PidGains {
  double kp = 0.0;                       ///< proportional gain
  double ki = 0.0;                       ///< integral gain, 1/s
  double kd = 0.0;                       ///< derivative gain, s
  double derivative_filter_tau_s = 0.0;  ///< time constant of the derivative low-pass, s (0 = none)
  double output_min = -std::numeric_limits<double>::infinity();  ///< lower output limit
  double output_max = std::numeric_limits<double>::infinity();   ///< upper output limit
};

/// PID state machine. Call update() once per control period.
class Pid {
 public:
  /// Precondition: output_min <= output_max, derivative_filter_tau_s >= 0.
  explicit Pid(const PidGains& gains);

  /// One control step: setpoint and measurement in the controlled unit, dt_s > 0 seconds.
  /// Returns the command, clamped to [output_min, output_max].
  double update(double setpoint, double measurement, double dt_s);

  /// Clears the integral and derivative memory.
  void reset();

  /// Accumulated integral of the error, error-seconds.
  double integral() const { return integral_; }

 private:
  PidGains gains_;
  double integral_ = 0.0;
  double previous_measurement_ = 0.0;
  double filtered_derivative_ = 0.0;
  bool has_previous_ = false;
};

}  // namespace vtr
