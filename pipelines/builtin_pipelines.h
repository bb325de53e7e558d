// The built-in pipeline types, registered in one place as models and sensors are.
#pragma once

#include "engine/extensions.h"

namespace vtr {

/// Registers every built-in `pipelines[].type`: drogue_ground_test, hose_trail and
/// probe_drogue_approach.
void register_builtin_pipelines(Extensions& extensions);

}  // namespace vtr
