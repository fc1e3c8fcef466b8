#include "backends/cholmod_system.h"

#ifdef CMERL_WITH_CHOLMOD

#include <cholmod.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

#include "backends/base/blas_threads.h"
#include "backends/tapered_kernel.h"

namespace cmerl {
namespace {

// A non-owning CHOLMOD view of a compressed Eigen sparse matrix (lower triangle when symmetric).
cholmod_sparse View(const SparseColMatrix& m, bool symmetric_lower) {
  cholmod_sparse s{};
  s.nrow = m.rows();
  s.ncol = m.cols();
  s.nzmax = m.nonZeros();
  s.p = const_cast<int*>(m.outerIndexPtr());
  s.i = const_cast<int*>(m.innerIndexPtr());
  s.x = const_cast<double*>(m.valuePtr());
  s.stype = symmetric_lower ? -1 : 0;
  s.itype = CHOLMOD_INT;
  s.xtype = CHOLMOD_REAL;
  s.dtype = CHOLMOD_DOUBLE;
  s.sorted = 1;
  s.packed = 1;
  return s;
}

cholmod_dense View(const Eigen::MatrixXd& m) {
  cholmod_dense d{};
  d.nrow = m.rows();
  d.ncol = m.cols();
  d.nzmax = m.size();
  d.d = m.rows();
  d.x = const_cast<double*>(m.data());  // CHOLMOD reads B only
  d.xtype = CHOLMOD_REAL;
  d.dtype = CHOLMOD_DOUBLE;
  return d;
}

class CholmodSystem final : public KernelSystem {
 public:
  explicit CholmodSystem(const KernelSystemOptions& o) : options_(o) {
    cholmod_start(&common_);
    common_.supernodal = CHOLMOD_SUPERNODAL;
    common_.print = 0;  // failures come back as statuses, not as printed text
    common_.nmethods = 1;
    common_.method[0].ordering = CHOLMOD_AMD;
  }
  ~CholmodSystem() override {
    if (factor_) cholmod_free_factor(&factor_, &common_);
    cholmod_finish(&common_);
  }
  CholmodSystem(const CholmodSystem&) = delete;
  CholmodSystem& operator=(const CholmodSystem&) = delete;

  KernelSystemType type() const override { return KernelSystemType::kCholmod; }
  int size() const override { return static_cast<int>(lower_.rows()); }

  bool Factor(const Eigen::MatrixXd& K, double ridge, std::string* error) override {
    ridge_ = ridge;
    std::vector<Eigen::Triplet<double>> t;
    for (Eigen::Index j = 0; j < K.cols(); ++j)
      for (Eigen::Index i = j; i < K.rows(); ++i)
        if (K(i, j) != 0.0 || i == j) t.emplace_back(i, j, K(i, j) + (i == j ? ridge : 0.0));
    SparseColMatrix lower(K.rows(), K.cols());
    lower.setFromTriplets(t.begin(), t.end());
    return FactorLower(std::move(lower), /*reuse_ordering=*/false, error);
  }

  bool Append(const Eigen::MatrixXd& B, const Eigen::MatrixXd& D, std::string* error) override {
    return Grow(B.sparseView(1.0, 0.0), Lower(D), error);
  }

  void Solve(const Eigen::MatrixXd& B, Eigen::MatrixXd* X) const override {
    // The supernodal solve makes one small BLAS call per supernode, and with two OpenBLAS
    // threads each paid their hand-off: `BM_Solve` with one right-hand side took 10.0 / 10.3 /
    // 13.1 ms at n = 1000 / 2000 / 4000 on two threads and 0.23 / 0.71 / 2.65 ms on one; with n
    // right-hand sides two threads gained nothing (4.73 against 4.75 s at n = 4000).
    const ScopedBlasThreads one(1);
    cholmod_dense b = View(B);
    cholmod_dense* x = factor_ ? cholmod_solve(CHOLMOD_A, factor_, &b, &common_) : nullptr;
    if (!x) {  // a solve without a factor, or out of memory: a broken invariant
      std::fprintf(stderr, "cholmod: solve failed (status %d)\n", common_.status);
      std::abort();
    }
    *X = Eigen::Map<const Eigen::MatrixXd>(static_cast<double*>(x->x), B.rows(), B.cols());
    cholmod_free_dense(&x, &common_);
  }

  // CHOLMOD counts the flops of its last factorisation; a solve reads L twice.
  double FactorFlops() const override { return common_.fl; }
  double SolveFlops(int rhs) const override { return 4.0 * common_.lnz * rhs; }

