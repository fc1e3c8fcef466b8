// The layers include only themselves and the layers before them:
//   backends/base < backends < data < algorithms < reports
//     < pipelines/run < pipelines/reproduce, pipelines/golden < pipelines/studies < pipelines/cli
// A folder belongs to the longest layer path it starts with. Two layers of the same rank are
// siblings and include neither each other. Every #include "layer/…" of every source file is
// checked, so an upward include fails here instead of in review.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>

namespace {

namespace fs = std::filesystem;

const std::map<std::string, int>& Ranks() {
  static const std::map<std::string, int> rank = {
      {"backends/base", 0},      {"backends", 1},          {"data", 2},
      {"algorithms", 3},         {"reports", 4},           {"pipelines/run", 5},
      {"pipelines/reproduce", 6}, {"pipelines/golden", 6}, {"pipelines/studies", 7},
      {"pipelines/cli", 8}};
  return rank;
}

// The layer `path` (relative to the sources, e.g. "pipelines/run/config.h") lives in: the
// longest layer path it starts with; empty for none.
std::string LayerOf(const std::string& path) {
  std::string best;
  for (const auto& [layer, rank] : Ranks())
    if (path.rfind(layer + "/", 0) == 0 && layer.size() > best.size()) best = layer;
  return best;
}

TEST(Layering, EveryFolderOfThePipelinesIsALayer) {
  // A new folder or file directly under pipelines/ would belong to no layer, and go unchecked.
  for (const auto& e : fs::directory_iterator(fs::path(CMERL_SOURCE_DIR) / "pipelines")) {
    const std::string name = "pipelines/" + e.path().filename().string();
    if (e.is_directory() && name != "pipelines/experiments") {
      EXPECT_FALSE(LayerOf(name + "/x.h").empty()) << name << ": rank it in this test";
    }
    const std::string ext = e.path().extension();
    EXPECT_TRUE(ext != ".h" && ext != ".cc") << name << ": a source outside every layer";
  }
}

TEST(Layering, NoIncludeRunsUpwardOrSideways) {
  const std::regex include(R"(^\s*#\s*include\s*"([a-z_]+/[a-z_/]+\.h)\")");
  int files = 0, includes = 0;
  for (const char* top : {"backends", "data", "algorithms", "reports", "pipelines"})
    for (const auto& entry : fs::recursive_directory_iterator(fs::path(CMERL_SOURCE_DIR) / top)) {
      const std::string ext = entry.path().extension();
      if (ext != ".h" && ext != ".cc") continue;
      ++files;
      const std::string path = fs::relative(entry.path(), CMERL_SOURCE_DIR).string();
      const std::string own = LayerOf(path);
      ASSERT_FALSE(own.empty()) << path;
      std::ifstream in(entry.path());
      int line_number = 0;
      for (std::string line; std::getline(in, line);) {
        ++line_number;
        std::smatch m;
        if (!std::regex_search(line, m, include)) continue;
        const std::string theirs = LayerOf(m[1]);
        if (theirs.empty()) continue;  // a generated header, e.g. "version.h"
        ++includes;
        const int a = Ranks().at(own), b = Ranks().at(theirs);
        EXPECT_TRUE(b < a || theirs == own)
            << path << ":" << line_number << " includes " << m[1] << " (" << theirs << ", rank "
            << b << ") from " << own << " (rank " << a << ")";
      }
    }
  EXPECT_GT(files, 50);      // the walk found the sources
  EXPECT_GT(includes, 200);  // and their includes
}

TEST(Layering, LayerOfTakesTheLongestPath) {
  EXPECT_EQ(LayerOf("backends/base/params.h"), "backends/base");
  EXPECT_EQ(LayerOf("backends/kernel.h"), "backends");
  EXPECT_EQ(LayerOf("pipelines/reproduce/dag.h"), "pipelines/reproduce");
  EXPECT_EQ(LayerOf("pipelines/main.cc"), "");
  EXPECT_EQ(LayerOf("backendsx/kernel.h"), "");
}

}  // namespace
