#include "tests/fuzz/fuzz_support.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <typeinfo>

namespace vtr::fuzz {
namespace fs = std::filesystem;

std::string source_dir() {
  return VTR_SOURCE_DIR;
}

namespace {

std::string make_scratch_dir() {
  std::error_code ec;
  fs::path base = "/dev/shm";
  if (!fs::is_directory(base, ec)) base = fs::temp_directory_path();
  const fs::path dir = base / ("vtr-fuzz-" + std::to_string(::getpid()));
  fs::remove_all(dir, ec);
  fs::create_directories(dir, ec);
  if (ec) {
    std::cerr << "fuzz: cannot create " << dir << ": " << ec.message() << '\n';
    std::abort();
  }
  return dir.string();
}

std::string* scratch = nullptr;

void remove_scratch() {
  if (scratch == nullptr) return;
  std::error_code ec;
  fs::remove_all(*scratch, ec);
}

}  // namespace

const std::string& scratch_dir() {
  if (scratch == nullptr) {
    scratch = new std::string(make_scratch_dir());
    std::atexit(remove_scratch);
  }
  return *scratch;
}

void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) {
    std::cerr << "fuzz: cannot write " << path << '\n';
    std::abort();
  }
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::cerr << "fuzz: cannot read " << path << '\n';
    std::abort();
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::vector<std::string> files_in(const std::string& dir,
                                  const std::vector<std::string>& suffixes) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = entry.path().filename().string();
    for (const std::string& suffix : suffixes) {
      if (name.size() >= suffix.size() &&
          name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
        out.push_back(entry.path().string());
        break;
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

void write_seed(const std::string& dir, const std::string& name, const std::string& bytes) {
  write_file(dir + "/" + name, bytes);
}

void unexpected(const char* what_was_done, const std::exception& e) {
  std::cerr << "fuzz: " << what_was_done
            << " let an exception escape that is not an InputError: " << typeid(e).name() << ": "
            << e.what() << '\n';
  std::abort();
}

}  // namespace vtr::fuzz

// VTR_FUZZ_WRITE_SEEDS=DIR: write the seed corpus into DIR and exit (CMake target fuzz_corpus).
extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  if (const char* dir = std::getenv("VTR_FUZZ_WRITE_SEEDS")) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    vtr::fuzz::write_seeds(dir);
    std::size_t count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      (void)entry;
      ++count;
    }
    std::cerr << "fuzz: " << count << " seeds in " << dir << '\n';
    std::exit(0);
  }
  return 0;
}
