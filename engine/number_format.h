// Locale-independent, shortest round-trip number formatting for every text output.
#pragma once

#include <cstdint>
#include <string>

namespace vtr {

/// Shortest decimal text that parses back to exactly `value` ("0.002", "1e-05", "3").
std::string format_number(double value);

/// A sequence number as six or more digits ("000042"): the stem of per-frame file names.
std::string sequence_stem(std::uint64_t sequence);

}  // namespace vtr
