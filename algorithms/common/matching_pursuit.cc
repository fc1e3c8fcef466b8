#include "algorithms/common/matching_pursuit.h"

#include <limits>

#include "backends/kernel.h"
#include "backends/symmetric_eigen.h"

namespace cmerl {

namespace {

// W = (ΨᵀΨ + λI)⁻¹ΨᵀY on the chosen columns (eq. 4.8).
Eigen::MatrixXd Backfit(const Eigen::MatrixXd& G, const std::vector<int>& basis,
                        const Eigen::MatrixXd& Y, double ridge) {
  const Eigen::MatrixXd psi = G(Eigen::all, basis);
  Eigen::MatrixXd normal = psi.transpose() * psi;
  normal.diagonal().array() += ridge;
  return normal.ldlt().solve(psi.transpose() * Y);
}

// The folds' training and test rows.
void SplitFolds(const std::vector<int>& fold_of, int folds, std::vector<std::vector<int>>* train,
                std::vector<std::vector<int>>* test) {
  train->assign(folds, {});
  test->assign(folds, {});
  for (int i = 0; i < static_cast<int>(fold_of.size()); ++i)
    for (int f = 0; f < folds; ++f) ((fold_of[i] == f) ? *test : *train)[f].push_back(i);
}

}  // namespace

MatchingPursuitFit VectorMatchingPursuit(const Eigen::MatrixXd& G, const Eigen::MatrixXd& Y,
                                         const MatchingPursuitOptions& options) {
  MatchingPursuitFit fit;
  const Eigen::Index size = G.cols();
  const Eigen::VectorXd g_sq = G.colwise().squaredNorm().transpose();
  std::vector<Eigen::RowVectorXd> weights;
  // Row j is g_jᵀR for the residue R, row-major so that updating and scoring a candidate read
  // one contiguous row. R itself is never formed: eq. 4.7 needs only GᵀR, and the loss falls by
  // exactly ½‖gᵀR‖²/‖g‖² per element.
  RowMatrix corr = G.transpose() * Y;
  Eigen::VectorXd score(size);  // eq. 4.7's ‖g_jᵀR‖² / ‖g_j‖²; −1 for elements out of play
  const auto rescore = [&] {
    for (Eigen::Index j = 0; j < size; ++j)
      score[j] = g_sq[j] > 0.0 ? corr.row(j).squaredNorm() / g_sq[j] : -1.0;
    for (const int b : fit.basis) score[b] = -1.0;  // chosen once, never again
  };
  rescore();
  // Each element needs Gᵀg. Forming GᵀG once (a gemm) beats a pass over G per element when the
  // pursuit runs long against |G|, and GᵀG is kept only while it is at most twice G's size.
  const bool use_gram =
      size <= 2 * G.rows() && size <= 8 * static_cast<Eigen::Index>(options.max_basis);
  const Eigen::MatrixXd gram = use_gram ? Eigen::MatrixXd(G.transpose() * G) : Eigen::MatrixXd();
  double loss = 0.5 * Y.squaredNorm();
  const double initial = loss;
  while (static_cast<int>(fit.basis.size()) < options.max_basis && loss > options.tolerance) {
    // The largest score; ties go to the lowest index.
    Eigen::Index best = -1;
    double best_score = 0.0;
    for (Eigen::Index j = 0; j < size; ++j)
      if (score[j] > best_score) best = j, best_score = score[j];
    // Nothing left, or no element reduces the loss beyond rounding.
    if (best < 0 || best_score <= 1e-14 * initial) break;
    score[best] = -1.0;
    fit.basis.push_back(static_cast<int>(best));
    const Eigen::RowVectorXd w = corr.row(best) / g_sq[best];  // eq. 4.3
    weights.push_back(w);
    loss -= 0.5 * best_score;  // ‖R − g wᵀ‖² = ‖R‖² − ‖gᵀR‖² / ‖g‖²
    // Gᵀ(R − g wᵀ) = GᵀR − (Gᵀg) wᵀ, row by row for the candidates still in play.
    const Eigen::VectorXd c = use_gram ? Eigen::VectorXd(gram.col(best))
                                       : Eigen::VectorXd(G.transpose() * G.col(best));
    for (Eigen::Index j = 0; j < size; ++j) {
      if (score[j] < 0.0) continue;
      corr.row(j) -= c[j] * w;
      score[j] = corr.row(j).squaredNorm() / g_sq[j];
    }
    const int d = static_cast<int>(fit.basis.size());
    if (options.backfit_every > 0 && d % options.backfit_every == 0) {
      const Eigen::MatrixXd W = Backfit(G, fit.basis, Y, options.backfit_ridge);
      for (int l = 0; l < d; ++l) weights[l] = W.row(l);
      const Eigen::MatrixXd R = Y - G(Eigen::all, fit.basis) * W;
      corr = G.transpose() * R;
      rescore();
      loss = 0.5 * R.squaredNorm();
    }
  }
  const int d = static_cast<int>(fit.basis.size());
  if (options.backfit_every > 0 && d > 0 && d % options.backfit_every != 0) {
    fit.weights = Backfit(G, fit.basis, Y, options.backfit_ridge);
  } else {
    fit.weights.resize(d, Y.cols());
    for (int l = 0; l < d; ++l) fit.weights.row(l) = weights[l];
  }
  fit.loss = 0.5 * (Y - PredictMatchingPursuit(fit, G)).squaredNorm();  // exact, not the running sum
  return fit;
}

Eigen::MatrixXd PredictMatchingPursuit(const MatchingPursuitFit& fit, const Eigen::MatrixXd& G) {
  if (fit.basis.empty()) return Eigen::MatrixXd::Zero(G.rows(), fit.weights.cols());
  return G(Eigen::all, fit.basis) * fit.weights;
}

Eigen::VectorXd CrossValidateDictionaries(const std::vector<Eigen::MatrixXd>& dictionaries,
                                          const Eigen::MatrixXd& Y, const std::vector<int>& fold_of,
                                          int folds, const MatchingPursuitOptions& options) {
  Eigen::VectorXd errors = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(dictionaries.size()));
  std::vector<std::vector<int>> train, test;
  SplitFolds(fold_of, folds, &train, &test);
  for (size_t k = 0; k < dictionaries.size(); ++k) {
    const Eigen::MatrixXd& G = dictionaries[k];
    int used = 0;
    for (int f = 0; f < folds; ++f) {
      if (train[f].empty() || test[f].empty()) continue;
      const MatchingPursuitFit fit =
          VectorMatchingPursuit(G(train[f], Eigen::all), Y(train[f], Eigen::all), options);
      const Eigen::MatrixXd miss =
          PredictMatchingPursuit(fit, G(test[f], Eigen::all)) - Y(test[f], Eigen::all);
      errors[k] += 0.5 * miss.squaredNorm() / static_cast<double>(test[f].size());
      ++used;
    }
    errors[k] = used > 0 ? errors[k] / used : std::numeric_limits<double>::infinity();
  }
  return errors;
}

