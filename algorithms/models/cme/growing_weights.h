#pragma once
// CME-Schur's raw support weights kept between appends. The planner asks for
//   α_a = A⁻¹ k(X, Q_a),  A = K + κI,  Q_a = S' × a  (one column per support state),
// every iteration. Between relearns κ and σ_SA are fixed and X and S' grow by m rows at the end,
// so instead of solving all n·|A| columns again (O(n³|A|)) the old columns are corrected by the
// block inverse of A⁺ = [A B; Bᵀ D + κI] (B = k(X, X_new), D = k(X_new, X_new)):
//   E = A⁻¹B,   S = D + κI − BᵀE  (the Schur complement, m × m),
//   β = S⁻¹(k(X_new, Q) − Bᵀα),   α⁺ = [α − Eβ; β],
// 4nm|Q| flops, and only the new queries' columns are solved. Exact in exact arithmetic for the
// exact backends (eigen, lapack, schur); the approximate ones (cholmod's taper, the low rank)
// solve a different matrix than this formula assumes, so the CME does not use it for them.
//
// With the action-factored weights the CME solves afresh instead where that costs less (many
// actions: CmeModel::FreshSupportWeightsAreCheaper).
//
// Memory: |A| matrices of n × |Q| doubles, held with capacity (grown by 1.25× when full) so an
// iteration writes into pages it already touched (first touch costs ~2.3 s/GiB here). Beyond
// `max_doubles` cached entries it declines and the CME solves from scratch as before. The new
// columns through the factored weights come in chunks of about |Q|/|A| states, so their
// buffers (kept by ActionFactoredWeights) hold about two more n × |Q| matrices.
#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "algorithms/models/cme/action_factored_weights.h"
#include "backends/kernel.h"
#include "backends/kernel_system.h"

namespace cmerl {

class GrowingWeights {
 public:
  explicit GrowingWeights(long long max_doubles) : max_doubles_(max_doubles) {}

  // Forgets the cached weights (a relearn changed σ_SA or κ, or the data did not grow).
  void Clear();

  // A capacity hint: the weights will grow to at most rows × cols per action, so each buffer is
  // allocated once (untouched pages cost nothing until written). Ignored beyond max_doubles,
  // where Refresh declines.
  void Reserve(Eigen::Index rows, Eigen::Index cols, int actions);

  // Grows the system from X (n rows) by X_new and, when weights for exactly n rows are cached,
  // prepares the next Refresh's update: E from the append (KernelSystem::AppendKernelSolving,
  // so a schur backend forms A⁻¹B once) and the factor of S.
  bool Append(KernelSystem* system, const GaussianKernel& kernel, const RowMatrix& X,
              const RowMatrix& X_new, double ridge, std::string* error);

  // Brings the cached weights to the system's size for `queries` (one matrix of state-action rows
  // per action, whose first rows are the cached queries when one append separates them):
  // updated by the block formula when Append prepared it, else solved. False (and nothing
  // cached) when they would exceed max_doubles. With `factored` ready for the system, every
  // action's Bᵀα (as Eᵀk(X, Q)) and new queries' columns come from it at once (2nmq and 2n²c
  // flop for c new states, instead of that per action); `states` are then the queries' states
  // (row i of every queries[a]).
  bool Refresh(const KernelSystem& system, const std::vector<RowMatrix>& queries,
               const ActionFactoredWeights* factored = nullptr, const RowMatrix* states = nullptr);

  // The raw weights of action a after Refresh: n × |Q|, one column per query.
  Eigen::Block<Eigen::MatrixXd> Weights(int a) { return alpha_[a].topLeftCorner(rows_, cols_); }
  // A scratch n × |Q| buffer with the same capacity, for the dense contractions' in-place work
  // (the L1 projection reads Weights(a) as it is: CmeModel::ProjectedWeights).
  Eigen::Block<Eigen::MatrixXd> Scratch();

  // How many of the last Refresh's columns were updated (rather than solved), for the tests.
  Eigen::Index updated_columns() const { return updated_columns_; }

 private:
  long long max_doubles_;
  std::vector<Eigen::MatrixXd> alpha_;  // per action, capacity ≥ rows_ × cols_
  Eigen::MatrixXd scratch_;
  Eigen::Index rows_ = 0, cols_ = 0;  // the cached weights' size (0 × 0: nothing cached)
  Eigen::Index updated_columns_ = 0;

  // What Append prepared, valid for cached weights of `from_rows` rows.
  struct Pending {
    bool valid = false;
    Eigen::Index from_rows = 0;
    RowMatrix X_new;
    Eigen::MatrixXd B, E;  // n × m
    Eigen::LLT<Eigen::MatrixXd> schur;
    GaussianKernel kernel;
  } pending_;
};

}  // namespace cmerl
