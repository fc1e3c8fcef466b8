#include "backends/kernel.h"

#include <algorithm>
#include <cmath>

#include "backends/base/params.h"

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

namespace {

constexpr Eigen::Index kTile = 256;

// Scaled squared distances (or, with c ≠ 0, exp(c · distance)) of one tile, row by row.
template <typename Scalar>
void Tile(const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>& xs,
          const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>& yt,
          Eigen::Index i0, Eigen::Index i1, Eigen::Index j0, Eigen::Index j1, bool lower_only,
          Scalar c, Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>* out) {
  using Array = Eigen::Array<Scalar, 1, Eigen::Dynamic>;
  Array acc(j1 - j0);
  for (Eigen::Index i = i0; i < i1; ++i) {
    const Eigen::Index end = lower_only ? std::min(j1, i + 1) : j1;
    if (end <= j0) continue;
    const Eigen::Index len = end - j0;
    auto a = acc.head(len);
    a.setZero();
    for (Eigen::Index k = 0; k < xs.cols(); ++k)
      a += (yt.row(k).segment(j0, len).array() - xs(i, k)).square();
    auto dst = out->row(i).segment(j0, len).array();
    if (c == Scalar(0)) {
      dst = a;
    } else {
      // Flush what would be subnormal (see KernelExp): exponent below −708 (double), −87 (float).
      const Scalar floor = sizeof(Scalar) == 8 ? Scalar(-708) : Scalar(-87);
      a *= c;
      dst = (a < floor).select(Scalar(0), a.exp());
    }
  }
}

template <typename Scalar>
void Blocks(const Eigen::VectorXd& scaling, double c, const RowMatrix& X, const RowMatrix& Y,
            bool symmetric,
            Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>* out) {
  using Rows = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Eigen::VectorXd root = scaling.cwiseSqrt();
  const Rows xs = (X * root.asDiagonal()).template cast<Scalar>();
  const Rows yt = (Y * root.asDiagonal()).transpose().template cast<Scalar>();  // d × m
  const Eigen::Index n = X.rows(), m = Y.rows();
  if (out->rows() != n || out->cols() != m) out->resize(n, m);
  const Eigen::Index tiles_i = (n + kTile - 1) / kTile, tiles_j = (m + kTile - 1) / kTile;
#pragma omp parallel for schedule(dynamic) if (tiles_i * tiles_j > 1)
  for (Eigen::Index t = 0; t < tiles_i * tiles_j; ++t) {
    const Eigen::Index bi = t / tiles_j, bj = t % tiles_j;
    if (symmetric && bj > bi) continue;
    Tile<Scalar>(xs, yt, bi * kTile, std::min(n, (bi + 1) * kTile), bj * kTile,
                 std::min(m, (bj + 1) * kTile), symmetric && bi == bj, static_cast<Scalar>(c),
                 out);
  }
  if (!symmetric) return;
  // Mirror the lower triangle, tile by tile so both sides stay in cache.
#pragma omp parallel for schedule(dynamic) if (tiles_i > 1)
  for (Eigen::Index t = 0; t < tiles_i * tiles_i; ++t) {
    const Eigen::Index bi = t / tiles_i, bj = t % tiles_i;
    if (bj < bi) continue;
    for (Eigen::Index i = bi * kTile; i < std::min(n, (bi + 1) * kTile); ++i)
      for (Eigen::Index j = std::max(i + 1, bj * kTile); j < std::min(n, (bj + 1) * kTile); ++j)
        (*out)(i, j) = (*out)(j, i);
  }
}

// The GEMM expansion for many coordinates.
void DistancesByGemm(const RowMatrix& X, const RowMatrix& Y, const Eigen::VectorXd& scaling,
                     RowMatrix* D) {
  const Eigen::VectorXd root = scaling.cwiseSqrt();
  const RowMatrix Xs = X * root.asDiagonal();
  const RowMatrix Ys = Y * root.asDiagonal();
  const Eigen::VectorXd xx = Xs.rowwise().squaredNorm();
  const Eigen::VectorXd yy = Ys.rowwise().squaredNorm();
  if (D->rows() != X.rows() || D->cols() != Y.rows()) D->resize(X.rows(), Y.rows());
  D->noalias() = -2.0 * Xs * Ys.transpose();
  D->colwise() += xx;
  D->rowwise() += yy.transpose();
  *D = D->cwiseMax(0.0);
}

}  // namespace

void ScaledSquaredDistances(const RowMatrix& X, const RowMatrix& Y,
                            const Eigen::VectorXd& scaling, RowMatrix* D) {
  if (X.cols() > kDirectDistanceMaxDim) return DistancesByGemm(X, Y, scaling, D);
  Blocks<double>(scaling, 0.0, X, Y, &X == &Y, D);
}

double KernelExp(double exponent) {
  // Below e^-708 the result is subnormal, and products with subnormals run ~10x slower on
  // x86 (measured: a 4000² × 3800 GEMM with a Gaussian kernel took 10.8 s instead of ~1 s).
  return exponent < -708.0 ? 0.0 : std::exp(exponent);
}

void GramMatrix(const GaussianKernel& kernel, const RowMatrix& X, const RowMatrix& Y,
                RowMatrix* G) {
  const double c = -1.0 / (2.0 * kernel.bandwidth * kernel.bandwidth);
  if (X.cols() <= kDirectDistanceMaxDim) return Blocks<double>(kernel.scaling, c, X, Y, &X == &Y, G);
  DistancesByGemm(X, Y, kernel.scaling, G);
  double* g = G->data();
  const Eigen::Index size = G->size();
#pragma omp parallel for schedule(static)
  for (Eigen::Index i = 0; i < size; ++i) g[i] = KernelExp(c * g[i]);
}

void GramMatrixFloat(const GaussianKernel& kernel, const RowMatrix& X, const RowMatrix& Y,
                     RowMatrixF* G) {
  Blocks<float>(kernel.scaling, -1.0 / (2.0 * kernel.bandwidth * kernel.bandwidth), X, Y,
                &X == &Y, G);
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
