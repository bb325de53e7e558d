// Files that appear under their final name only once complete (temp file + rename). Every byte
// vtr writes to an output file goes through here, so a full disk is found and named in one place.
#pragma once

#include <cstdint>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <streambuf>
#include <string>
#include <vector>

namespace vtr {

/// An output file could not be written: what() is "cannot write PATH: REASON" (the OS reason,
/// e.g. "No space left on device").
class WriteError : public std::runtime_error {
 public:
  /// `error` is the errno of the failed call (0: a generic reason).
  WriteError(const std::string& path, int error);
  /// The errno of the failed call, or 0.
  int error() const { return error_; }

 private:
  int error_;
};

/// Writes `contents` to `path` atomically: a sibling temp file, written whole, closed, then
/// renamed. Throws WriteError (the temp file removed) on an I/O failure.
void write_file_atomic(const std::string& path, const std::string& contents);

/// A streambuf over an open file descriptor: 64 KiB buffered, each drain one write(2) loop.
/// After the first failed write it keeps the errno and accepts nothing more.
class OutputFileBuffer : public std::streambuf {
 public:
  /// Takes ownership of `fd`'s writes (not of closing it).
  explicit OutputFileBuffer(int fd);
  /// errno of the first failed write, 0 while every write succeeded.
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override;
  int sync() override;

 private:
  bool drain();
  int fd_;
  std::vector<char> buffer_;
  int error_ = 0;
};

/// A streamed output file: rows go to "PATH.partial" and commit() renames it to PATH.
/// A run that dies leaves PATH absent (never half-written); a file whose writes failed keeps
/// its .partial name and commit() throws WriteError.
class StreamedFile {
 public:
  /// Opens "path.partial" for writing. Throws WriteError on failure.
  explicit StreamedFile(std::string path);
  /// Flushes what it can and closes; an uncommitted file keeps its .partial name.
  ~StreamedFile();
  StreamedFile(const StreamedFile&) = delete;
  StreamedFile& operator=(const StreamedFile&) = delete;

  /// The stream to write rows to.
  std::ostream& stream() { return stream_; }
  /// Flushes, closes and renames to the final path; throws WriteError if any write failed (the
  /// .partial file then stays). Idempotent.
  void commit();

 private:
  std::string path_;
  std::string partial_path_;
  int fd_ = -1;
  std::unique_ptr<OutputFileBuffer> buffer_;
  std::ostream stream_;
  bool committed_ = false;
};

/// Test hook: write(2) calls number `first` .. `first + count - 1` to output files (counting
/// from process start, see output_write_count) fail with ENOSPC. The default count is a disk
/// that filled up and stays full; count 1 is a single fault. first = 0 turns faults off.
void inject_write_failures(std::uint64_t first, std::uint64_t count = UINT64_MAX);

/// write(2) calls made to output files since the process started.
std::uint64_t output_write_count();

}  // namespace vtr
