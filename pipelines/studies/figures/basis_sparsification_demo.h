#pragma once
// Figure A.1 (thesis App. A.1.5): two ways to choose CCME's state-action basis B, compared by
// the test error of the embedding they give.
//   Regression MP   approximate matching pursuit regression (§5.1.1, Alg 20) straight to |B|;
//   RKHS-norm MP    a dense embedding first (regression MP to |B| = 300 on mountain car, 600 on
//                   cart-pole), then sparsified to |B| by matching pursuit in the RKHS norm
//                   (Alg 24, algorithms/common/rkhs_norm_pursuit.h), which needs no data.
// Both backfit their final weights in the primal (ridge n·λ on the training data), so they differ
// only in the basis. The data are the 2000 transitions CCME collects in its own explorative
// loop (fig5_1's or fig5_2's run); each of `sets` times, 1000 of them drawn without replacement
// train and the other 1000 test. Targets, as CCME's (§5.1.1): the incomplete-Cholesky
// coordinates p(s′) of the state kernel L over the training successors (rank ≤ 200), extended
// to test successors through the same pivots, p(s) = G_I⁻¹ l_I(s). The test error is the mean
// over test transitions of ‖p(s′) − Wᵀψ_B(s, a)‖², the squared RKHS distance between φ(s′)
// and the embedding within the pivots' span. σ_SA comes from 5-fold matching-pursuit CV
// (Alg 9) over 8 log-spaced bandwidths in [0.01, 5] on the first set, then stays.
#include <cstdint>
#include <string>
#include <vector>

namespace cmerl {

struct SparsificationTask {
  std::string mdp;                      // the panel's title
  std::string experiment, run;          // whose loop collects the data
  std::vector<int> sizes;               // |B| drawn
  int dense_size = 0;                   // the embedding the RKHS-norm pursuit sparsifies
};

// Mountain car: fig5_1/ccme, |B| ∈ {5, 25, 50, 100, 200} from 300; cart-pole: fig5_2/ccme,
// {10, 50, 100, 200, 500} from 600 (App. A.1.5).
std::vector<SparsificationTask> ThesisSparsificationTasks();

struct BasisSparsificationOptions {
  int sets = 10;
  int train = 1000;               // the rest of the collected data test
  int collect_iterations = 10;    // 200 transitions each
  int cholesky_rank = 200;        // m_chol
  double lambda = 1e-6;           // the backfit's ridge is n·λ
  std::uint64_t seed = 1;
};

struct SparsificationErrors {
  std::string mdp;
  int samples = 0;                        // transitions collected
  double bandwidth = 0.0;                 // σ_SA
  std::vector<std::vector<double>> regression, rkhs_norm;  // [size index][set]
  std::vector<double> dense;              // the dense embedding's error per set
};

bool RunBasisSparsification(const SparsificationTask& task,
                            const BasisSparsificationOptions& options, SparsificationErrors* out,
                            std::string* error);

// Every thesis task; writes DIR/figA_1.csv (mdp, method, |B|, mean test error with its 95%
// t-interval over the sets, σ_SA) and DIR/figA_1.png|svg.
bool WriteBasisSparsificationDemo(const BasisSparsificationOptions& options,
                                  const std::string& dir, std::string* error);

}  // namespace cmerl
