#include "backends/kernel_system.h"

#include <lapacke.h>

#include <cmath>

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
      return {{"taper_radius", ParamKind::kNumber, {d.taper_radius}, 0, true, kNoBound,
               "Wendland taper's support radius in units of σ_SA (larger: nearer the Gaussian, "
               "denser factor)"}};
    case KernelSystemType::kIncompleteCholesky:
      return {{"rank_cap", ParamKind::kInteger, {double(d.rank_cap)}, 1, false, kNoBound,
               "pivots at most (the rank of the approximation)"},
              {"tolerance", ParamKind::kNumber, {d.tolerance}, 0, false, 1,
               "stop when the largest residual diagonal is <= tolerance * max diag K", false,
               true}};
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

// A = L Lᵀ with L kept in the lower triangle of `factor_`.
class CholeskySystem final : public KernelSystem {
 public:
  explicit CholeskySystem(bool lapack) : lapack_(lapack) {}
  KernelSystemType type() const override {
    return lapack_ ? KernelSystemType::kLapack : KernelSystemType::kEigen;
  }
  int size() const override { return static_cast<int>(factor_.rows()); }

  bool Factor(const Eigen::MatrixXd& K, double ridge, std::string* error) override {
    ridge_ = ridge;
    factor_ = K;
    factor_.diagonal().array() += ridge;
    if (!CholeskyInPlace(lapack_, factor_)) {
      factor_.resize(0, 0);
      *error = kNotPd;
      return false;
    }
    factor_.triangularView<Eigen::StrictlyUpper>().setZero();
    return true;
  }

  bool Append(const Eigen::MatrixXd& B, const Eigen::MatrixXd& D, std::string* error) override {
    const Eigen::Index n = factor_.rows(), k = D.rows();
    Eigen::MatrixXd grown = Eigen::MatrixXd::Zero(n + k, n + k);
    grown.topLeftCorner(n, n) = factor_;
    // L21ᵀ = L11⁻¹ B, then the Schur complement's factor L22 = chol(D + κI − L21 L21ᵀ).
    Eigen::MatrixXd l21t = B;
    factor_.triangularView<Eigen::Lower>().solveInPlace(l21t);
    grown.bottomLeftCorner(k, n) = l21t.transpose();
    Eigen::MatrixXd s = D;
    s.diagonal().array() += ridge_;
    s.selfadjointView<Eigen::Lower>().rankUpdate(l21t.transpose(), -1.0);
    if (!CholeskyInPlace(lapack_, s)) {
      *error = kNotPd;
      return false;
    }
    grown.bottomRightCorner(k, k) = s.triangularView<Eigen::Lower>();
    factor_ = std::move(grown);
    return true;
  }

  void Solve(const Eigen::MatrixXd& B, Eigen::MatrixXd* X) const override {
    *X = B;
    if (lapack_) {
      LAPACKE_dpotrs(LAPACK_COL_MAJOR, 'L', size(), static_cast<int>(B.cols()),
                     factor_.data(), size(), X->data(), static_cast<int>(X->outerStride()));
      return;
    }
    factor_.triangularView<Eigen::Lower>().solveInPlace(*X);
    factor_.triangularView<Eigen::Lower>().transpose().solveInPlace(*X);
  }

 private:
  bool lapack_;
  Eigen::MatrixXd factor_;
};

// The thesis's explicit inverse W = A⁻¹, grown by the block formula (App. B.2).
class SchurInverseSystem final : public KernelSystem {
 public:
  KernelSystemType type() const override { return KernelSystemType::kSchur; }
  int size() const override { return static_cast<int>(inverse_.rows()); }

  bool Factor(const Eigen::MatrixXd& K, double ridge, std::string* error) override {
    ridge_ = ridge;
    Eigen::MatrixXd l = K;
    l.diagonal().array() += ridge;
    if (!CholeskyInPlace(true, l)) {
      *error = kNotPd;
      return false;
    }
    inverse_ = Eigen::MatrixXd::Identity(K.rows(), K.cols());
    LAPACKE_dpotrs(LAPACK_COL_MAJOR, 'L', size(), size(), l.data(), size(), inverse_.data(),
                   size());
    return true;
  }

  bool Append(const Eigen::MatrixXd& B, const Eigen::MatrixXd& D, std::string* error) override {
    const Eigen::Index n = inverse_.rows(), k = D.rows();
    const Eigen::MatrixXd E = inverse_ * B;  // A⁻¹ B, n × k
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
    Eigen::MatrixXd grown(n + k, n + k);
    grown.topLeftCorner(n, n) = inverse_;
    grown.topLeftCorner(n, n).noalias() += es * E.transpose();
    grown.topRightCorner(n, k) = -es;
    grown.bottomLeftCorner(k, n) = -es.transpose();
    grown.bottomRightCorner(k, k) = s_inv;
    inverse_ = std::move(grown);
    return true;
  }

  void Solve(const Eigen::MatrixXd& B, Eigen::MatrixXd* X) const override {
    X->noalias() = inverse_ * B;
  }
  double FactorFlops() const override {  // potrf, then potrs on the identity
    const double n = size();
    return n * n * n / 3.0 + 2.0 * n * n * n;
  }

 private:
  Eigen::MatrixXd inverse_;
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
