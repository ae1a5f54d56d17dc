// The layers of design/architecture.md run one way: every #include of a
// project header under src/ names the file's own directory or one above it
// in kLayers. A new dependency against that order fails here with the file
// and the line, so the architecture document cannot drift from the code.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

namespace antenna {
namespace {

namespace fs = std::filesystem;

// design/architecture.md, "Layers": lowest first.
constexpr std::array<const char*, 14> kLayers = {"core", "analysis", "model", "dynamics", "linear",
                                                 "sim",  "design",   "robust", "fe",      "jobs",
                                                 "io",   "kinds",    "drivers", "cli"};

int LayerOf(const std::string& directory) {
  const auto it = std::find(kLayers.begin(), kLayers.end(), directory);
  return it == kLayers.end() ? -1 : static_cast<int>(it - kLayers.begin());
}

TEST(Layering, EveryIncludeNamesItsOwnLayerOrOneBelow) {
  const fs::path src = fs::path(ANTENNA_SOURCE_DIR) / "src";
  const std::regex include(R"(^\s*#\s*include\s+"([a-z_]+)/)");
  int files = 0, includes = 0;
  for (const auto& entry : fs::recursive_directory_iterator(src)) {
    const std::string ext = entry.path().extension().string();
    if (!entry.is_regular_file() || (ext != ".h" && ext != ".cc")) continue;
    const std::string directory = fs::relative(entry.path(), src).begin()->string();
    const int own = LayerOf(directory);
    ASSERT_GE(own, 0) << "src/" << directory << "/ is not a layer of design/architecture.md";
    ++files;
    std::ifstream in(entry.path());
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
      std::smatch m;
      if (!std::regex_search(line, m, include)) continue;
      ++includes;
      const int used = LayerOf(m[1]);
      EXPECT_GE(used, 0) << entry.path().string() << ":" << number << ": includes an unknown directory " << m[1];
      EXPECT_LE(used, own) << entry.path().string() << ":" << number << ": " << directory << " includes " << m[1]
                           << ", a layer above it";
    }
  }
  // The scan saw the tree (a wrong path would pass vacuously).
  EXPECT_GT(files, 150);
  EXPECT_GT(includes, 350);
}

}  // namespace
}  // namespace antenna
