#include "engine/number_format.h"

#include <cstdio>

#include <charconv>
#include <cmath>

namespace vtr {

std::string format_number(double value) {
  if (value == 0.0) return "0";  // also folds -0 so that outputs do not flip sign of zero
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string sequence_stem(std::uint64_t sequence) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%06llu", static_cast<unsigned long long>(sequence));
  return buffer;
}

}  // namespace vtr
