#include "pipelines/studies/diagnostics/action_ranking.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "algorithms/planning/greedy_action.h"

namespace cmerl {

namespace {

// Ranks 0..n−1 by value, ties sharing their mean rank.
Eigen::VectorXd Ranks(const Eigen::VectorXd& x) {
  const Eigen::Index n = x.size();
  std::vector<Eigen::Index> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](Eigen::Index i, Eigen::Index j) { return x[i] < x[j]; });
  Eigen::VectorXd rank(n);
  for (Eigen::Index lo = 0; lo < n;) {
    Eigen::Index hi = lo + 1;
    while (hi < n && x[order[hi]] == x[order[lo]]) ++hi;
    for (Eigen::Index k = lo; k < hi; ++k) rank[order[k]] = 0.5 * (lo + hi - 1);
    lo = hi;
  }
  return rank;
}

double StandardDeviation(const Eigen::VectorXd& x) {
  return std::sqrt((x.array() - x.mean()).square().mean());
}

// V̂ at every row of `next`: the plan's greedy value, 0 where the state is absorbing (counted in
// *absorbed). In blocks, so that a block's weights for every action stay a few hundred MB.
Eigen::VectorXd PlanValues(const Mdp& mdp, const PseudoMdpGreedyPolicy& policy,
                           const RowMatrix& next, int* absorbed) {
  constexpr Eigen::Index kBlock = 128;
  Eigen::VectorXd v(next.rows());
  for (Eigen::Index i = 0; i < next.rows(); i += kBlock) {
    const Eigen::Index rows = std::min(kBlock, next.rows() - i);
    v.segment(i, rows) = policy.ActionValues(next.middleRows(i, rows)).rowwise().maxCoeff();
  }
  for (Eigen::Index i = 0; i < next.rows(); ++i)
    if (mdp.IsAbsorbing(next.row(i).transpose())) v[i] = 0.0, ++*absorbed;
  return v;
}

}  // namespace

double SpearmanCorrelation(const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  const Eigen::VectorXd rx = Ranks(x), ry = Ranks(y);
  const Eigen::ArrayXd dx = rx.array() - rx.mean(), dy = ry.array() - ry.mean();
  const double sxx = dx.square().sum(), syy = dy.square().sum();
  if (sxx == 0.0 || syy == 0.0) return 0.0;
  return (dx * dy).sum() / std::sqrt(sxx * syy);
}

Eigen::MatrixXd LookaheadValues(const Mdp& mdp, const PseudoMdpGreedyPolicy& policy,
                                const RowMatrix& states, int samples, Rng& rng,
                                Eigen::MatrixXd* first, Eigen::MatrixXd* second,
                                double* absorbed) {
  const int m = static_cast<int>(states.rows()), actions = mdp.NumActions();
  // Successor (i, a, k) is row (i·|A| + a)·K + k.
  RowMatrix next(static_cast<Eigen::Index>(m) * actions * samples, mdp.StateDim());
  for (int i = 0; i < m; ++i)
    for (int a = 0; a < actions; ++a)
      for (int k = 0; k < samples; ++k)
        next.row((static_cast<Eigen::Index>(i) * actions + a) * samples + k) =
            mdp.Step(states.row(i).transpose(), a, rng).transpose();
  int crashed = 0;
  const Eigen::VectorXd v = PlanValues(mdp, policy, next, &crashed);
  if (absorbed) *absorbed = next.rows() > 0 ? crashed / static_cast<double>(next.rows()) : 0.0;
  const int half = samples / 2;
  Eigen::MatrixXd q(m, actions);
  if (first) first->resize(m, actions);
  if (second) second->resize(m, actions);
  for (int i = 0; i < m; ++i)
    for (int a = 0; a < actions; ++a) {
      const double r = mdp.Reward(states.row(i).transpose(), a);
      const auto vs = v.segment((static_cast<Eigen::Index>(i) * actions + a) * samples, samples);
      q(i, a) = r + policy.gamma() * vs.mean();
      if (first && half > 0) (*first)(i, a) = r + policy.gamma() * vs.head(half).mean();
      if (second && half > 0)
        (*second)(i, a) = r + policy.gamma() * vs.tail(samples - half).mean();
    }
  return q;
}

ActionRanking RankActions(const Mdp& mdp, const PseudoMdpGreedyPolicy& policy,
                          const RowMatrix& states, int samples, Rng& rng) {
  const int m = static_cast<int>(states.rows());
  ActionRanking out;
  out.states = m;
  out.samples = samples;
  if (m == 0 || samples < 1) return out;
  Eigen::MatrixXd first, second;
  const Eigen::MatrixXd q_lookahead =
      LookaheadValues(mdp, policy, states, samples, rng, &first, &second, &out.absorbed_fraction);
  const Eigen::MatrixXd q_model = policy.ActionValues(states);
  for (int i = 0; i < m; ++i) {
    const Eigen::VectorXd q_hat = q_model.row(i).transpose();
    const Eigen::VectorXd q_real = q_lookahead.row(i).transpose();
    const double best = q_real.maxCoeff(), chosen = q_real[GreedyAction(q_hat)];
    out.top_agreement += chosen == best;
    out.regret_greedy += best - chosen;
    out.regret_random += best - q_real.mean();
    out.spread_model += StandardDeviation(q_hat);
    out.spread_real += StandardDeviation(q_real);
    if (q_real.minCoeff() == best) continue;  // every action alike: nothing to rank
    ++out.ranked;
    out.spearman_mean += SpearmanCorrelation(q_hat, q_real);
    if (samples >= 2)
      out.split_half_spearman += SpearmanCorrelation(first.row(i).transpose(),
                                                     second.row(i).transpose());
  }
  for (double* x : {&out.top_agreement, &out.regret_greedy, &out.regret_random,
                    &out.spread_model, &out.spread_real})
    *x /= m;
  for (double* x : {&out.spearman_mean, &out.split_half_spearman})
    *x /= std::max(out.ranked, 1);
  return out;
}

std::vector<int> LookaheadPolicy::ActMany(const RowMatrix& states) const {
  const Eigen::MatrixXd q = LookaheadValues(mdp_, policy_, states, samples_, rng_);
  std::vector<int> best(q.rows());
  for (Eigen::Index i = 0; i < q.rows(); ++i) best[i] = GreedyAction(q.row(i));
  return best;
}

int LookaheadPolicy::Act(const State& s) const {
  return ActMany(RowMatrix(s.transpose())).front();
}

}  // namespace cmerl
