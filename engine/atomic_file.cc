#include "engine/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>

namespace vtr {
namespace {

std::atomic<std::uint64_t> g_write_count{0};
std::atomic<std::uint64_t> g_fail_first{0};
std::atomic<std::uint64_t> g_fail_count{0};

// Writes all of data (retrying short writes and EINTR); false with errno set on failure.
bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const std::uint64_t number = ++g_write_count;
    const std::uint64_t first = g_fail_first.load();
    if (first != 0 && number >= first && number - first < g_fail_count.load()) {
      errno = ENOSPC;
      return false;
    }
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

int open_for_writing(const std::string& path) {
  return ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
}

// This machine's name as a file-name part ([A-Za-z0-9.-], at most 64 characters).
std::string host_name_part() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "host";
  std::string part;
  for (const char* c = name; *c != '\0' && part.size() < 64; ++c)
    part += std::isalnum(static_cast<unsigned char>(*c)) || *c == '.' || *c == '-' ? *c : '_';
  return part.empty() ? "host" : part;
}

// A temp name no other writer of the same path uses at the same time: host, process id and
// counter (the tasks of a SLURM array write one sweep's manifest from several nodes at once).
std::string unique_temp_path(const std::string& path) {
  static std::atomic<unsigned long> counter{0};
  static const std::string host = host_name_part();
  return path + ".tmp-" + host + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

}  // namespace

WriteError::WriteError(const std::string& path, int error)
    : std::runtime_error("cannot write " + path + ": " +
                         (error != 0 ? std::strerror(error) : "write failed")),
      error_(error) {}

void write_file_atomic(const std::string& path, const std::string& contents) {
  const std::string temp = unique_temp_path(path);
  const int fd = open_for_writing(temp);
  if (fd < 0) throw WriteError(path, errno);
  const bool written = write_all(fd, contents.data(), contents.size());
  int error = written ? 0 : errno;
  if (::close(fd) != 0 && error == 0) error = errno;  // some file systems report only here
  std::error_code ignored;
  if (!written || error != 0) {
    std::filesystem::remove(temp, ignored);
    throw WriteError(path, error);
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::filesystem::remove(temp, ignored);
    throw WriteError(path, ec.value());
  }
}

OutputFileBuffer::OutputFileBuffer(int fd) : fd_(fd), buffer_(64 * 1024) {
  setp(buffer_.data(), buffer_.data() + buffer_.size());
}

bool OutputFileBuffer::drain() {
  const std::size_t pending = static_cast<std::size_t>(pptr() - pbase());
  setp(buffer_.data(), buffer_.data() + buffer_.size());
  if (error_ != 0) return false;
  if (pending > 0 && !write_all(fd_, buffer_.data(), pending)) {
    error_ = errno != 0 ? errno : EIO;
    return false;
  }
  return true;
}

OutputFileBuffer::int_type OutputFileBuffer::overflow(int_type c) {
  if (!drain()) return traits_type::eof();
  if (!traits_type::eq_int_type(c, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
  }
  return traits_type::not_eof(c);
}

int OutputFileBuffer::sync() {
  return drain() ? 0 : -1;
}

StreamedFile::StreamedFile(std::string path)
    : path_(std::move(path)), partial_path_(path_ + ".partial"), stream_(nullptr) {
  fd_ = open_for_writing(partial_path_);
  if (fd_ < 0) throw WriteError(partial_path_, errno);
  buffer_ = std::make_unique<OutputFileBuffer>(fd_);
  stream_.rdbuf(buffer_.get());
}

StreamedFile::~StreamedFile() {
  if (fd_ < 0) return;
  stream_.flush();
  ::close(fd_);
}

void StreamedFile::commit() {
  if (committed_) return;
  committed_ = true;
  // Renamed only after every write, the flush and the close succeeded: a file that could not be
  // completed keeps its .partial name, so nothing under the final name is ever cut short.
  stream_.flush();
  int error = buffer_->error();
  if (::close(fd_) != 0 && error == 0) error = errno;
  fd_ = -1;
  if (error != 0) throw WriteError(partial_path_, error);
  std::error_code ec;
  std::filesystem::rename(partial_path_, path_, ec);
  if (ec) throw WriteError(path_, ec.value());
}

void inject_write_failures(std::uint64_t first, std::uint64_t count) {
  g_fail_count.store(count);
  g_fail_first.store(first);
}

std::uint64_t output_write_count() {
  return g_write_count.load();
}

}  // namespace vtr
