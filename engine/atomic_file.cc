#include "engine/atomic_file.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace vtr {

void write_file_atomic(const std::string& path, const std::string& contents) {
  const std::string temp = path + ".tmp";
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + temp);
    out << contents;
    out.flush();
    if (!out) throw std::runtime_error("write failed for " + temp);
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + temp + " to " + path + ": " + ec.message());
}

StreamedFile::StreamedFile(std::string path)
    : path_(std::move(path)), partial_path_(path_ + ".partial") {
  stream_.open(partial_path_, std::ios::binary | std::ios::trunc);
  if (!stream_) throw std::runtime_error("cannot write " + partial_path_);
}

StreamedFile::~StreamedFile() = default;

void StreamedFile::commit() {
  if (committed_) return;
  committed_ = true;
  stream_.flush();
  stream_.close();
  std::error_code ec;
  std::filesystem::rename(partial_path_, path_, ec);
  if (ec) throw std::runtime_error("cannot rename " + partial_path_ + ": " + ec.message());
}

}  // namespace vtr
