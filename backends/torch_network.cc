// The libtorch implementation of backends/neural_network.h, the one file that includes torch. It
// is built as its own module, libcmerl_torch.so, which CreateNeuralNetwork loads the first time a
// network is made (neural_network.cc): linked into cmerl, libtorch's 286 shared libraries and its
// static initialisers made `cmerl --version` take 650 ms of CPU (13 ms without them).
#include <torch/torch.h>

#include <cmath>
#include <cstdlib>
#include <cstring>

#include "backends/neural_network.h"

namespace cmerl {

namespace {

class TorchNetwork final : public NeuralNetwork {
 public:
  TorchNetwork(const NeuralNetworkOptions& options, Rng* rng) : options_(options) {
    torch::set_num_threads(1);  // deterministic; runs parallelise across --jobs instead
    at::globalContext().setFlushDenormal(true);
    dtype_ = options.double_precision ? torch::kDouble : torch::kFloat;
    std::vector<int> widths = options.hidden;
    if (options.linear_outputs > 0) widths.push_back(options.linear_outputs);
    int in = options.inputs;
    for (int out : widths) {
      torch::Tensor w = torch::zeros({out, in}, torch::kDouble);
      if (rng) {
        auto a = w.accessor<double, 2>();
        for (int i = 0; i < out; ++i)
          for (int j = 0; j < in; ++j) a[i][j] = options.init_std * StandardNormal(*rng);
      }
      params_.push_back(w.to(dtype_).requires_grad_());
      params_.push_back(torch::zeros({out}, dtype_).requires_grad_());
      in = out;
    }
    MakeOptimiser();
  }

  const NeuralNetworkOptions& options() const override { return options_; }

  void Forward(const RowMatrix& inputs, RowMatrix* outputs) override {
    last_output_ = Run(ToTensor(inputs));
    *outputs = ToEigen(last_output_);
  }

  void Backward(const RowMatrix& output_gradient) override {
    last_output_.backward(ToTensor(output_gradient));
    last_output_ = torch::Tensor();
  }

  void Step() override {
    adam_->step();
    adam_->zero_grad();
  }

  void Predict(const RowMatrix& inputs, RowMatrix* outputs) const override {
    torch::NoGradGuard no_grad;
    *outputs = ToEigen(Run(ToTensor(inputs)));
  }

  Eigen::VectorXd Parameters() const override { return Flatten(false); }
  Eigen::VectorXd Gradient() const override { return Flatten(true); }

  void SetParameters(const Eigen::VectorXd& theta) override {
    torch::NoGradGuard no_grad;
    Eigen::Index at = 0;
    for (auto& p : params_) {
      const int64_t n = p.numel();
      torch::Tensor src =
          torch::from_blob(const_cast<double*>(theta.data() + at), {n}, torch::kDouble);
      p.copy_(src.view(p.sizes()).to(dtype_));
      at += n;
    }
  }

  std::unique_ptr<NeuralNetwork> Clone() const override {
    auto copy = std::make_unique<TorchNetwork>(options_, nullptr);
    copy->SetParameters(Parameters());
    return copy;
  }

 private:
  void MakeOptimiser() {
    adam_ = std::make_unique<torch::optim::Adam>(
        params_, torch::optim::AdamOptions(options_.learning_rate)
                     .betas({options_.beta1, options_.beta2})
                     .eps(options_.epsilon));
  }

  torch::Tensor Run(torch::Tensor x) const {
    const size_t layers = params_.size() / 2;
    for (size_t l = 0; l < layers; ++l) {
      x = torch::nn::functional::linear(x, params_[2 * l], params_[2 * l + 1]);
      const bool linear_head = options_.linear_outputs > 0 && l + 1 == layers;
      if (!linear_head) x = torch::relu(x);
    }
    return x;
  }

  torch::Tensor ToTensor(const RowMatrix& m) const {
    return torch::from_blob(const_cast<double*>(m.data()), {m.rows(), m.cols()}, torch::kDouble)
        .to(dtype_, /*non_blocking=*/false, /*copy=*/true);  // autograd keeps it past `m`
  }

  static RowMatrix ToEigen(const torch::Tensor& t) {
    const torch::Tensor d = t.detach().to(torch::kDouble).contiguous();
    RowMatrix m(d.size(0), d.size(1));
    std::memcpy(m.data(), d.data_ptr<double>(), sizeof(double) * m.size());
    return m;
  }

  Eigen::VectorXd Flatten(bool gradient) const {
    int64_t total = 0;
    for (const auto& p : params_) total += p.numel();
    Eigen::VectorXd out = Eigen::VectorXd::Zero(total);
    int64_t at = 0;
    for (const auto& p : params_) {
      const torch::Tensor src = gradient ? p.grad() : p;
      if (src.defined()) {
        const torch::Tensor d = src.detach().to(torch::kDouble).contiguous().view({-1});
        std::memcpy(out.data() + at, d.data_ptr<double>(), sizeof(double) * p.numel());
      }
      at += p.numel();
    }
    return out;
  }

  NeuralNetworkOptions options_;
  torch::Dtype dtype_;
  std::vector<torch::Tensor> params_;  // weight, bias per layer
  std::unique_ptr<torch::optim::Adam> adam_;
  torch::Tensor last_output_;
};

}  // namespace

}  // namespace cmerl

// The module's one entry point, looked up by name (neural_network.cc); options are valid.
extern "C" [[gnu::visibility("default")]] cmerl::NeuralNetwork* cmerl_create_torch_network(
    const cmerl::NeuralNetworkOptions& options, cmerl::Rng* rng) {
  return new cmerl::TorchNetwork(options, rng);
}
