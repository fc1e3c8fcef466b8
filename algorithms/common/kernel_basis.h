#pragma once
// A basis of Gaussian kernels centred at data points, maintained by matching pursuit as the
// data grow (thesis Alg 16 and 17 for PCME's ψ and φ, Alg 20 for CCME's B): the dictionary is
// the previous centres plus the newly collected points, all at one bandwidth; a full update
// chooses that bandwidth from a grid by matching-pursuit cross-validation (Alg 9, one
// dictionary per σ; with the backfit's ridge when one is given), a quick update keeps the
// previous one (a one-point grid).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "algorithms/common/matching_pursuit.h"
#include "backends/base/random.h"
#include "backends/kernel.h"

namespace cmerl {

// D_eval (Alg 16 line 17, Alg 20 line 17): all of 0 … n−1 when n ≤ max, else a seeded subset of
// max of them, sorted.
std::vector<int> EvaluationSubset(int n, int max, Rng& rng);

struct KernelBasisProblem {
  RowMatrix previous;          // the centres so far (may have no rows)
  RowMatrix fresh;             // the new candidate centres
  RowMatrix points;            // where the targets are given
  Eigen::MatrixXd targets;     // points.rows() × p
  Eigen::VectorXd scaling;     // the kernel's diag(M)
  Eigen::VectorXd bandwidths;  // σ candidates; more than one are cross-validated
  // Backfit ridges, cross-validated jointly with σ when there is more than one candidate pair,
  // and the chosen one backfits the weights at the end (eq. 4.8). Empty: no CV over the
  // ridge, options.backfit_ridge and options.backfit_every as given.
  Eigen::VectorXd ridges;
  int folds = 5;
};

struct KernelBasis {
  RowMatrix centres;        // the chosen dictionary elements, in the order chosen
  double bandwidth = 0.0;   // their common σ
  double ridge = 0.0;       // the backfit's ridge (options.backfit_ridge without p.ridges)
  Eigen::MatrixXd weights;  // centres.rows() × p: the pursuit's (or backfit's) weights
};

// Fails with a one-line message when the pursuit chooses nothing (all-zero targets).
bool LearnKernelBasis(const KernelBasisProblem& problem, const MatchingPursuitOptions& options,
                      Rng& rng, KernelBasis* out, std::string* error);

}  // namespace cmerl
