// Errors for bad user input (exit code 2) and for runtime failures of a run (exit code 1).
#pragma once

#include <stdexcept>
#include <string>

namespace vtr {

/// Where in the user's input a problem was found. line/column are 1-based; 0 when unknown
/// (for example a value that came from --set).
struct SourceLocation {
  std::string file;    ///< file name as given by the user, or "<embedded:NAME>"
  int line = 0;        ///< 1-based line, 0 = unknown
  int column = 0;      ///< 1-based column, 0 = unknown
  std::string origin;  ///< set when the value came from elsewhere, e.g. "--set physics.dt_s=0"
};

/// Bad user input: a scenario, a CLI argument or an asset file. what() reads
/// "FILE:LINE:COL: KEY.PATH: MESSAGE".
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation location, std::string key_path, std::string message);

  const SourceLocation& location() const { return location_; }
  const std::string& key_path() const { return key_path_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation location_;
  std::string key_path_;
  std::string message_;
};

/// Throws the InputError of a bad command-line option `key` (file "<command line>").
[[noreturn]] void throw_option_error(const std::string& key, const std::string& message);

/// A run that started but cannot go on (physics blow-up, NaN, body out of bounds).
class RunFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace vtr
