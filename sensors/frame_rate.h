// The rule every sensor's rate_hz obeys: a whole number of physics steps per frame.
#pragma once

namespace vtr {

/// True when a sensor at rate_hz (Hz) captures every whole number (>= 1) of physics steps of
/// dt_s (seconds), within 1e-6 of a step.
bool divides_physics_rate(double rate_hz, double dt_s);

}  // namespace vtr
