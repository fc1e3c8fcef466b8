// TopNMax against brute force (sort, softmax) and its backward pass against central differences.
#include "algorithms/models/deep_cme/top_n_max.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace cmerl {
namespace {

Eigen::VectorXd Dense(const TopNMaxResult& r, int m) {
  Eigen::VectorXd a = Eigen::VectorXd::Zero(m);
  for (size_t k = 0; k < r.index.size(); ++k) a[r.index[k]] = r.probability[k];
  return a;
}

const Eigen::VectorXd kLogits = (Eigen::VectorXd(7) << 0.3, -1.2, 2.5, 0.9, 2.4, -0.1, 1.7).finished();

TEST(TopNMaxTest, KeepsTheNLargestAsASoftmaxOverThem) {
  const TopNMaxResult r = TopNMax(kLogits, 3);
  EXPECT_EQ(r.index, (std::vector<int>{2, 4, 6}));
  const double z = std::exp(2.5) + std::exp(2.4) + std::exp(1.7);
  EXPECT_NEAR(r.probability[0], std::exp(2.5) / z, 1e-15);
  EXPECT_NEAR(r.probability[1], std::exp(2.4) / z, 1e-15);
  EXPECT_NEAR(r.probability[2], std::exp(1.7) / z, 1e-15);
}

TEST(TopNMaxTest, NAtLeastTheLengthIsTheSoftmax) {
  const Eigen::VectorXd a = Dense(TopNMax(kLogits, 50), 7);
  const Eigen::VectorXd e = kLogits.array().exp();
  EXPECT_LT((a - e / e.sum()).lpNorm<Eigen::Infinity>(), 1e-15);
  EXPECT_NEAR(a.sum(), 1.0, 1e-15);
  // Huge logits do not overflow.
  const Eigen::VectorXd big = Dense(TopNMax(kLogits * 1000.0, 7), 7);
  EXPECT_TRUE(big.allFinite());
  EXPECT_NEAR(big[2], 1.0, 1e-12);
}

TEST(TopNMaxTest, TiesGoToTheLowerIndex) {
  const Eigen::VectorXd tied = Eigen::VectorXd::Constant(5, 1.0);
  EXPECT_EQ(TopNMax(tied, 2).index, (std::vector<int>{0, 1}));
}

// On longer rows with many ties (logits on a coarse grid): the kept indices, in order, and the
// probabilities' bits equal a full stable sort's first N followed by the same softmax, for N
// below, at and above the length.
TEST(TopNMaxTest, EqualsAFullSortBitForBitOnTiedRows) {
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> grid(-8, 8);
  for (int m : {1, 37, 500}) {
    Eigen::VectorXd logits(m);
    for (int i = 0; i < m; ++i) logits[i] = 0.25 * grid(rng);
    for (int n : {1, 5, 40, m, m + 3}) {
      std::vector<int> order(m);
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return logits[a] > logits[b]; });
      order.resize(std::min(n, m));
      Eigen::VectorXd p(order.size());
      for (size_t k = 0; k < order.size(); ++k) p[k] = std::exp(logits[order[k]] - logits[order[0]]);
      p /= p.sum();
      const TopNMaxResult r = TopNMax(logits, n);
      EXPECT_EQ(r.index, order) << "m " << m << ", n " << n;
      EXPECT_TRUE(r.probability == p) << "m " << m << ", n " << n;
    }
  }
}

// d(gᵀα)/dh by central differences: the kept logits match the backward pass, the others get
// exactly zero (a perturbation of h that keeps the top set does not move α).
TEST(TopNMaxTest, BackwardMatchesFiniteDifferencesAndIsSparse) {
  const Eigen::VectorXd g = (Eigen::VectorXd(7) << 0.5, -2.0, 1.5, 0.25, -0.75, 3.0, 1.0).finished();
  const TopNMaxResult r = TopNMax(kLogits, 4);
  const Eigen::VectorXd kept_g = g(r.index);
  const Eigen::VectorXd back = TopNMaxBackward(r, kept_g);
  Eigen::VectorXd dense_back = Eigen::VectorXd::Zero(7);
  dense_back(r.index) = back;
  const double h = 1e-6;
  for (int i = 0; i < 7; ++i) {
    Eigen::VectorXd p = kLogits, m = kLogits;
    p[i] += h;
    m[i] -= h;
    const double fd = (g.dot(Dense(TopNMax(p, 4), 7)) - g.dot(Dense(TopNMax(m, 4), 7))) / (2 * h);
    EXPECT_NEAR(dense_back[i], fd, 1e-8) << "logit " << i;
  }
  EXPECT_NEAR(back.sum(), 0.0, 1e-15);  // softmax is invariant to a shift of its logits
}

}  // namespace
}  // namespace cmerl
