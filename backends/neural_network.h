#pragma once
// The neural-network layer the deep CMEs (thesis ch. 6) and DQN (App. A.2) share: a ReLU MLP
// trained by Adam on minibatches, with no RL in it. Callers own their losses: they run Forward,
// compute dL/d(outputs) themselves (the RKHS loss of eq. 6.2, a TD error), hand it to Backward,
// and Step. Built on libtorch (Debian's libtorch-dev 1.13: autograd, Adam); the choice against a
// hand-written Eigen layer was measured (bench/neural_network_bench.cc, docs/findings.md "Chapter 6").
//
// Weights are drawn from the run's Rng, N(0, init_std²), biases 0 (Table 6.1), so a seed
// gives the same network on any build with the same libtorch. One intra-op thread: a run is
// then deterministic, and runs parallelise across `--jobs`.
#include <memory>
#include <string>
#include <vector>

#include "backends/base/params.h"
#include "backends/base/random.h"
#include "backends/kernel.h"

namespace cmerl {

struct NeuralNetworkOptions {
  int inputs = 0;
  // ReLU layers, input side first. Table 6.1's deep CME network (fig. 6.5): narrow and deep,
  // the last layer ψ wider than twice |C|.
  std::vector<int> hidden = {100, 200, 200, 200, 200, 200, 1000};
  // > 0: a linear layer of this width after the ReLU layers (DQN's Q-values); 0: the last ReLU
  // layer is the output (the deep CMEs, whose last weight layer W lives in the model).
  int linear_outputs = 0;
  double init_std = 0.1;  // Table 6.1: ψ weights N(0, 0.01)
  double learning_rate = 4e-4;
  double beta1 = 0.9, beta2 = 0.99;  // Table 6.1
  double epsilon = 1e-8;
  // float32 by default (the field's usual, 1.6× faster here); double for gradient checks.
  bool double_precision = false;
  bool IsValid(std::string* error) const;
};

class NeuralNetwork {
 public:
  virtual ~NeuralNetwork() = default;
  int outputs() const;
  virtual const NeuralNetworkOptions& options() const = 0;
  // Outputs (rows) of a minibatch (rows), remembered for the next Backward.
  virtual void Forward(const RowMatrix& inputs, RowMatrix* outputs) = 0;
  // Accumulates dL/dθ given dL/d(outputs) of the last Forward.
  virtual void Backward(const RowMatrix& output_gradient) = 0;
  // One Adam step on the accumulated gradient, then clears it.
  virtual void Step() = 0;
  // Outputs without remembering anything (planning, acting).
  virtual void Predict(const RowMatrix& inputs, RowMatrix* outputs) const = 0;
  // Every weight and bias, layer by layer, and the gradient accumulated in the same order.
  virtual Eigen::VectorXd Parameters() const = 0;
  virtual void SetParameters(const Eigen::VectorXd& theta) = 0;
  virtual Eigen::VectorXd Gradient() const = 0;
  // DQN's target network: the same architecture, these weights (not the Adam state).
  virtual std::unique_ptr<NeuralNetwork> Clone() const = 0;
};

// The ReLU widths a config lists as `model.hidden`; one line naming `owner` unless each entry is
// a whole number (the deep CMEs and DQN declare the key).
bool ReadHiddenWidths(const Params& model, const std::string& owner, std::vector<int>* out,
                      std::string* error);

// The libtorch version compiled in ("1.13.0"): part of a run's build fingerprint, since the
// networks' bits may differ between versions.
std::string TorchVersion();

// A network with fresh weights from `rng`; null with a message for invalid options, or when
// libtorch's module (libcmerl_torch.so, which the first call loads: neural_network.cc) is not
// found beside or above the program, nor at $CMERL_TORCH_MODULE.
std::unique_ptr<NeuralNetwork> CreateNeuralNetwork(const NeuralNetworkOptions& options, Rng& rng,
                                                   std::string* error);

// Adam (Kingma & Ba 2015) on one Eigen matrix whose rows may be updated sparsely: the deep CMEs'
// last layer W, whose rows join and leave with the compression set and of which TopNMax
// activates only some per minibatch (fig. 6.3). Moments of rows not updated stay as they are,
// as in torch's SparseAdam; the bias correction counts this optimiser's steps.
class RowSparseAdam {
 public:
  RowSparseAdam(double learning_rate, double beta1, double beta2, double epsilon)
      : lr_(learning_rate), beta1_(beta1), beta2_(beta2), epsilon_(epsilon) {}
  // Row rows[k] of `theta` steps along row k of `gradient` (|rows| × theta's columns).
  void Step(const std::vector<int>& rows, const RowMatrix& gradient, RowMatrix* theta);
  // Keeps the moments in step with theta's rows: appended rows start at zero; `keep` selects.
  void AppendRows(int count);
  void KeepRows(const std::vector<int>& keep);
  int steps() const { return steps_; }

 private:
  double lr_, beta1_, beta2_, epsilon_;
  int steps_ = 0;
  RowMatrix m_, v_;
};

}  // namespace cmerl
