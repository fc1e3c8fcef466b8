// One Adam step (forward, backward, update) of the deep CMEs' network (Table 6.1: ReLU widths
// {100, 200, 200, 200, 200, 200, 1000}, minibatch 20, then a 500-row last layer W) on a 3-D
// input: the libtorch layer (backends/neural_network.h) in float64 and float32, against a
// hand-written Eigen layer in float64 that exists only here, to decide the backend (the
// rule: libtorch unless Eigen is at least 3× faster).
// Work per step: 2B·P flops forward and 4B·P backward (P weights), and Adam reads θ, g, m, v
// and writes θ, m, v: 7 words per parameter.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "algorithms/models/deep_cme/top_n_max.h"
#include "backends/neural_network.h"
#include "backends/base/random.h"

namespace cmerl {
namespace {

const std::vector<int> kWidths = {3, 100, 200, 200, 200, 200, 200, 1000, 500};
constexpr int kBatch = 20;

double Weights() {
  double p = 0.0;
  for (size_t l = 0; l + 1 < kWidths.size(); ++l) p += kWidths[l] * kWidths[l + 1] + kWidths[l + 1];
  return p;
}

// The reference: the same network with its own forward, backward and Adam, no allocation in
// the loop.
class EigenNetwork {
 public:
  explicit EigenNetwork(Rng& rng) {
    for (size_t l = 0; l + 1 < kWidths.size(); ++l) {
      Eigen::MatrixXd w(kWidths[l + 1], kWidths[l]);
      for (Eigen::Index i = 0; i < w.size(); ++i) w.data()[i] = 0.1 * StandardNormal(rng);
      W_.push_back(w);
      b_.push_back(Eigen::VectorXd::Zero(kWidths[l + 1]));
      gW_.push_back(Eigen::MatrixXd::Zero(w.rows(), w.cols()));
      gb_.push_back(b_.back());
      mW_.push_back(gW_.back());
      vW_.push_back(gW_.back());
      mb_.push_back(b_.back());
      vb_.push_back(b_.back());
    }
    for (int w : kWidths) {
      H_.push_back(Eigen::MatrixXd::Zero(w, kBatch));
      G_.push_back(H_.back());
    }
  }

  void Step(const Eigen::MatrixXd& x, const Eigen::MatrixXd& output_gradient) {
    const size_t L = W_.size();
    H_[0] = x;
    for (size_t l = 0; l < L; ++l) {
      H_[l + 1].noalias() = W_[l] * H_[l];
      H_[l + 1].colwise() += b_[l];
      if (l + 1 < L) H_[l + 1] = H_[l + 1].cwiseMax(0.0);
    }
    G_[L] = output_gradient;
    ++t_;
    for (size_t l = L; l-- > 0;) {
      gW_[l].noalias() = G_[l + 1] * H_[l].transpose();
      gb_[l] = G_[l + 1].rowwise().sum();
      if (l > 0) {
        G_[l].noalias() = W_[l].transpose() * G_[l + 1];
        G_[l] = (H_[l].array() > 0.0).select(G_[l], 0.0);
      }
      Adam(W_[l].data(), mW_[l].data(), vW_[l].data(), gW_[l].data(), W_[l].size());
      Adam(b_[l].data(), mb_[l].data(), vb_[l].data(), gb_[l].data(), b_[l].size());
    }
  }

 private:
  void Adam(double* p, double* m, double* v, const double* g, Eigen::Index n) const {
    const double lr = 4e-4, b1 = 0.9, b2 = 0.99, eps = 1e-8;
    const double c1 = 1.0 / (1.0 - std::pow(b1, t_)), c2 = 1.0 / (1.0 - std::pow(b2, t_));
    for (Eigen::Index i = 0; i < n; ++i) {
      m[i] = b1 * m[i] + (1 - b1) * g[i];
      v[i] = b2 * v[i] + (1 - b2) * g[i] * g[i];
      p[i] -= lr * (m[i] * c1) / (std::sqrt(v[i] * c2) + eps);
    }
  }

  std::vector<Eigen::MatrixXd> W_, gW_, mW_, vW_, H_, G_;
  std::vector<Eigen::VectorXd> b_, gb_, mb_, vb_;
  int t_ = 0;
};

// Arg: 0 libtorch float64, 1 libtorch float32, 2 Eigen float64.
void BM_NetworkAdamStep(benchmark::State& state) {
  const int kind = static_cast<int>(state.range(0));
  Rng rng(1);
  RowMatrix x(kBatch, 3), grad(kBatch, 500);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = Uniform(rng, -1, 1);
  for (Eigen::Index i = 0; i < grad.size(); ++i) grad.data()[i] = 1e-3 * StandardNormal(rng);
  if (kind < 2) {
    NeuralNetworkOptions o;
    o.inputs = 3;
    o.hidden = {kWidths.begin() + 1, kWidths.end() - 1};
    o.linear_outputs = 500;
    o.double_precision = kind == 0;
    std::string error;
    auto net = CreateNeuralNetwork(o, rng, &error);
    RowMatrix out;
    for (auto _ : state) {
      net->Forward(x, &out);
      net->Backward(grad);
      net->Step();
    }
    state.SetLabel(kind == 0 ? "libtorch f64" : "libtorch f32");
  } else {
    EigenNetwork net(rng);
    const Eigen::MatrixXd xt = x.transpose(), gt = grad.transpose();
    for (auto _ : state) net.Step(xt, gt);
    state.SetLabel("Eigen f64");
  }
  const double P = Weights(), word = kind == 1 ? 4.0 : 8.0;
  state.counters["flops"] = 6.0 * kBatch * P;
  state.counters["bytes"] = 7.0 * word * P;
}
BENCHMARK(BM_NetworkAdamStep)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// TopNMax over one row of m logits (the deep CMEs' weights at a state-action: m = |C|), keeping
// N = range(1) (40: ACCME and DCCME-TopNMax; 0: all, DCCME's softmax). The rollouts ask for
// |A| × states rows per step.
void BM_TopNMax(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0));
  const int n = state.range(1) == 0 ? m : static_cast<int>(state.range(1));
  Rng rng(3);
  std::normal_distribution<double> normal;
  Eigen::VectorXd logits(m);
  for (int i = 0; i < m; ++i) logits[i] = normal(rng);
  for (auto _ : state) benchmark::DoNotOptimize(TopNMax(logits, n).probability.data());
}
BENCHMARK(BM_TopNMax)
    ->ArgsProduct({{500, 2000, 7000}, {40, 0}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace cmerl
