// Files that appear under their final name only once complete (temp file + rename).
#pragma once

#include <fstream>
#include <string>

namespace vtr {

/// Writes `contents` to `path` atomically: a sibling temp file, flushed, then renamed.
/// Throws std::runtime_error (with the path) on an I/O failure.
void write_file_atomic(const std::string& path, const std::string& contents);

/// A streamed output file: rows go to "PATH.partial" and commit() renames it to PATH.
/// A run that dies leaves PATH absent (never half-written); commit() after an error keeps every
/// row written so far.
class StreamedFile {
 public:
  /// Opens "path.partial" for writing. Throws std::runtime_error on failure.
  explicit StreamedFile(std::string path);
  ~StreamedFile();
  StreamedFile(const StreamedFile&) = delete;
  StreamedFile& operator=(const StreamedFile&) = delete;

  /// The stream to write rows to.
  std::ofstream& stream() { return stream_; }
  /// Flushes, closes and renames to the final path. Idempotent.
  void commit();

 private:
  std::string path_;
  std::string partial_path_;
  std::ofstream stream_;
  bool committed_ = false;
};

}  // namespace vtr
