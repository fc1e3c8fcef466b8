#include "backends/neural_network.h"

#include <dlfcn.h>
#include <torch/version.h>  // TORCH_VERSION only: a macro, nothing to link

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <mutex>

#include "backends/base/image_path.h"

namespace cmerl {

namespace {

using TorchFactory = NeuralNetwork* (*)(const NeuralNetworkOptions&, Rng*);
constexpr char kModule[] = "libcmerl_torch.so";

// The networks' module (torch_network.cc), loaded once, on the first network: $CMERL_TORCH_MODULE
// when set, else the nearest libcmerl_torch.so beside or above the binary holding this code (the
// build tree's), or in <dir>/<libdir>/cmerl (an install's, <prefix>/lib/cmerl).
TorchFactory LoadTorchModule(std::string* error) {
  namespace fs = std::filesystem;
  static std::mutex mutex;
  static TorchFactory factory = nullptr;
  const std::lock_guard<std::mutex> lock(mutex);
  if (factory) return factory;
  std::vector<fs::path> candidates;
  const char* env = std::getenv("CMERL_TORCH_MODULE");
  if (env && *env) {
    candidates.push_back(env);
  } else {
    for (fs::path dir = ImagePath().parent_path(); !dir.empty(); dir = dir.parent_path()) {
      candidates.push_back(dir / kModule);
      candidates.push_back(dir / CMERL_INSTALL_LIBDIR / "cmerl" / kModule);
      if (dir == dir.root_path()) break;
    }
  }
  std::error_code ec;
  for (const fs::path& path : candidates) {
    if (!fs::is_regular_file(path, ec)) continue;
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle)
      factory = reinterpret_cast<TorchFactory>(dlsym(handle, "cmerl_create_torch_network"));
    if (factory) return factory;
    const char* why = dlerror();
    *error = "neural network: cannot load " + path.string() + ": " + (why ? why : "no entry point");
    return nullptr;
  }
  *error = env && *env ? "neural network: no file at $CMERL_TORCH_MODULE (" + std::string(env) + ")"
                       : std::string("neural network: no ") + kModule +
                             " beside or above this program; set CMERL_TORCH_MODULE to its path";
  return nullptr;
}

}  // namespace

bool NeuralNetworkOptions::IsValid(std::string* error) const {
  bool widths_ok = !hidden.empty();
  for (int w : hidden) widths_ok = widths_ok && w >= 1;
  if (inputs < 1 || !widths_ok || linear_outputs < 0) {
    *error = "neural network: inputs and every hidden width must be >= 1, linear_outputs >= 0";
    return false;
  }
  if (!(init_std >= 0.0) || !(learning_rate > 0.0) || !(beta1 >= 0.0 && beta1 < 1.0) ||
      !(beta2 >= 0.0 && beta2 < 1.0) || !(epsilon > 0.0)) {
    *error = "neural network: need init_std >= 0, learning_rate > 0, betas in [0, 1), epsilon > 0";
    return false;
  }
  return true;
}

bool ReadHiddenWidths(const Params& model, const std::string& owner, std::vector<int>* out,
                      std::string* error) {
  Eigen::VectorXd widths;
  if (!model.Get("hidden", &widths, error)) return false;
  out->clear();
  for (double w : widths) {
    if (w != std::floor(w)) {
      *error = owner + ": model.hidden must list whole widths";
      return false;
    }
    out->push_back(static_cast<int>(w));
  }
  return true;
}

int NeuralNetwork::outputs() const {
  return options().linear_outputs > 0 ? options().linear_outputs : options().hidden.back();
}

std::string TorchVersion() { return TORCH_VERSION; }  // the header's: nothing loaded

std::unique_ptr<NeuralNetwork> CreateNeuralNetwork(const NeuralNetworkOptions& options, Rng& rng,
                                                   std::string* error) {
  if (!options.IsValid(error)) return nullptr;
  const TorchFactory create = LoadTorchModule(error);
  if (!create) return nullptr;
  return std::unique_ptr<NeuralNetwork>(create(options, &rng));
}

void RowSparseAdam::AppendRows(int count) {
  const Eigen::Index cols = m_.cols();
  m_.conservativeResize(m_.rows() + count, cols);
  v_.conservativeResize(v_.rows() + count, cols);
  m_.bottomRows(count).setZero();
  v_.bottomRows(count).setZero();
}

void RowSparseAdam::KeepRows(const std::vector<int>& keep) {
  m_ = RowMatrix(m_(keep, Eigen::all));
  v_ = RowMatrix(v_(keep, Eigen::all));
}

void RowSparseAdam::Step(const std::vector<int>& rows, const RowMatrix& gradient,
                         RowMatrix* theta) {
  if (m_.cols() != theta->cols()) {  // first use: zero moments
    m_ = RowMatrix::Zero(theta->rows(), theta->cols());
    v_ = RowMatrix::Zero(theta->rows(), theta->cols());
  }
  if (m_.rows() != theta->rows()) std::abort();  // AppendRows/KeepRows not kept in step
  ++steps_;
  const double c1 = 1.0 / (1.0 - std::pow(beta1_, steps_));
  const double c2 = 1.0 / (1.0 - std::pow(beta2_, steps_));
  for (size_t k = 0; k < rows.size(); ++k) {
    const int r = rows[k];
    auto m = m_.row(r).array();
    auto v = v_.row(r).array();
    const auto g = gradient.row(static_cast<Eigen::Index>(k)).array();
    m = beta1_ * m + (1.0 - beta1_) * g;
    v = beta2_ * v + (1.0 - beta2_) * g.square();
    theta->row(r).array() -= lr_ * (m * c1) / ((v * c2).sqrt() + epsilon_);
  }
}

}  // namespace cmerl
