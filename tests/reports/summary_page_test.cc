// The summary page's two numbers that are not copied from the aggregates: the samples to the
// line (the first iteration whose seed mean reaches it) and DQN's ratio over each method.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "data/atomic_file.h"
#include "reports/summary_page.h"

namespace cmerl {
namespace {

namespace fs = std::filesystem;

TEST(SamplesToReach, TheFirstIterationAtOrAboveTheLine) {
  EXPECT_EQ(SamplesToReach({200, 400, 600}, {10, 40, 30}, 40), 400);
  EXPECT_EQ(SamplesToReach({200, 400, 600}, {10, 39.9, 30}, 40), -1);
}

TEST(SummaryPage, GivesDqnsSamplesOverEachMethodsAndSaysWhenALineIsNotReached) {
  const fs::path root = fs::temp_directory_path() / "cmerl_summary_page_test";
  fs::remove_all(root);
  const fs::path exp = root / "results" / "fig7_x", reports = root / "reports";
  fs::create_directories(exp);
  fs::create_directories(reports / "data");
  std::ofstream(exp / "experiment.json")
      << R"({"id": "fig7_x", "title": "Task", "thesis_figure": "7.9", "reference_return": 40,
            "comparison": true, "runs": [{"name": "ccme", "label": "CCME"},
            {"name": "ks", "label": "KS"}, {"name": "dqn", "label": "DQN"}]})";
  const std::string header =
      "iteration,samples,seeds,mean,t_lower,t_upper,iqm,iqm_lower,iqm_upper,iteration_seconds\n";
  std::ofstream(reports / "data" / "fig7_x_ccme.csv")
      << header << "1,200,5,20,18,22,20,18,22,1\n2,400,5,41,39,43,41,39,43,3\n";
  std::ofstream(reports / "data" / "fig7_x_ccme_seeds.csv")  // two seeds: their range, no interval
      << "iteration,seed_1,seed_2\n1,19,21\n2,40,42\n";
  std::ofstream(reports / "data" / "fig7_x_ks.csv")
      << header << "1,200,5,20,18,22,20,18,22,1\n2,400,5,30,28,32,30,28,32,1\n";
  std::ofstream(reports / "data" / "fig7_x_dqn.csv")
      << header << "1,400,5,20,18,22,20,18,22,1\n2,800,5,40,38,42,40,38,42,1\n";
  std::string error;
  ASSERT_TRUE(WriteSummaryPage({exp.string()}, reports.string(), &error)) << error;
  const std::string html = ReadFileText(reports / "summary.html");
  EXPECT_NE(html.find("<td>CCME</td><td>41.00 (seeds 40.00 … 42.00) (2 seeds) at 400</td><td>400</td>"
                      "<td>2</td><td>2.00×</td>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<td>KS</td><td>30.00 at 400</td><td>not reached</td>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<td>DQN</td><td>40.00 at 800</td><td>800</td>"),
            std::string::npos)
      << html;
  fs::remove_all(root);
}

}  // namespace
}  // namespace cmerl
