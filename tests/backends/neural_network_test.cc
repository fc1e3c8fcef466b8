// The network layer against independent references: its gradient against central differences
// of the loss it was given, Adam's first step against its closed form, and the row-sparse Adam
// against the dense update on the rows it touches.
#include "backends/neural_network.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cmerl {
namespace {

RowMatrix Random(int rows, int cols, Rng& rng) {
  RowMatrix m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = StandardNormal(rng);
  return m;
}

NeuralNetworkOptions Small(int linear_outputs) {
  NeuralNetworkOptions o;
  o.inputs = 3;
  o.hidden = {6, 5};
  o.linear_outputs = linear_outputs;
  o.init_std = 0.7;  // large enough that few ReLUs sit near their kink
  o.double_precision = true;
  return o;
}

// ℓ(θ) = Σ C ⊙ f_θ(X): Backward(C) must give dℓ/dθ, which central differences approximate to
// O(h²) wherever no ReLU input crosses zero within h.
void ExpectGradientMatchesFiniteDifferences(int linear_outputs) {
  Rng rng(11);
  std::string error;
  auto net = CreateNeuralNetwork(Small(linear_outputs), rng, &error);
  ASSERT_TRUE(net) << error;
  const RowMatrix X = Random(4, 3, rng);
  RowMatrix out;
  net->Forward(X, &out);
  ASSERT_EQ(out.cols(), net->outputs());
  const RowMatrix C = Random(4, static_cast<int>(out.cols()), rng);
  net->Backward(C);
  const Eigen::VectorXd grad = net->Gradient();
  const Eigen::VectorXd theta = net->Parameters();
  const auto loss = [&](const Eigen::VectorXd& t) {
    net->SetParameters(t);
    RowMatrix f;
    net->Predict(X, &f);
    return (C.array() * f.array()).sum();
  };
  const double h = 1e-6;
  for (Eigen::Index k = 0; k < theta.size(); ++k) {
    Eigen::VectorXd plus = theta, minus = theta;
    plus[k] += h;
    minus[k] -= h;
    const double fd = (loss(plus) - loss(minus)) / (2 * h);
    EXPECT_NEAR(grad[k], fd, 1e-6 * (1.0 + std::abs(fd))) << "parameter " << k;
  }
}

TEST(NeuralNetworkTest, GradientMatchesFiniteDifferencesWithALinearHead) {
  ExpectGradientMatchesFiniteDifferences(2);
}

TEST(NeuralNetworkTest, GradientMatchesFiniteDifferencesWithAReluOutput) {
  ExpectGradientMatchesFiniteDifferences(0);
}

// Adam's first step: m̂ = g, v̂ = g², so θ₁ = θ₀ − α g / (|g| + ε).
TEST(NeuralNetworkTest, FirstAdamStepIsItsClosedForm) {
  Rng rng(2);
  std::string error;
  NeuralNetworkOptions o = Small(2);
  o.learning_rate = 1e-3;
  auto net = CreateNeuralNetwork(o, rng, &error);
  ASSERT_TRUE(net) << error;
  RowMatrix out;
  net->Forward(Random(5, 3, rng), &out);
  net->Backward(Random(5, 2, rng));
  const Eigen::VectorXd theta = net->Parameters(), g = net->Gradient();
  net->Step();
  const Eigen::VectorXd expected =
      theta.array() - o.learning_rate * g.array() / (g.array().abs() + o.epsilon);
  EXPECT_LT((net->Parameters() - expected).lpNorm<Eigen::Infinity>(), 1e-12);
  EXPECT_EQ(net->Gradient().lpNorm<Eigen::Infinity>(), 0.0);  // cleared for the next minibatch
}

TEST(NeuralNetworkTest, SameSeedSameNetworkAndCloneAgrees) {
  std::string error;
  Rng a(5), b(5);
  auto n1 = CreateNeuralNetwork(Small(2), a, &error);
  auto n2 = CreateNeuralNetwork(Small(2), b, &error);
  ASSERT_TRUE(n1 && n2) << error;
  EXPECT_EQ(n1->Parameters(), n2->Parameters());
  auto clone = n1->Clone();
  const RowMatrix X = Random(3, 3, a);
  RowMatrix y1, y2;
  n1->Predict(X, &y1);
  clone->Predict(X, &y2);
  EXPECT_EQ(y1, y2);
  // Single precision gives the same function to float accuracy.
  NeuralNetworkOptions f = Small(2);
  f.double_precision = false;
  Rng c(5);
  auto n3 = CreateNeuralNetwork(f, c, &error);
  RowMatrix y3;
  n3->Predict(X, &y3);
  EXPECT_LT((y3 - y1).lpNorm<Eigen::Infinity>(), 1e-5 * (1.0 + y1.lpNorm<Eigen::Infinity>()));
}

TEST(NeuralNetworkTest, InvalidOptionsAreOneLine) {
  Rng rng(1);
  std::string error;
  NeuralNetworkOptions o = Small(0);
  o.hidden = {4, 0};
  EXPECT_FALSE(CreateNeuralNetwork(o, rng, &error));
  EXPECT_NE(error.find("hidden width"), std::string::npos) << error;
  o = Small(0);
  o.beta2 = 1.0;
  EXPECT_FALSE(CreateNeuralNetwork(o, rng, &error));
  EXPECT_NE(error.find("betas"), std::string::npos) << error;
}

// Rows outside the step are untouched and keep their moments; touched rows follow the dense
// Adam recursion computed here by hand, across appended and removed rows.
TEST(RowSparseAdamTest, MatchesDenseAdamOnTheRowsItTouches) {
  Rng rng(3);
  const double lr = 0.01, b1 = 0.9, b2 = 0.99, eps = 1e-8;
  RowSparseAdam adam(lr, b1, b2, eps);
  RowMatrix theta = Random(4, 3, rng);
  adam.AppendRows(4);
  RowMatrix m = RowMatrix::Zero(4, 3), v = RowMatrix::Zero(4, 3), ref = theta;
  int t = 0;
  auto step = [&](const std::vector<int>& rows) {
    const RowMatrix g = Random(static_cast<int>(rows.size()), 3, rng);
    adam.Step(rows, g, &theta);
    ++t;
    for (size_t k = 0; k < rows.size(); ++k) {
      const int r = rows[k];
      m.row(r) = b1 * m.row(r) + (1 - b1) * g.row(k);
      v.row(r) = b2 * v.row(r) + (1 - b2) * g.row(k).cwiseAbs2();
      const Eigen::ArrayXXd mh = m.row(r).array() / (1 - std::pow(b1, t));
      const Eigen::ArrayXXd vh = v.row(r).array() / (1 - std::pow(b2, t));
      ref.row(r).array() -= lr * mh / (vh.sqrt() + eps);
    }
  };
  step({0, 2});
  step({1, 2, 3});
  EXPECT_EQ(theta.row(0), ref.row(0));
  // Drop row 1, append one: moments follow the rows.
  adam.KeepRows({0, 2, 3});
  theta = RowMatrix(theta({0, 2, 3}, Eigen::all));
  ref = RowMatrix(ref({0, 2, 3}, Eigen::all));
  m = RowMatrix(m({0, 2, 3}, Eigen::all));
  v = RowMatrix(v({0, 2, 3}, Eigen::all));
  adam.AppendRows(1);
  theta.conservativeResize(4, 3);
  theta.row(3).setConstant(0.5);
  ref.conservativeResize(4, 3);
  ref.row(3).setConstant(0.5);
  m.conservativeResize(4, 3);
  m.row(3).setZero();
  v.conservativeResize(4, 3);
  v.row(3).setZero();
  step({1, 3});
  EXPECT_LT((theta - ref).lpNorm<Eigen::Infinity>(), 1e-14);
}

}  // namespace
}  // namespace cmerl
