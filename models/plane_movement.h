// The drogue "plane movement" of seed 000 Table 1: a scripted wander in the vertical plane across
// the line of sight, y = A sin(2 pi f t), z = A sin(2 pi 0.7 f t + 90 deg).
#pragma once

#include "engine/scenario.h"

namespace vtr {

/// The motion for amplitude A (metres) and rate f (Hz); no motion when either is 0.
MotionSpec plane_movement(double amplitude_m, double rate_hz);

}  // namespace vtr
