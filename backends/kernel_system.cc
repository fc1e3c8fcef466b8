#include "backends/kernel_system.h"

#include <lapacke.h>

#include <cmath>

#include "backends/base/capacity.h"
#include "backends/cholmod_system.h"
#include "backends/incomplete_cholesky.h"

namespace cmerl {

namespace {
constexpr KernelSystemType kAll[] = {KernelSystemType::kEigen, KernelSystemType::kLapack,
                                     KernelSystemType::kSchur, KernelSystemType::kCholmod,
                                     KernelSystemType::kIncompleteCholesky};
}  // namespace

std::string ToString(KernelSystemType type) {
  switch (type) {
    case KernelSystemType::kEigen: return "eigen";
    case KernelSystemType::kLapack: return "lapack";
    case KernelSystemType::kSchur: return "schur";
    case KernelSystemType::kCholmod: return "cholmod";
    case KernelSystemType::kIncompleteCholesky: return "incomplete_cholesky";
  }
  return "?";
}

bool IsCompiledIn(KernelSystemType type) {
  return type != KernelSystemType::kCholmod || kCholmodCompiledIn;
}

bool IsExact(KernelSystemType type) {
  return type != KernelSystemType::kCholmod && type != KernelSystemType::kIncompleteCholesky;
}

std::vector<std::string> KernelSystemNames() {
  std::vector<std::string> names;
  for (auto t : kAll)
    if (IsCompiledIn(t)) names.push_back(ToString(t));
  return names;
}

bool FromString(const std::string& name, KernelSystemType* type) {
  for (auto t : kAll) {
    if (name == ToString(t)) {
      *type = t;
      return true;
    }
  }
  return false;
}

bool KernelSystemOptions::IsValid(std::string* error) const {
  if (!(taper_radius > 0.0) || !std::isfinite(taper_radius)) {
    *error = "backend option taper_radius must be a finite number > 0, got " +
             FormatNumber(taper_radius);
    return false;
  }
  if (rank_cap < 1) {
    *error = "backend option rank_cap must be >= 1, got " + std::to_string(rank_cap);
    return false;
  }
  if (!(tolerance >= 0.0 && tolerance < 1.0)) {
    *error = "backend option tolerance must be in [0, 1), got " + FormatNumber(tolerance);
    return false;
  }
  return true;
}

ParamSpecs KernelSystemParamSpecs(KernelSystemType type) {
  const KernelSystemOptions d;
  switch (type) {
    case KernelSystemType::kCholmod:
      return {{.name = "taper_radius",
               .kind = ParamKind::kNumber,
               .fallback = {d.taper_radius},
               .lower = 0,
               .lower_open = true,
               .doc = "Wendland taper's support radius in units of σ_SA (larger: nearer the Gaussian, "
                      "denser factor)"}};
    case KernelSystemType::kIncompleteCholesky:
      return {{.name = "rank_cap",
               .kind = ParamKind::kInteger,
               .fallback = {double(d.rank_cap)},
               .lower = 1,
               .doc = "pivots at most (the rank of the approximation)"},
              {.name = "tolerance",
               .kind = ParamKind::kNumber,
               .fallback = {d.tolerance},
               .lower = 0,
               .upper = 1,
               .upper_open = true,
               .doc = "stop when the largest residual diagonal is <= tolerance * max diag K"}};
    default:
      return {};
  }
}

bool ReadKernelSystemOptions(const Params& p, KernelSystemOptions* o, std::string* error) {
  return p.Get("taper_radius", &o->taper_radius, error) &&
         p.Get("rank_cap", &o->rank_cap, error) && p.Get("tolerance", &o->tolerance, error) &&
         o->IsValid(error);
}

// --- the points path's defaults: dense blocks through the matrix path ---

bool KernelSystem::FactorKernel(const GaussianKernel& kernel, const RowMatrix& X, double ridge,
                                std::string* error) {
  kernel_ = kernel;
  points_ = X;
  RowMatrix g;
  GramMatrix(kernel, X, X, &g);  // symmetric: row- and column-major read alike
  return Factor(Eigen::Map<const Eigen::MatrixXd>(g.data(), g.rows(), g.cols()), ridge, error);
}

bool KernelSystem::AppendKernel(const RowMatrix& X_new, std::string* error) {
  RowMatrix b, d;
  GramMatrix(kernel_, points_, X_new, &b);
  GramMatrix(kernel_, X_new, X_new, &d);
  if (!Append(b, Eigen::Map<const Eigen::MatrixXd>(d.data(), d.rows(), d.cols()), error))
    return false;
  RowMatrix grown(points_.rows() + X_new.rows(), points_.cols());
  grown << points_, X_new;
  points_ = std::move(grown);
  return true;
}

bool KernelSystem::AppendKernelSolving(const RowMatrix& X_new, Eigen::MatrixXd* solved,
                                       std::string* error) {
  SolveKernel(X_new, solved);
  return AppendKernel(X_new, error);
}

void KernelSystem::SolveKernel(const RowMatrix& Q, Eigen::MatrixXd* alpha) const {
  RowMatrix g;
  GramMatrix(kernel_, points_, Q, &g);
  Solve(g, alpha);
}

double KernelSystem::FactorFlops() const {
  const double n = size();
  return n * n * n / 3.0;
}

double KernelSystem::SolveFlops(int rhs) const {
  const double n = size();
  return 2.0 * n * n * rhs;
}

namespace {

const char* kNotPd = "kernel matrix is not positive definite (increase the regulariser)";

// In-place lower Cholesky factor of a square block; false when not positive definite.
bool CholeskyInPlace(bool lapack, Eigen::Ref<Eigen::MatrixXd> a) {
  const int n = static_cast<int>(a.rows());
  if (n == 0) return true;
  if (lapack) {
    return LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'L', n, a.data(), static_cast<int>(a.outerStride())) ==
           0;
  }
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(a);  // factors in place
  return llt.info() == Eigen::Success;
}

// Room for an n × n factorisation in *storage: the buffer it has if that fits (a Reserve hint,
// or an earlier fit), else one with room for appends up to 1.25 n (its pages untouched until an
// append writes them).
void RoomFor(Eigen::Index n, Eigen::MatrixXd* storage) {
  if (storage->rows() < n || storage->cols() < n) ReserveTopLeft(storage, n + n / 4, n + n / 4);
}

// A = L Lᵀ with L kept in the lower triangle of the top-left n × n of `storage_`, which keeps
// capacity across appends (backends/base/capacity.h): an append writes its rows in place.
class CholeskySystem final : public KernelSystem {
 public:
  explicit CholeskySystem(bool lapack) : lapack_(lapack) {}
  KernelSystemType type() const override {
    return lapack_ ? KernelSystemType::kLapack : KernelSystemType::kEigen;
  }
  int size() const override { return static_cast<int>(n_); }
  void Reserve(int n) override { ReserveTopLeft(&storage_, n, n); }

