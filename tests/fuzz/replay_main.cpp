// A main() for the fuzz targets in a build without libFuzzer (g++, the default build): runs
// every file given (or every file in a directory given) once through LLVMFuzzerTestOneInput.
// The corpus, with every regression input, is so replayed by the ordinary test suite too.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

int runFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "cannot read %s\n", path.c_str());
    return 1;
  }
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // A copy in a buffer of exactly the input's size, as libFuzzer gives it (ASan sees overreads).
  std::vector<std::uint8_t> data(bytes.begin(), bytes.end());
  LLVMFuzzerTestOneInput(data.empty() ? nullptr : data.data(), data.size());
  std::printf("ok %s (%zu bytes)\n", path.c_str(), data.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int failures = 0;
  int count = 0;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path arg(argv[i]);
    if (std::filesystem::is_directory(arg)) {
      for (const auto& entry : std::filesystem::directory_iterator(arg))
        if (entry.is_regular_file()) failures += runFile(entry.path()), ++count;
    } else {
      failures += runFile(arg), ++count;
    }
  }
  std::printf("%d inputs replayed, %d unreadable\n", count, failures);
  return failures == 0 && count > 0 ? 0 : 1;
}
