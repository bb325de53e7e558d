#include "engine/input_error.h"

#include <utility>

namespace vtr {
namespace {

std::string format(const SourceLocation& loc, const std::string& key_path,
                   const std::string& message) {
  std::string out = loc.file;
  if (loc.line > 0) {
    out += ":" + std::to_string(loc.line);
    if (loc.column > 0) out += ":" + std::to_string(loc.column);
  }
  if (!loc.origin.empty()) out += " (" + loc.origin + ")";
  out += ": ";
  if (!key_path.empty()) out += key_path + ": ";
  return out + message;
}

}  // namespace

InputError::InputError(SourceLocation location, std::string key_path, std::string message)
    : std::runtime_error(format(location, key_path, message)),
      location_(std::move(location)),
      key_path_(std::move(key_path)),
      message_(std::move(message)) {}

void throw_option_error(const std::string& key, const std::string& message) {
  SourceLocation loc;
  loc.file = "<command line>";
  throw InputError(loc, key, message);
}

}  // namespace vtr
