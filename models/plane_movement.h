// The drogue "plane movement" of seed 000 Table 1: a scripted wander in the vertical plane across
// the line of sight, y = A sin(2 pi f t), z = A sin(2 pi 0.7 f t + 90 deg), along the entity's
// own y and z axes (its x is the drogue axis).
#pragma once

#include <cstdint>
#include <string>

#include "engine/params.h"
#include "engine/scenario.h"

namespace vtr {

/// The motion for amplitude A (metres) and rate f (Hz); no motion when either is 0. With
/// `random_phase`, both sinusoids start at phases drawn from the stream (seed, "motion/ENTITY"),
/// so each seed moves the drogue differently ("randomly moves", Table 1).
MotionSpec plane_movement(double amplitude_m, double rate_hz, bool random_phase = false,
                          std::uint64_t seed = 0, const std::string& entity = "");

/// Declares the three plane-movement keys a drogue model takes (motion_amplitude_m,
/// motion_rate_hz, motion_random_phase) into its visit_params.
void visit_plane_movement_params(ParamVisitor& v, double& amplitude_m, double& rate_hz,
                                 bool& random_phase);

}  // namespace vtr
