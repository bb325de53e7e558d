// Locale-independent, shortest round-trip number formatting for every text output.
#pragma once

#include <string>

namespace vtr {

/// Shortest decimal text that parses back to exactly `value` ("0.002", "1e-05", "3").
std::string format_number(double value);

}  // namespace vtr
