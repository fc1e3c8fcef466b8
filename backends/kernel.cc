#include "backends/kernel.h"

#include <cmath>

#include "backends/params.h"

namespace cmerl {

bool GaussianKernel::IsValid(std::string* error) const {
  if (!(bandwidth > 0.0) || !std::isfinite(bandwidth)) {
    *error = "kernel bandwidth must be a finite number > 0, got " + FormatNumber(bandwidth);
    return false;
  }
  for (Eigen::Index i = 0; i < scaling.size(); ++i) {
    if (!(scaling[i] >= 0.0) || !std::isfinite(scaling[i])) {
      *error = "kernel scaling entries must be finite and >= 0";
      return false;
    }
  }
  return true;
}

double GaussianKernel::operator()(const Eigen::Ref<const Eigen::VectorXd>& x,
                                  const Eigen::Ref<const Eigen::VectorXd>& y) const {
  const double d = ((x - y).array().square() * scaling.array()).sum();
  return KernelExp(-d / (2.0 * bandwidth * bandwidth));
}

void ScaledSquaredDistances(const RowMatrix& X, const RowMatrix& Y,
                            const Eigen::VectorXd& scaling, RowMatrix* D) {
  // Scale once by sqrt(M), then one GEMM: |x|² + |y|² - 2 xᵀy.
  const Eigen::VectorXd root = scaling.cwiseSqrt();
  const RowMatrix Xs = X * root.asDiagonal();
  const RowMatrix Ys = Y * root.asDiagonal();
  const Eigen::VectorXd xx = Xs.rowwise().squaredNorm();
  const Eigen::VectorXd yy = Ys.rowwise().squaredNorm();
  D->resize(X.rows(), Y.rows());
  D->noalias() = -2.0 * Xs * Ys.transpose();
  D->colwise() += xx;
  D->rowwise() += yy.transpose();
  *D = D->cwiseMax(0.0);
}

double KernelExp(double exponent) {
  // Below e^-708 the result is subnormal, and products with subnormals run ~10x slower on
  // x86 (measured: a 4000² × 3800 GEMM with a Gaussian kernel took 10.8 s instead of ~1 s).
  return exponent < -708.0 ? 0.0 : std::exp(exponent);
}

void GramMatrix(const GaussianKernel& kernel, const RowMatrix& X, const RowMatrix& Y,
                RowMatrix* G) {
  ScaledSquaredDistances(X, Y, kernel.scaling, G);
  const double c = -1.0 / (2.0 * kernel.bandwidth * kernel.bandwidth);
  double* g = G->data();
  const Eigen::Index size = G->size();
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = 0; i < size; ++i) g[i] = KernelExp(c * g[i]);
}

Eigen::VectorXd LogSpaced(double lo, double hi, int count) {
  Eigen::VectorXd out(count);
  if (count == 1) {
    out[0] = lo;
    return out;
  }
  const double a = std::log2(lo), b = std::log2(hi);
  for (int i = 0; i < count; ++i) out[i] = std::exp2(a + (b - a) * i / (count - 1));
  return out;
}

}  // namespace cmerl
