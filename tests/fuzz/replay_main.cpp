// Replays the fuzz target without libFuzzer (any compiler, e.g. the GCC sanitizer build in CI): every file
// named on the command line (folders are walked), then deterministic mutations of each: prefixes, byte
// replacements with JSON-significant characters, and huge numbers spliced in. Exit 0 when the target never
// aborted; a defect aborts with the message of the target.

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/random.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

void run(const std::string& bytes) {
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

std::vector<std::filesystem::path> inputs(int argc, char** argv) {
  std::vector<std::filesystem::path> files;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path p(argv[i]);
    if (std::filesystem::is_directory(p)) {
      for (const auto& e : std::filesystem::recursive_directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path());
    } else {
      files.push_back(p);
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Mutations a hostile user tries by hand: cut the file short, break its syntax, make a number absurd.
std::size_t replay_mutations(const std::string& original, rescueplan::Rng& rng) {
  static const std::string significant = "\"{}[],:-.e09\\\n";
  static const std::vector<std::string> splices = {"1e308", "-1e308", "5e-324", "NaN", "99999999999999999999",
                                                   "-1", "0", "\"\"", "[]", "{}", "null", "true"};
  std::size_t count = 0;
  const std::size_t n = original.size();
  for (int k = 1; k <= 16 && n > 0; ++k, ++count) run(original.substr(0, n * k / 17));
  for (int k = 0; k < 48 && n > 0; ++k, ++count) {
    std::string s = original;
    s[rng.below(static_cast<std::uint64_t>(n))] = significant[rng.below(static_cast<std::uint64_t>(significant.size()))];
    run(s);
  }
  // Replace a number (a run of digits) by an absurd value: where numbers are read, ranges are checked.
  for (int k = 0; k < 48 && n > 0; ++k) {
    const std::size_t at = rng.below(static_cast<std::uint64_t>(n));
    const std::size_t begin = original.find_first_of("0123456789", at);
    if (begin == std::string::npos) continue;
    const std::size_t end = original.find_first_not_of("0123456789.eE+-", begin);
    std::string s = original;
    s.replace(begin, (end == std::string::npos ? n : end) - begin,
              splices[rng.below(static_cast<std::uint64_t>(splices.size()))]);
    run(s);
    ++count;
  }
  return count;
}

}  // namespace

int main(int argc, char** argv) {
  rescueplan::Rng rng(1);
  std::size_t runs = 0;
  const auto files = inputs(argc, argv);
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    run(bytes);
    runs += 1 + replay_mutations(bytes, rng);
  }
  std::printf("fuzz replay: %zu inputs from %zu files, no defect\n", runs, files.size());
  return files.empty() ? 1 : 0;
}
