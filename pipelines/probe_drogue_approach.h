// `type: probe_drogue_approach` — airborne probe-and-drogue refuelling in the loop: each frame of
// the receiver's nose flash LiDAR goes to the seed 000 Sec. 3.4 drogue-centre estimator
// (unchanged from the ground test), the estimate (through the receiver's navigation, X_WS) to
// controllers/probe_drogue_guidance, and its velocity command to the receiver's autopilot. The
// AARD criteria (Sec. 3.6) judge the probe tip against the canopy ring. Writes estimates.csv,
// hose.csv and, with record.overlay, overlay PNGs of recorded frames.
#pragma once

#include "engine/extensions.h"

namespace vtr {

/// Registers `type: probe_drogue_approach`.
void register_probe_drogue_approach(Extensions& extensions);

}  // namespace vtr
