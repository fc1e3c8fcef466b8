// Where the binaries find experiments and reference data without a compiled-in path
// (pipelines/run/data_root.h): $CMERL_DATA_DIR, else the nearest share/cmerl above the binary,
// which in the build tree is a link to the sources.
#include "pipelines/run/data_root.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

namespace cmerl {
namespace {

namespace fs = std::filesystem;

TEST(DataRoot, TheBuildTreesShareLinksToTheSources) {
  unsetenv("CMERL_DATA_DIR");
  const std::string root = DataRoot();
  ASSERT_FALSE(root.empty());
  EXPECT_EQ(fs::path(root).filename(), "cmerl");
  EXPECT_EQ(fs::canonical(root), fs::canonical(CMERL_SOURCE_DIR));
}

TEST(DataRoot, TheEnvironmentOverridesAndRelativePathsResolveFromTheRoot) {
  const fs::path cwd = fs::current_path();
  const fs::path elsewhere = fs::temp_directory_path() / "cmerl_data_root_test";
  fs::create_directories(elsewhere);
  fs::current_path(elsewhere);
  const std::string data = "data/reference/offline/cart_pole_ks_800.csv";
  EXPECT_EQ(fs::canonical(ResolveDataPath(data)),
            fs::canonical(fs::path(CMERL_SOURCE_DIR) / data));
  EXPECT_EQ(ResolveDataPath("/abs/file.csv"), "/abs/file.csv");
  setenv("CMERL_DATA_DIR", "/some/where", 1);
  EXPECT_EQ(DataRoot(), "/some/where");
  EXPECT_EQ(ResolveDataPath(data), "/some/where/" + data);
  unsetenv("CMERL_DATA_DIR");
  fs::current_path(cwd);
  fs::remove_all(elsewhere);
}

}  // namespace
}  // namespace cmerl
