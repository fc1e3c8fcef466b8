#include "data/dataset.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "data/mdps/mountain_car.h"

namespace cmerl {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("cmerl_dataset_" + name)).string();
}

Dataset Sample() {
  Dataset d(2);
  d.Append(Eigen::Vector2d(0.1, -0.2), 0, 0.5, Eigen::Vector2d(0.3, 1.0 / 3.0));
  d.Append(Eigen::Vector2d(M_PI, 1e-300), 2, 1.0, Eigen::Vector2d(-0.0, 12345.678901234567));
  return d;
}

TEST(Dataset, AppendAndRead) {
  const Dataset d = Sample();
  ASSERT_EQ(d.size(), 2);
  EXPECT_EQ(d.state_dim(), 2);
  EXPECT_EQ(d.state(1), Eigen::Vector2d(M_PI, 1e-300));
  EXPECT_EQ(d.next_state(0), Eigen::Vector2d(0.3, 1.0 / 3.0));
  EXPECT_EQ(d.actions()[1], 2);
  EXPECT_EQ(d.rewards()[0], 0.5);
  EXPECT_EQ(d.States().row(1), Eigen::RowVector2d(M_PI, 1e-300));
  MountainCarOptions o;
  MountainCar mdp(o);
  const RowMatrix sa = d.StateActions(mdp);
  EXPECT_EQ(sa.cols(), 3);
  EXPECT_EQ(sa(0, 2), -1.0);  // action index 0 is force −1
  EXPECT_EQ(sa(1, 2), 1.0);
}

TEST(Dataset, SaveThenLoadIsExact) {
  const Dataset d = Sample();
  const std::string path = TempPath("roundtrip.csv");
  std::string error;
  ASSERT_TRUE(d.Save(path, &error)) << error;
  Dataset back;
  ASSERT_TRUE(Dataset::Load(path, 3, &back, &error)) << error;
  ASSERT_EQ(back.size(), d.size());
  EXPECT_EQ(back.States(), d.States());
  EXPECT_EQ(back.NextStates(), d.NextStates());
  EXPECT_EQ(back.actions(), d.actions());
  EXPECT_EQ(back.rewards(), d.rewards());
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "s0,s1,a,r,s'0,s'1");
  std::remove(path.c_str());
}

void ExpectLoadFails(const std::string& body, const std::string& message) {
  const std::string path = TempPath("bad.csv");
  std::ofstream(path) << "s0,s1,a,r,s'0,s'1\n" << body;
  Dataset d;
  std::string error;
  EXPECT_FALSE(Dataset::Load(path, 3, &d, &error));
  EXPECT_NE(error.find(message), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << "one line: " << error;
  std::remove(path.c_str());
}

TEST(Dataset, LoadRejectsNaNInfMalformedAndBadActions) {
  ExpectLoadFails("0.1,0.2,1,0.5,0.3,0.4\n0.1,nan,1,0.5,0.3,0.4\n", ":3: non-finite value");
  ExpectLoadFails("0.1,0.2,1,inf,0.3,0.4\n", ":2: non-finite value");
  ExpectLoadFails("0.1,0.2,1,0.5,0.3\n", ":2: expected 6 values, got 5");
  ExpectLoadFails("0.1,abc,1,0.5,0.3,0.4\n", "not a number 'abc'");
  ExpectLoadFails("0.1,0.2,3,0.5,0.3,0.4\n", "action index out of range");
  ExpectLoadFails("0.1,0.2,1.5,0.5,0.3,0.4\n", "action index out of range");
}

TEST(Dataset, LoadMissingFileFails) {
  Dataset d;
  std::string error;
  EXPECT_FALSE(Dataset::Load("/nonexistent/data.csv", 3, &d, &error));
  EXPECT_NE(error.find("cannot read dataset"), std::string::npos);
}

// A device would be read without end (one line that never finishes): refused before reading.
TEST(Dataset, LoadRefusesWhatIsNotARegularFile) {
  Dataset d;
  std::string error;
  EXPECT_FALSE(Dataset::Load("/dev/zero", 3, &d, &error));
  EXPECT_NE(error.find("not a regular file"), std::string::npos) << error;
}

}  // namespace
}  // namespace cmerl
