#include "engine/number_format.h"

#include <charconv>
#include <cmath>

namespace vtr {

std::string format_number(double value) {
  if (value == 0.0) return "0";  // also folds -0 so that outputs do not flip sign of zero
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace vtr