  bool Factor(const Eigen::MatrixXd& K, double ridge, std::string* error) override {
    ridge_ = ridge;
    n_ = 0;
    RoomFor(K.rows(), &storage_);
    auto l = storage_.topLeftCorner(K.rows(), K.rows());
    l = K;
    l.diagonal().array() += ridge;
    if (!CholeskyInPlace(lapack_, l)) {
      *error = kNotPd;
      return false;
    }
    l.triangularView<Eigen::StrictlyUpper>().setZero();
    n_ = K.rows();
    return true;
  }

  bool Append(const Eigen::MatrixXd& B, const Eigen::MatrixXd& D, std::string* error) override {
    const Eigen::Index n = n_, k = D.rows();
    // L21ᵀ = L11⁻¹ B, then the Schur complement's factor L22 = chol(D + κI − L21 L21ᵀ).
    Eigen::MatrixXd l21t = B;
    Factor11().triangularView<Eigen::Lower>().solveInPlace(l21t);
    Eigen::MatrixXd s = D;
    s.diagonal().array() += ridge_;
    s.selfadjointView<Eigen::Lower>().rankUpdate(l21t.transpose(), -1.0);
    if (!CholeskyInPlace(lapack_, s)) {
      *error = kNotPd;
      return false;
    }
    ReserveTopLeft(&storage_, n + k, n + k);
    storage_.block(n, 0, k, n) = l21t.transpose();
    storage_.block(0, n, n, k).setZero();
    storage_.block(n, n, k, k) = s.triangularView<Eigen::Lower>();
    n_ = n + k;
    return true;
  }

  void Solve(const Eigen::MatrixXd& B, Eigen::MatrixXd* X) const override {
    *X = B;
    if (lapack_) {
      LAPACKE_dpotrs(LAPACK_COL_MAJOR, 'L', size(), static_cast<int>(B.cols()), storage_.data(),
                     static_cast<int>(storage_.outerStride()), X->data(),
                     static_cast<int>(X->outerStride()));
      return;
    }
    const auto L = Factor11().triangularView<Eigen::Lower>();
    L.solveInPlace(*X);
    L.transpose().solveInPlace(*X);
  }