Eigen::MatrixXd CrossValidateDictionariesAndRidges(
    const std::vector<Eigen::MatrixXd>& dictionaries, const Eigen::MatrixXd& Y,
    const std::vector<int>& fold_of, int folds, const MatchingPursuitOptions& options,
    const Eigen::VectorXd& ridges) {
  const Eigen::Index K = static_cast<Eigen::Index>(dictionaries.size()), L = ridges.size();
  Eigen::MatrixXd errors = Eigen::MatrixXd::Zero(K, L);
  if (options.backfit_every > 0 && options.backfit_every < options.max_basis) {
    // Backfits along the way steer the picks: one whole cross-validation per ridge.
    MatchingPursuitOptions o = options;
    for (Eigen::Index l = 0; l < L; ++l) {
      o.backfit_ridge = ridges[l];
      errors.col(l) = CrossValidateDictionaries(dictionaries, Y, fold_of, folds, o);
    }
    return errors;
  }
  MatchingPursuitOptions picks = options;
  picks.backfit_every = 0;  // the same picks; the backfit is done below, once per ridge
  std::vector<std::vector<int>> train, test;
  SplitFolds(fold_of, folds, &train, &test);
  for (Eigen::Index k = 0; k < K; ++k) {
    const Eigen::MatrixXd& G = dictionaries[k];
    int used = 0;
    for (int f = 0; f < folds; ++f) {
      if (train[f].empty() || test[f].empty()) continue;
      const MatchingPursuitFit fit =
          VectorMatchingPursuit(G(train[f], Eigen::all), Y(train[f], Eigen::all), picks);
      ++used;
      if (fit.basis.empty()) {  // nothing chosen: the prediction is 0 at every ridge
        errors.row(k).array() += 0.5 * Y(test[f], Eigen::all).squaredNorm() / test[f].size();
        continue;
      }
      // W(λ) = V (Λ + λ)⁻¹ Vᵀ ΨᵀY with ΨᵀΨ = VΛVᵀ, so the test prediction is (Ψ_test V)(…).
      const Eigen::MatrixXd psi = G(train[f], fit.basis);
      Eigen::MatrixXd V = psi.transpose() * psi;
      Eigen::VectorXd values;
      if (!SymmetricEigen(&V, &values)) {  // LAPACK did not converge: this σ cannot be scored
        errors.row(k).setConstant(std::numeric_limits<double>::infinity());
        break;
      }
      const Eigen::MatrixXd projected = V.transpose() * (psi.transpose() * Y(train[f], Eigen::all));
      const Eigen::MatrixXd test_v = G(test[f], fit.basis) * V;
      const Eigen::MatrixXd y_test = Y(test[f], Eigen::all);
      for (Eigen::Index l = 0; l < L; ++l) {
        const Eigen::VectorXd inv = (values.array().max(0.0) + ridges[l]).inverse();
        errors(k, l) += 0.5 * (test_v * (inv.asDiagonal() * projected) - y_test).squaredNorm() /
                        static_cast<double>(test[f].size());
      }
    }
    if (used > 0 && errors.row(k).allFinite())
      errors.row(k) /= used;
    else
      errors.row(k).setConstant(std::numeric_limits<double>::infinity());
  }
  return errors;
}

}  // namespace cmerl
