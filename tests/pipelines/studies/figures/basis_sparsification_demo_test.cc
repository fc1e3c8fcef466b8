// Figure A.1's pipeline on a small mountain-car problem. Two identities it must keep whatever
// the data: sparsifying the dense embedding to its own size chooses all of its centres, so its
// backfitted error is the dense embedding's; and regression MP to the dense size is the dense
// embedding's own pursuit.
#include <gtest/gtest.h>

#include <cmath>

#include "pipelines/studies/figures/basis_sparsification_demo.h"

namespace cmerl {
namespace {

TEST(BasisSparsification, AtTheDenseSizeBothPursuitsGiveTheDenseEmbeddingsError) {
  // Kernel smoothing collects (cheaper than CCME; the pipeline takes any run's data).
  SparsificationTask task{"mountain car", "fig3_1", "ks", {5, 20, 40}, 40};
  BasisSparsificationOptions o;
  o.sets = 2;
  o.train = 200;
  o.collect_iterations = 2;  // 400 transitions: 200 train, 200 test
  o.cholesky_rank = 40;
  SparsificationErrors e;
  std::string error;
  ASSERT_TRUE(RunBasisSparsification(task, o, &e, &error)) << error;
  EXPECT_EQ(e.samples, 400);
  EXPECT_GT(e.bandwidth, 0.0);
  ASSERT_EQ(e.dense.size(), 2u);
  for (int set = 0; set < 2; ++set) {
    for (size_t k = 0; k < task.sizes.size(); ++k) {
      EXPECT_TRUE(std::isfinite(e.regression[k][set]) && e.regression[k][set] > 0.0);
      EXPECT_TRUE(std::isfinite(e.rkhs_norm[k][set]) && e.rkhs_norm[k][set] > 0.0);
    }
    EXPECT_NEAR(e.regression[2][set], e.dense[set], 1e-9 * e.dense[set]);
    EXPECT_NEAR(e.rkhs_norm[2][set], e.dense[set], 1e-6 * e.dense[set]);
    // Fewer centres than the dense embedding's fit the test data worse here.
    EXPECT_GT(e.rkhs_norm[0][set], e.dense[set]);
  }
}

TEST(BasisSparsification, ASizeAboveTheTrainingSetIsOneLine) {
  SparsificationTask task{"mountain car", "fig5_1", "ccme", {5, 300}, 40};
  BasisSparsificationOptions o;
  o.sets = 1;
  o.train = 200;
  o.collect_iterations = 2;
  SparsificationErrors e;
  std::string error;
  EXPECT_FALSE(RunBasisSparsification(task, o, &e, &error));
  EXPECT_NE(error.find("every |B| and the dense size <= train (200)"), std::string::npos) << error;
}

}  // namespace
}  // namespace cmerl
