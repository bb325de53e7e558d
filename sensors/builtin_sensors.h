// Registration of every built-in sensor type.
#pragma once

#include "engine/extensions.h"

namespace vtr {

/// Adds all built-in sensor types to `extensions.sensors`.
void register_builtin_sensors(Extensions& extensions);

}  // namespace vtr
