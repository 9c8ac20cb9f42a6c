// rostest (determinism.test): two training runs with the same seeds, side by side (one trainer_node
// over processes, one TrainerNodelet in its worker's nodelet manager), write identical
// progress.csv files but for the wall-time columns (elapsed_s, env_steps_per_s, t_*_s): the
// observation reads the action the sim applied from the state itself, so no message race enters
// the data.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <vector>

#include "wait_for.h"

namespace {
using humanoid_skills::test_util::waitFor;

std::vector<std::vector<std::string>> readCsv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream f(path);
  for (std::string line; std::getline(f, line);) {
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

bool wallTime(const std::string& column) {
  return column == "elapsed_s" || column == "env_steps_per_s" || column.rfind("t_", 0) == 0;
}
}  // namespace

TEST(Determinism, SameSeedsSameProgressCsv) {
  ros::NodeHandle pnh("~");
  std::string a, b;
  ASSERT_TRUE(pnh.getParam("run_a", a));
  ASSERT_TRUE(pnh.getParam("run_b", b));
  std::mutex m;
  // Both runs end (2 iterations) with their final save.
  ASSERT_TRUE(waitFor(m, [&] {
    return std::filesystem::exists(a + "/state.pt") && std::filesystem::exists(b + "/state.pt") &&
           readCsv(a + "/progress.csv").size() == 3 && readCsv(b + "/progress.csv").size() == 3;
  }, 200.0, 0.2)) << "the two runs did not both finish 2 iterations";
  const auto ra = readCsv(a + "/progress.csv"), rb = readCsv(b + "/progress.csv");
  ASSERT_EQ(ra[0], rb[0]) << "different columns";
  int compared = 0;
  for (std::size_t r = 1; r < ra.size(); ++r) {
    ASSERT_EQ(ra[r].size(), ra[0].size());
    ASSERT_EQ(rb[r].size(), ra[0].size());
    for (std::size_t c = 0; c < ra[0].size(); ++c) {
      if (wallTime(ra[0][c])) continue;
      EXPECT_EQ(ra[r][c], rb[r][c]) << "iteration row " << r << ", column " << ra[0][c];
      ++compared;
    }
  }
  // The loss columns are among those compared and are numbers (the update ran).
  const auto loss = std::find(ra[0].begin(), ra[0].end(), "loss") - ra[0].begin();
  ASSERT_LT(static_cast<std::size_t>(loss), ra[0].size());
  EXPECT_NE(ra[2][loss], "nan");
  EXPECT_GE(compared, 2 * 15);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "determinism_test");
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
