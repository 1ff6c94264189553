// The fuzz harnesses without libFuzzer: runs LLVMFuzzerTestOneInput once on every file named on the
// command line and on every file below every folder named (in name order; names starting with '.' and
// README files are skipped). ctest runs it on test/fuzz/regression/<harness>/ and on the project's own
// files; it works with any compiler and with or without sanitizers.
//
// Usage: fuzz_replay_<harness> [--timeout SECONDS] PATH...
// Exits 0 when every input ran (a finding aborts, as under libFuzzer), 1 when an input took longer than
// the timeout (default 10 s, the -timeout of scripts/fuzz.sh), 2 for a bad command line or an unreadable path.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

bool skipped(const fs::path& p) {
  const std::string name = p.filename().string();
  return name.empty() || name[0] == '.' || name.rfind("README", 0) == 0;
}

/// The files `arg` names, sorted; false when it names nothing readable.
bool collect(const std::string& arg, std::vector<fs::path>& files) {
  std::error_code ec;
  if (fs::is_regular_file(arg, ec)) {
    files.emplace_back(arg);
    return true;
  }
  if (!fs::is_directory(arg, ec)) return false;
  std::vector<fs::path> found;
  for (fs::recursive_directory_iterator it(arg, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec) && !skipped(it->path())) found.push_back(it->path());
  if (ec) return false;
  std::sort(found.begin(), found.end());
  files.insert(files.end(), found.begin(), found.end());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  double timeout_s = 10.0;
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--timeout" && i + 1 < argc) {
      timeout_s = std::atof(argv[++i]);
    } else if (!collect(arg, files)) {
      std::fprintf(stderr, "%s: cannot read '%s'\n", argv[0], arg.c_str());
      return 2;
    }
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: %s [--timeout SECONDS] FILE_OR_FOLDER...\n", argv[0]);
    return 2;
  }
  double slowest = 0.0;
  std::string slowest_file;
  int slow = 0;
  for (const fs::path& f : files) {
    std::ifstream in(f, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::fprintf(stderr, "replay %s (%zu bytes)\n", f.string().c_str(), bytes.size());
    const auto start = std::chrono::steady_clock::now();
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (s > slowest) {
      slowest = s;
      slowest_file = f.string();
    }
    if (s > timeout_s) {
      std::fprintf(stderr, "SLOW: %s took %.2f s (limit %.2f s)\n", f.string().c_str(), s, timeout_s);
      ++slow;
    }
  }
  std::printf("replayed %zu inputs; slowest %.3f s (%s)\n", files.size(), slowest, slowest_file.c_str());
  return slow > 0 ? 1 : 0;
}
