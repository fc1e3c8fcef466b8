#include "backends/incomplete_cholesky.h"

#include <algorithm>
#include <optional>

#include "backends/base/blas_threads.h"

namespace cmerl {

bool IncompleteCholeskySystem::Extend(int n_old, const Eigen::VectorXd& new_diagonal,
                                      const Column& column, std::string* error) {
  const int n = n_old + static_cast<int>(new_diagonal.size());
  const int r_old = static_cast<int>(pivots_.size());
  const int cap = std::min(options_.rank_cap, n);
  // A Gram matrix has a non-negative diagonal: a negative one cannot be positive semi-definite.
  if (new_diagonal.size() > 0 && new_diagonal.minCoeff() < 0.0) {
    *error = "kernel matrix is not positive definite (negative diagonal)";
    return false;
  }
  // New rows through the old pivots: G(i, j) = (K(i, p_j) − G(i, :j) G(p_j, :j)ᵀ) / G(p_j, j).
  g_.conservativeResize(n, cap);
  g_.bottomRows(n - n_old).setZero();
  g_.block(0, r_old, n_old, cap - r_old).setZero();
  residual_.conservativeResize(n);
  residual_.tail(n - n_old) = new_diagonal;
  if (new_diagonal.size() > 0) max_diagonal_ = std::max(max_diagonal_, new_diagonal.maxCoeff());
  Eigen::VectorXd col;
  for (int j = 0; j < r_old; ++j) {
    column(pivots_[j], &col);
    const int p = pivots_[j];
    auto rows = g_.block(n_old, 0, n - n_old, j);
    g_.col(j).tail(n - n_old) =
        (col.tail(n - n_old) - rows * g_.row(p).head(j).transpose()) / g_(p, j);
  }
  if (r_old > 0)
    residual_.tail(n - n_old) -= g_.block(n_old, 0, n - n_old, r_old).rowwise().squaredNorm();
  // Code fragment 5.4: pivot on the largest residual diagonal until it is small.
  const double stop = options_.tolerance * max_diagonal_;
  for (int j = r_old; j < cap; ++j) {
    int p;
    const double a = residual_.maxCoeff(&p);
    if (a <= stop || a <= 0.0) break;
    column(p, &col);
    const double nu = std::sqrt(a);
    g_.col(j) = (col - g_.leftCols(j) * g_.row(p).head(j).transpose()) / nu;
    residual_ -= g_.col(j).cwiseAbs2();
    residual_[p] = 0.0;  // exact, whatever the rounding
    pivots_.push_back(p);
  }
  const int r = static_cast<int>(pivots_.size());
  g_.conservativeResize(n, r);
  Eigen::MatrixXd core = Eigen::MatrixXd::Identity(r, r) * ridge_;
  core.selfadjointView<Eigen::Lower>().rankUpdate(g_.transpose());
  core_.compute(core);
  if (core_.info() != Eigen::Success || !(ridge_ > 0.0)) {
    *error = "incomplete_cholesky needs a regulariser > 0 (Woodbury divides by it)";
    return false;
  }
  return true;
}

bool IncompleteCholeskySystem::Factor(const Eigen::MatrixXd& K, double ridge, std::string* error) {
  ridge_ = ridge;
  dense_ = K.selfadjointView<Eigen::Lower>();
  g_.resize(0, 0);
  residual_.resize(0);
  pivots_.clear();
  max_diagonal_ = 0.0;
  return Extend(0, dense_.diagonal(), [&](int p, Eigen::VectorXd* c) { *c = dense_.col(p); },
                error);
}

bool IncompleteCholeskySystem::Append(const Eigen::MatrixXd& B, const Eigen::MatrixXd& D,
                                      std::string* error) {
  const Eigen::Index n = dense_.rows(), k = D.rows();
  Eigen::MatrixXd grown(n + k, n + k);
  grown.topLeftCorner(n, n) = dense_;
  grown.topRightCorner(n, k) = B;
  grown.bottomLeftCorner(k, n) = B.transpose();
  grown.bottomRightCorner(k, k) = D.selfadjointView<Eigen::Lower>();
  dense_ = std::move(grown);
  return Extend(static_cast<int>(n), dense_.diagonal().tail(k),
                [&](int p, Eigen::VectorXd* c) { *c = dense_.col(p); }, error);
}

namespace {
// Column p of the Gaussian Gram over the rows of X.
void KernelColumn(const GaussianKernel& k, const RowMatrix& X, int p, Eigen::VectorXd* c) {
  const double s = -1.0 / (2.0 * k.bandwidth * k.bandwidth);
  const Eigen::RowVectorXd x = X.row(p);
  c->resize(X.rows());
  for (Eigen::Index i = 0; i < X.rows(); ++i)
    (*c)[i] = KernelExp(s * ((X.row(i) - x).array().square() * k.scaling.transpose().array()).sum());
}
}  // namespace

bool IncompleteCholeskySystem::FactorKernel(const GaussianKernel& kernel, const RowMatrix& X,
                                            double ridge, std::string* error) {
  kernel_ = kernel;
  points_ = X;
  ridge_ = ridge;
  dense_.resize(0, 0);
  g_.resize(0, 0);
  residual_.resize(0);
  pivots_.clear();
  max_diagonal_ = 0.0;
  return Extend(0, Eigen::VectorXd::Ones(X.rows()),  // k(x, x) = 1
                [&](int p, Eigen::VectorXd* c) { KernelColumn(kernel_, points_, p, c); }, error);
}

bool IncompleteCholeskySystem::AppendKernel(const RowMatrix& X_new, std::string* error) {
  const int n_old = static_cast<int>(points_.rows());
  RowMatrix grown(points_.rows() + X_new.rows(), points_.cols());
  grown << points_, X_new;
  points_ = std::move(grown);
  return Extend(n_old, Eigen::VectorXd::Ones(X_new.rows()),
                [&](int p, Eigen::VectorXd* c) { KernelColumn(kernel_, points_, p, c); }, error);
}

double IncompleteCholeskySystem::FactorFlops() const {
  const double n = size(), r = static_cast<double>(pivots_.size());
  return 2.0 * n * r * r + r * r * r / 3.0;
}

void IncompleteCholeskySystem::Solve(const Eigen::MatrixXd& B, Eigen::MatrixXd* X) const {
  // Up to 64 right-hand sides on one BLAS thread: two threads' hand-off cost more than the
  // products (`BM_Solve`, one right-hand side: 6.1 / 6.4 / 7.2 ms at n = 1000 / 2000 / 4000 on
  // two threads, 1.7 / 2.6 / 4.7 ms on one); with n of them two threads were 1.2× faster.
  std::optional<ScopedBlasThreads> one;
  if (B.cols() <= 64) one.emplace(1);
  const Eigen::MatrixXd t = core_.solve(g_.transpose() * B);  // r × q
  *X = B;
  X->noalias() -= g_ * t;
  *X /= ridge_;
}

bool IncompleteCholeskyFeatures(const GaussianKernel& kernel, const RowMatrix& points, int rank,
                                Eigen::MatrixXd* G, std::vector<int>* pivots, std::string* error) {
  KernelSystemOptions o;
  o.type = KernelSystemType::kIncompleteCholesky;
  o.rank_cap = rank;
  o.tolerance = 1e-10;
  IncompleteCholeskySystem system(o);
  if (!system.FactorKernel(kernel, points, 1.0, error)) return false;  // the ridge is unused
  *G = system.factor();
  if (pivots) *pivots = system.pivots();
  return true;
}

}  // namespace cmerl