  bool FactorKernel(const GaussianKernel& kernel, const RowMatrix& X, double ridge,
                    std::string* error) override {
    kernel_ = kernel;
    points_ = X;
    ridge_ = ridge;
    SparseColMatrix lower = TaperedGram(kernel, options_.taper_radius, X, X, true);
    for (Eigen::Index j = 0; j < lower.cols(); ++j) lower.coeffRef(j, j) += ridge;
    return FactorLower(std::move(lower), false, error);
  }

  bool AppendKernel(const RowMatrix& X_new, std::string* error) override {
    const SparseColMatrix b = TaperedGram(kernel_, options_.taper_radius, points_, X_new, false);
    const SparseColMatrix d = TaperedGram(kernel_, options_.taper_radius, X_new, X_new, true);
    if (!Grow(b, d, error)) return false;
    RowMatrix grown(points_.rows() + X_new.rows(), points_.cols());
    grown << points_, X_new;
    points_ = std::move(grown);
    return true;
  }

  void SolveKernel(const RowMatrix& Q, Eigen::MatrixXd* alpha) const override {
    const Eigen::MatrixXd rhs(TaperedGram(kernel_, options_.taper_radius, points_, Q, false));
    Solve(rhs, alpha);
  }

 private:
  static SparseColMatrix Lower(const Eigen::MatrixXd& D) {
    return D.triangularView<Eigen::Lower>().toDenseMatrix().sparseView(1.0, 0.0);
  }

  // [A 0; Bᵀ D+κI] (lower triangles) from the stored A, then refactorise with the cached ordering.
  bool Grow(const SparseColMatrix& B, SparseColMatrix D, std::string* error) {
    const int n = size(), k = static_cast<int>(D.rows());
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(lower_.nonZeros() + B.nonZeros() + D.nonZeros() + k);
    for (int j = 0; j < n; ++j)
      for (SparseColMatrix::InnerIterator it(lower_, j); it; ++it)
        t.emplace_back(it.row(), j, it.value());
    for (int c = 0; c < k; ++c)
      for (SparseColMatrix::InnerIterator it(B, c); it; ++it) t.emplace_back(n + c, it.row(), it.value());
    for (int j = 0; j < k; ++j) {
      t.emplace_back(n + j, n + j, ridge_);  // a diagonal entry even if D's is absent
      for (SparseColMatrix::InnerIterator it(D, j); it; ++it)
        if (it.row() >= j) t.emplace_back(n + it.row(), n + j, it.value());
    }
    SparseColMatrix grown(n + k, n + k);
    grown.setFromTriplets(t.begin(), t.end());  // sums duplicates: ridge + D's diagonal
    return FactorLower(std::move(grown), true, error);
  }

  bool FactorLower(SparseColMatrix lower, bool reuse_ordering, std::string* error) {
    lower.makeCompressed();
    cholmod_sparse a = View(lower, true);
    std::vector<int> perm;
    if (reuse_ordering && factor_) {
      // The old points keep their order; the new ones go last.
      const int* old = static_cast<const int*>(factor_->Perm);
      perm.assign(old, old + factor_->n);
      for (int i = static_cast<int>(factor_->n); i < static_cast<int>(lower.rows()); ++i)
        perm.push_back(i);
    }
    if (factor_) cholmod_free_factor(&factor_, &common_);
    common_.method[0].ordering = perm.empty() ? CHOLMOD_AMD : CHOLMOD_GIVEN;
    factor_ = cholmod_analyze_p(&a, perm.empty() ? nullptr : perm.data(), nullptr, 0, &common_);
    if (!factor_) {
      *error = "cholmod: symbolic analysis failed (status " + std::to_string(common_.status) + ")";
      lower_.resize(0, 0);
      return false;
    }
    cholmod_factorize(&a, factor_, &common_);
    if (common_.status == CHOLMOD_NOT_POSDEF || factor_->minor < factor_->n) {
      *error = "kernel matrix is not positive definite (increase the regulariser)";
      cholmod_free_factor(&factor_, &common_);
      lower_.resize(0, 0);
      return false;
    }
    if (common_.status < CHOLMOD_OK) {
      *error = "cholmod: factorisation failed (status " + std::to_string(common_.status) + ")";
      cholmod_free_factor(&factor_, &common_);  // factor and lower triangle stay consistent
      lower_.resize(0, 0);
      return false;
    }
    lower_ = std::move(lower);
    return true;
  }

  KernelSystemOptions options_;
  SparseColMatrix lower_;  // the lower triangle of A = K + κI
  mutable cholmod_common common_;
  cholmod_factor* factor_ = nullptr;
};

}  // namespace

std::unique_ptr<KernelSystem> CreateCholmodSystem(const KernelSystemOptions& options) {
  return std::make_unique<CholmodSystem>(options);
}

}  // namespace cmerl

#else

namespace cmerl {
std::unique_ptr<KernelSystem> CreateCholmodSystem(const KernelSystemOptions&) { return nullptr; }
}  // namespace cmerl

#endif
