#include "backends/kernel_system.h"

#include <lapacke.h>

#include <cmath>

namespace cmerl {

std::string ToString(KernelSystemType type) {
  switch (type) {
    case KernelSystemType::kEigen: return "eigen";
    case KernelSystemType::kLapack: return "lapack";
    case KernelSystemType::kSchur: return "schur";
  }
  return "?";
}

std::vector<std::string> KernelSystemNames() { return {"eigen", "lapack", "schur"}; }

bool FromString(const std::string& name, KernelSystemType* type) {
  for (auto t : {KernelSystemType::kEigen, KernelSystemType::kLapack, KernelSystemType::kSchur}) {
    if (name == ToString(t)) {
      *type = t;
      return true;
    }
  }
  return false;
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

  bool Factor(const Eigen::MatrixXd& A, std::string* error) override {
    factor_ = A;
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
    // L21ᵀ = L11⁻¹ B, then the Schur complement's factor L22 = chol(D − L21 L21ᵀ).
    Eigen::MatrixXd l21t = B;
    factor_.triangularView<Eigen::Lower>().solveInPlace(l21t);
    grown.bottomLeftCorner(k, n) = l21t.transpose();
    Eigen::MatrixXd s = D;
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

  bool Factor(const Eigen::MatrixXd& A, std::string* error) override {
    Eigen::MatrixXd l = A;
    if (!CholeskyInPlace(true, l)) {
      *error = kNotPd;
      return false;
    }
    inverse_ = Eigen::MatrixXd::Identity(A.rows(), A.cols());
    LAPACKE_dpotrs(LAPACK_COL_MAJOR, 'L', size(), size(), l.data(), size(), inverse_.data(),
                   size());
    return true;
  }

  bool Append(const Eigen::MatrixXd& B, const Eigen::MatrixXd& D, std::string* error) override {
    const Eigen::Index n = inverse_.rows(), k = D.rows();
    const Eigen::MatrixXd E = inverse_ * B;  // A⁻¹ B, n × k
    Eigen::MatrixXd S = D - B.transpose() * E;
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

 private:
  Eigen::MatrixXd inverse_;
};

}  // namespace

std::unique_ptr<KernelSystem> CreateKernelSystem(KernelSystemType type) {
  switch (type) {
    case KernelSystemType::kEigen: return std::make_unique<CholeskySystem>(false);
    case KernelSystemType::kLapack: return std::make_unique<CholeskySystem>(true);
    case KernelSystemType::kSchur: return std::make_unique<SchurInverseSystem>();
  }
  return nullptr;
}

}  // namespace cmerl
