// Registration of every built-in `model:` type.
#pragma once

#include "engine/extensions.h"

namespace vtr {

/// Adds all built-in model types to `extensions.models`.
void register_builtin_models(Extensions& extensions);

}  // namespace vtr
