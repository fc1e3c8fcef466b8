#include "algorithms/common/kernel_basis.h"

#include <algorithm>
#include <numeric>

#include "algorithms/common/cross_validation.h"

namespace cmerl {

std::vector<int> EvaluationSubset(int n, int max, Rng& rng) {
  std::vector<int> eval(n);
  std::iota(eval.begin(), eval.end(), 0);
  if (n > max) {
    std::shuffle(eval.begin(), eval.end(), rng);
    eval.resize(max);
    std::sort(eval.begin(), eval.end());
  }
  return eval;
}

bool LearnKernelBasis(const KernelBasisProblem& p, const MatchingPursuitOptions& options, Rng& rng,
                      KernelBasis* out, std::string* error) {
  RowMatrix candidates(p.previous.rows() + p.fresh.rows(), p.points.cols());
  if (p.previous.rows() > 0) candidates.topRows(p.previous.rows()) = p.previous;
  candidates.bottomRows(p.fresh.rows()) = p.fresh;
  std::vector<Eigen::MatrixXd> dictionaries;
  for (double s : p.bandwidths) {
    RowMatrix g;
    GramMatrix({p.scaling, s}, p.points, candidates, &g);
    dictionaries.emplace_back(std::move(g));
  }
  const int n = static_cast<int>(p.points.rows());
  Eigen::Index best = 0, best_ridge = 0;
  MatchingPursuitOptions final_options = options;
  if (p.ridges.size() > 0) {
    if (dictionaries.size() > 1 || p.ridges.size() > 1)
      CrossValidateDictionariesAndRidges(dictionaries, p.targets, AssignFolds(n, p.folds, rng),
                                         p.folds, options, p.ridges)
          .minCoeff(&best, &best_ridge);
    final_options.backfit_ridge = p.ridges[best_ridge];
    if (final_options.backfit_every == 0) final_options.backfit_every = options.max_basis;
  } else if (dictionaries.size() > 1) {
    CrossValidateDictionaries(dictionaries, p.targets, AssignFolds(n, p.folds, rng), p.folds,
                              options)
        .minCoeff(&best);
  }
  const MatchingPursuitFit fit =
      VectorMatchingPursuit(dictionaries[best], p.targets, final_options);
  if (fit.basis.empty()) {
    *error = "matching pursuit found no basis (are the targets all zero?)";
    return false;
  }
  out->centres = candidates(fit.basis, Eigen::all);
  out->bandwidth = p.bandwidths[best];
  out->ridge = final_options.backfit_ridge;
  out->weights = fit.weights;
  return true;
}

}  // namespace cmerl
