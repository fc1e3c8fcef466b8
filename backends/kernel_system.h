#pragma once
// Linear systems with a regularised kernel matrix A = K + κI (the CME family, thesis §2.6.1,
// §3.1.2): factor A, solve A X = B for many right-hand sides, and extend A when rows arrive,
//   A⁺ = [A  B; Bᵀ  D]   (B = K(old, new), D = K(new, new) + κI),
// without refactorising. Implementations, created by name in the manner of Ceres'
// SparseCholesky::Create(options):
//   eigen    Cholesky by Eigen's LLT; append extends the factor (L21 = (L⁻¹B)ᵀ,
//            L22 = chol(D − L21 L21ᵀ)), n²k flops for k new rows.
//   lapack   the same with the system LAPACK's potrf/potrs (OpenBLAS: multithreaded, blocked).
//   schur    the thesis's explicit inverse, grown by the block (Schur-complement) formula of
//            App. B.2: S = D − Bᵀ A⁻¹ B, A⁺⁻¹ = [A⁻¹ + E S⁻¹ Eᵀ, −E S⁻¹; −S⁻¹ Eᵀ, S⁻¹], E = A⁻¹B.
// Failure (A not positive definite) is returned as false with a message, never thrown.
#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

namespace cmerl {

enum class KernelSystemType { kEigen, kLapack, kSchur };
std::string ToString(KernelSystemType type);
bool FromString(const std::string& name, KernelSystemType* type);
std::vector<std::string> KernelSystemNames();

class KernelSystem {
 public:
  virtual ~KernelSystem() = default;
  virtual KernelSystemType type() const = 0;
  // Factors A (symmetric positive definite; only the lower triangle is read).
  virtual bool Factor(const Eigen::MatrixXd& A, std::string* error) = 0;
  // Extends A by k rows: B = A(old, new) is n × k, D = A(new, new) is k × k.
  virtual bool Append(const Eigen::MatrixXd& B, const Eigen::MatrixXd& D, std::string* error) = 0;
  // X = A⁻¹ B.
  virtual void Solve(const Eigen::MatrixXd& B, Eigen::MatrixXd* X) const = 0;
  virtual int size() const = 0;
};

std::unique_ptr<KernelSystem> CreateKernelSystem(KernelSystemType type);

}  // namespace cmerl
