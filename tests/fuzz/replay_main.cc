// Replays fuzz inputs without libFuzzer, with the normal compiler: the regression suite of
// tests/data/fuzz/ (ctest label fuzz-regression, tests/fuzz/replay.cmake).
//   fuzz_X_replay [--seeds] PATH...
// feeds every regular file under each PATH (a file or a folder, recursively, in sorted order,
// names starting with '.' or README skipped) to LLVMFuzzerTestOneInput; --seeds also writes the
// target's seed corpus into a temporary folder and replays it. A finding aborts, as under
// libFuzzer.
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_support.h"

namespace fs = std::filesystem;

namespace {

void collect(const fs::path& path, std::vector<fs::path>& out) {
  const std::string name = path.filename().string();
  if (name.starts_with(".") || name.starts_with("README")) return;
  if (fs::is_directory(path)) {
    for (const auto& entry : fs::directory_iterator(path)) collect(entry.path(), out);
  } else if (fs::is_regular_file(path)) {
    out.push_back(path);
  }
}

}  // namespace

int main(int argc, char** argv) {
  LLVMFuzzerInitialize(&argc, &argv);
  std::vector<fs::path> inputs;
  fs::path seed_dir;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--seeds") {
      seed_dir = fs::temp_directory_path() / ("vtr-fuzz-seeds-" + std::to_string(::getpid()));
      fs::remove_all(seed_dir);
      fs::create_directories(seed_dir);
      vtr::fuzz::write_seeds(seed_dir.string());
      collect(seed_dir, inputs);
      continue;
    }
    if (!fs::exists(arg)) {
      std::cerr << argv[0] << ": no such file or folder: " << arg << '\n';
      return 2;
    }
    collect(arg, inputs);
  }
  std::sort(inputs.begin(), inputs.end());
  for (const fs::path& input : inputs) {
    std::cerr << "replaying " << input.string() << '\n';
    const std::string bytes = vtr::fuzz::read_file(input.string());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  if (!seed_dir.empty()) fs::remove_all(seed_dir);
  std::cout << "fuzz replay: " << inputs.size() << " inputs, no findings" << std::endl;
  return 0;
}
