// Precompiled header of every vtr library (cmake/VtrTargets.cmake, VTR_LIBRARY_PCH): the standard
// headers nearly every file includes. Only compile time changes; each file still includes what
// it uses.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>
