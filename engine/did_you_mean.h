// Spelling suggestions for unknown keys and names.
#pragma once

#include <string>
#include <vector>

namespace vtr {

/// Edit distance (optimal string alignment): insert, delete, substitute and swap of two
/// neighbouring characters each cost 1.
std::size_t edit_distance(const std::string& a, const std::string& b);

/// The candidate closest to `word` if it is close enough to be a plausible typo, else "".
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

/// " (did you mean 'X'?)" when a close candidate exists, else "".
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace vtr
