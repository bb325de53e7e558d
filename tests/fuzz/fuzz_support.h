// Shared by the fuzz targets: the libFuzzer entry points, a scratch folder for the loaders that
// read files, and the seed corpora written from the shipped files and the test data.
//
// Each target defines LLVMFuzzerTestOneInput and vtr_fuzz_write_seeds. Its input is expected to be
// rejected with vtr::InputError (or the reader's documented error); any other exception is a
// finding: fuzz_unexpected() prints it and aborts, which libFuzzer reports as a crash and the
// replay test (tests/fuzz/replay.cmake) as a failure.
#pragma once

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv);

namespace vtr::fuzz {

/// Writes this target's seed inputs into `dir` (which exists). Defined by each target.
void write_seeds(const std::string& dir);

/// The source tree (VTR_SOURCE_DIR), for shipped scenarios, meshes and test data.
std::string source_dir();

/// A folder of this process on tmpfs (/dev/shm/vtr-fuzz-PID, else the temp folder), created on
/// first use and removed at exit.
const std::string& scratch_dir();

/// Writes `bytes` to `path` (replacing it). Aborts when it cannot: that is the harness failing.
void write_file(const std::string& path, const std::string& bytes);
/// Reads a whole file; aborts when it cannot.
std::string read_file(const std::string& path);
/// The regular files directly in `dir` whose names end with one of `suffixes`, sorted.
std::vector<std::string> files_in(const std::string& dir, const std::vector<std::string>& suffixes);

/// Writes one seed DIR/NAME.
void write_seed(const std::string& dir, const std::string& name, const std::string& bytes);

/// Reports an exception that the code under test should not let escape, and aborts.
[[noreturn]] void unexpected(const char* what_was_done, const std::exception& e);

}  // namespace vtr::fuzz