 private:
  Eigen::Block<const Eigen::MatrixXd> Factor11() const { return storage_.topLeftCorner(n_, n_); }

  bool lapack_;
  Eigen::MatrixXd storage_;
  Eigen::Index n_ = 0;
};

// The thesis's explicit inverse W = A⁻¹, grown by the block formula (App. B.2), in the top-left
// n × n of `storage_` (with capacity, as above).
class SchurInverseSystem final : public KernelSystem {
 public:
  KernelSystemType type() const override { return KernelSystemType::kSchur; }
  int size() const override { return static_cast<int>(n_); }
  void Reserve(int n) override { ReserveTopLeft(&storage_, n, n); }

  bool Factor(const Eigen::MatrixXd& K, double ridge, std::string* error) override {
    ridge_ = ridge;
    n_ = 0;
    Eigen::MatrixXd l = K;
    l.diagonal().array() += ridge;
    if (!CholeskyInPlace(true, l)) {
      *error = kNotPd;
      return false;
    }
    const Eigen::Index n = K.rows();
    RoomFor(n, &storage_);
    storage_.topLeftCorner(n, n).setIdentity();
    LAPACKE_dpotrs(LAPACK_COL_MAJOR, 'L', static_cast<int>(n), static_cast<int>(n), l.data(),
                   static_cast<int>(n), storage_.data(), static_cast<int>(storage_.outerStride()));
    n_ = n;
    return true;
  }

  bool Append(const Eigen::MatrixXd& B, const Eigen::MatrixXd& D, std::string* error) override {
    const Eigen::Index n = n_, k = D.rows();
    Eigen::MatrixXd& E = appended_solve_;
    E.noalias() = Held() * B;  // A⁻¹ B, n × k: Solve's product
    Eigen::MatrixXd S = D - B.transpose() * E;
    S.diagonal().array() += ridge_;
    Eigen::MatrixXd s_inv = Eigen::MatrixXd::Identity(k, k);
    Eigen::MatrixXd l = S;
    if (!CholeskyInPlace(true, l)) {
      *error = kNotPd;
      return false;
    }
    LAPACKE_dpotrs(LAPACK_COL_MAJOR, 'L', static_cast<int>(k), static_cast<int>(k), l.data(),
                   static_cast<int>(k), s_inv.data(), static_cast<int>(k));
    const Eigen::MatrixXd es = E * s_inv;  // A⁻¹ B S⁻¹
    ReserveTopLeft(&storage_, n + k, n + k);
    storage_.topLeftCorner(n, n).noalias() += es * E.transpose();
    storage_.block(0, n, n, k) = -es;
    storage_.block(n, 0, k, n) = -es.transpose();
    storage_.block(n, n, k, k) = s_inv;
    n_ = n + k;
    return true;
  }

  bool AppendKernelSolving(const RowMatrix& X_new, Eigen::MatrixXd* solved,
                           std::string* error) override {
    if (!AppendKernel(X_new, error)) return false;
    solved->swap(appended_solve_);  // the append's A⁻¹B, formed once
    return true;
  }

  void Solve(const Eigen::MatrixXd& B, Eigen::MatrixXd* X) const override {
    X->noalias() = Held() * B;
  }
  InverseView Inverse() const override {
    return {storage_.data(), n_, n_, Eigen::OuterStride<>(storage_.rows())};
  }
  double FactorFlops() const override {  // potrf, then potrs on the identity
    const double n = size();
    return n * n * n / 3.0 + 2.0 * n * n * n;
  }

 private:
  Eigen::Block<const Eigen::MatrixXd> Held() const { return storage_.topLeftCorner(n_, n_); }

  Eigen::MatrixXd storage_;
  Eigen::MatrixXd appended_solve_;  // the last Append's A⁻¹B (before it grew)
  Eigen::Index n_ = 0;
};

}  // namespace

std::unique_ptr<KernelSystem> CreateKernelSystem(const KernelSystemOptions& options) {
  switch (options.type) {
    case KernelSystemType::kEigen: return std::make_unique<CholeskySystem>(false);
    case KernelSystemType::kLapack: return std::make_unique<CholeskySystem>(true);
    case KernelSystemType::kSchur: return std::make_unique<SchurInverseSystem>();
    case KernelSystemType::kCholmod: return CreateCholmodSystem(options);
    case KernelSystemType::kIncompleteCholesky:
      return std::make_unique<IncompleteCholeskySystem>(options);
  }
  return nullptr;
}

}  // namespace cmerl
