#include "engine/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace vtr {
namespace {

// "cannot write PATH: REASON" from the errno of the failed call (or a generic reason).
std::runtime_error write_error(const std::string& path, int error) {
  return std::runtime_error("cannot write " + path + ": " +
                            (error != 0 ? std::strerror(error) : "write failed"));
}

// A temp name no other writer of the same path uses at the same time (process id, counter).
std::string unique_temp_path(const std::string& path) {
  static std::atomic<unsigned long> counter{0};
  return path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

}  // namespace

void write_file_atomic(const std::string& path, const std::string& contents) {
  const std::string temp = unique_temp_path(path);
  std::error_code ec;
  {
    errno = 0;
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw write_error(path, errno);
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();  // a full disk shows here at the latest
    const int error = errno;
    out.close();
    if (out.fail()) {
      std::filesystem::remove(temp, ec);
      throw write_error(path, error != 0 ? error : errno);
    }
  }
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw std::runtime_error("cannot rename " + temp + " to " + path + ": " + ec.message());
  }
}

StreamedFile::StreamedFile(std::string path)
    : path_(std::move(path)), partial_path_(path_ + ".partial") {
  errno = 0;
  stream_.open(partial_path_, std::ios::binary | std::ios::trunc);
  if (!stream_) throw write_error(partial_path_, errno);
}

StreamedFile::~StreamedFile() = default;

void StreamedFile::commit() {
  if (committed_) return;
  committed_ = true;
  // Renamed only after a successful flush and close: a file that could not be completed keeps
  // its .partial name, so nothing under the final name is ever cut short.
  errno = 0;
  stream_.flush();
  const int error = errno;
  stream_.close();
  if (stream_.fail()) throw write_error(partial_path_, error != 0 ? error : errno);
  std::error_code ec;
  std::filesystem::rename(partial_path_, path_, ec);
  if (ec) throw std::runtime_error("cannot rename " + partial_path_ + ": " + ec.message());
}

}  // namespace vtr
