#pragma once
// Linear systems with a regularised kernel matrix A = K + κI (the CME family, thesis §2.6.1,
// §3.1.2): factor A, solve A X = B for many right-hand sides, and extend A when rows arrive,
//   A⁺ = [A  B; Bᵀ  D]   (B = K(old, new), D = K(new, new); κ is added to D's diagonal),
// without refactorising. κ stays fixed for the life of a factorisation (the block formula needs
// the same ridge on old and new blocks). Implementations, created by name in the manner of
// Ceres' SparseCholesky::Create(options):
//   eigen    Cholesky by Eigen's LLT; append extends the factor (L21 = (L⁻¹B)ᵀ,
//            L22 = chol(D + κI − L21 L21ᵀ)), n²k flops for k new rows.
//   lapack   the same with the system LAPACK's potrf/potrs (OpenBLAS: multithreaded, blocked).
//   schur    the thesis's explicit inverse, grown by the block (Schur-complement) formula of
//            App. B.2: S = D − Bᵀ A⁻¹ B, A⁺⁻¹ = [A⁻¹ + E S⁻¹ Eᵀ, −E S⁻¹; −S⁻¹ Eᵀ, S⁻¹], E = A⁻¹B.
//   cholmod  CHOLMOD's supernodal sparse Cholesky (backends/cholmod_system.cc). Exact for the
//            matrix it is given; on the points path it factors a *tapered* kernel (see below).
//   incomplete_cholesky  pivoted low-rank K ≈ GGᵀ (Shawe-Taylor & Cristianini 2004, code
//            fragment 5.4), solved by Woodbury (backends/incomplete_cholesky.h). Approximate
//            unless it reaches full rank.
//
// Two ways in. The matrix path (Factor/Append/Solve) takes K's blocks dense. The points path
// (FactorKernel/AppendKernel/SolveKernel), which the CME uses, hands the backend the kernel and
// the points so it builds only what it needs: the defaults build the dense blocks and call the
// matrix path; cholmod builds the sparse Gram of k·W (W a Wendland taper, so the CME it serves
// is the CME of that compactly supported kernel: an approximation of the Gaussian CME);
// incomplete_cholesky evaluates only the n·r kernel entries of its pivot columns.
// Failure (A not positive definite) is returned as false with a message, never thrown.
#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

#include "backends/base/param_spec.h"
#include "backends/kernel.h"

namespace cmerl {

enum class KernelSystemType { kEigen, kLapack, kSchur, kCholmod, kIncompleteCholesky };
std::string ToString(KernelSystemType type);
// Every name, compiled in or not (cholmod needs WITH_CHOLMOD).
bool FromString(const std::string& name, KernelSystemType* type);
// The names compiled into this build.
std::vector<std::string> KernelSystemNames();
bool IsCompiledIn(KernelSystemType type);
// False for the approximate backends (cholmod's taper, incomplete_cholesky's low rank).
bool IsExact(KernelSystemType type);

struct KernelSystemOptions {
  KernelSystemType type = KernelSystemType::kLapack;
  // cholmod: the Wendland taper's support radius in units of the Gaussian's bandwidth σ (in the
  // scaled distance √((x−y)ᵀM(x−y))). Larger: closer to the Gaussian, denser factor.
  double taper_radius = 3.0;
  // incomplete_cholesky: at most this many pivots (the rank of G) ...
  int rank_cap = 1000;
  // ... and stop when the largest residual diagonal of K − GGᵀ is ≤ tolerance · max diag K.
  double tolerance = 1e-6;
  // Checks ranges; the message names the option.
  bool IsValid(std::string* error) const;
};

class KernelSystem {
 public:
  virtual ~KernelSystem() = default;
  virtual KernelSystemType type() const = 0;
  virtual int size() const = 0;
  // A capacity hint: the system will grow to at most n rows, so a backend that keeps its
  // factor or inverse with capacity (backends/base/capacity.h) allocates it once, at n × n,
  // instead of regrowing by 1.25× (a copy, and fresh pages zeroed, each time). Touches no page.
  virtual void Reserve(int /*n*/) {}

  // --- matrix path ---
  // Factors A = K + ridge·I (K symmetric positive semi-definite; only the lower triangle is read).
  virtual bool Factor(const Eigen::MatrixXd& K, double ridge, std::string* error) = 0;
  // Extends by k rows: B = K(old, new) is n × k, D = K(new, new) is k × k; the ridge of the
  // last Factor is added to D's diagonal.
  virtual bool Append(const Eigen::MatrixXd& B, const Eigen::MatrixXd& D, std::string* error) = 0;
  // X = A⁻¹ B.
  virtual void Solve(const Eigen::MatrixXd& B, Eigen::MatrixXd* X) const = 0;

  // --- points path: A = k(X, X) + ridge·I with the backend's own version of the kernel ---
  virtual bool FactorKernel(const GaussianKernel& kernel, const RowMatrix& X, double ridge,
                            std::string* error);
  virtual bool AppendKernel(const RowMatrix& X_new, std::string* error);
  // AppendKernel, and *solved = A⁻¹B for B = k(X, X_new) against the system before it grew:
  // what a block update of cached weights needs (growing_weights.h). A backend that forms it in
  // its own append (schur) hands it over, the same bits as SolveKernel(X_new) before the append;
  // the default solves, then appends.
  virtual bool AppendKernelSolving(const RowMatrix& X_new, Eigen::MatrixXd* solved,
                                   std::string* error);
  // α = A⁻¹ k(X, Q), one column per row of Q, with the same kernel as the factor.
  virtual void SolveKernel(const RowMatrix& Q, Eigen::MatrixXd* alpha) const;

  // A⁻¹ itself (n × n), where the backend holds it explicitly (schur): a view valid until the
  // system next changes. Other backends hold none: a 0 × 0 view.
  using InverseView = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>;
  virtual InverseView Inverse() const { return {nullptr, 0, 0, Eigen::OuterStride<>(1)}; }
  // Floating-point operations of the last factorisation (or refactorisation) and of a solve
  // with `rhs` right-hand sides: the benchmarks' floors. Defaults: dense Cholesky, n³/3, 2n²·rhs.
  virtual double FactorFlops() const;
  virtual double SolveFlops(int rhs) const;

 protected:
  double ridge_ = 0.0;
  GaussianKernel kernel_;
  RowMatrix points_;  // the training points of the points path
};

std::unique_ptr<KernelSystem> CreateKernelSystem(const KernelSystemOptions& options);
inline std::unique_ptr<KernelSystem> CreateKernelSystem(KernelSystemType type) {
  KernelSystemOptions o;
  o.type = type;
  return CreateKernelSystem(o);
}

// Backend options from config parameters (keys taper_radius, rank_cap, tolerance), each only for
// the backend it applies to: a key for another backend or an out-of-range value is one-line error.
// The backend: section's options of each kernel system (none for eigen, lapack, schur).
ParamSpecs KernelSystemParamSpecs(KernelSystemType type);
bool ReadKernelSystemOptions(const Params& params, KernelSystemOptions* options,
                             std::string* error);

}  // namespace cmerl
