#include "apps/progress_bar.h"

#include <algorithm>

namespace vtr {

std::string progress_bar_text(std::int64_t step, std::int64_t total, bool last) {
  constexpr std::int64_t kWidth = 40;
  const std::int64_t safe_total = std::max<std::int64_t>(1, total);
  const std::int64_t done = std::clamp<std::int64_t>(step, 0, safe_total);
  const std::int64_t filled = kWidth * done / safe_total;
  std::string text = "\r[";
  text.append(static_cast<std::size_t>(filled), '#');
  text.append(static_cast<std::size_t>(kWidth - filled), ' ');
  text += "] " + std::to_string(100 * done / safe_total) + "%";
  if (last) text += '\n';
  return text;
}

}  // namespace vtr
