#include "algorithms/models/deep_cme/rkhs_loss.h"

#include <algorithm>

#include "algorithms/models/deep_cme/top_n_max.h"

namespace cmerl {

RkhsLossGradient ComputeRkhsLoss(const RowMatrix& psi, const RowMatrix& W,
                                 const Eigen::MatrixXd& L_CC, const RowMatrix& L_cs, int kept) {
  const Eigen::Index B = psi.rows(), d = psi.cols(), m = W.rows();
  RowMatrix logits = psi * W.leftCols(d).transpose();
  logits.rowwise() += W.col(d).transpose();
  RkhsLossGradient out;
  std::vector<TopNMaxResult> top(B);
  std::vector<int> slot(m, -1);
  for (Eigen::Index b = 0; b < B; ++b) {
    top[b] = TopNMax(logits.row(b).transpose(), kept);
    for (int j : top[b].index)
      if (slot[j] < 0) {
        slot[j] = 0;
        out.active.push_back(j);
      }
  }
  std::sort(out.active.begin(), out.active.end());
  for (size_t k = 0; k < out.active.size(); ++k) slot[out.active[k]] = static_cast<int>(k);
  // dℓ/dα_b = (L_CC α_b − L_Cs′_b)/B on α_b's support, then through the softmax Jacobian.
  // A dense softmax takes L_CC α_b for the whole minibatch in one product.
  const bool dense = static_cast<Eigen::Index>(out.active.size()) == m && kept >= m;
  RowMatrix L_alpha;
  if (dense) {
    RowMatrix alpha = RowMatrix::Zero(B, m);
    for (Eigen::Index b = 0; b < B; ++b) alpha(b, top[b].index) = top[b].probability.transpose();
    L_alpha.noalias() = alpha * L_CC;  // L_CC is symmetric
  }
  RowMatrix grad_logits = RowMatrix::Zero(B, static_cast<Eigen::Index>(out.active.size()));
  for (Eigen::Index b = 0; b < B; ++b) {
    const auto& idx = top[b].index;
    const Eigen::VectorXd& p = top[b].probability;
    const Eigen::VectorXd Lp =
        dense ? Eigen::VectorXd(L_alpha(b, idx).transpose()) : Eigen::VectorXd(L_CC(idx, idx) * p);
    const Eigen::VectorXd l = L_cs(b, idx).transpose();
    out.loss += 0.5 * (p.dot(Lp) - 2.0 * p.dot(l) + 1.0) / static_cast<double>(B);
    const Eigen::VectorXd g = TopNMaxBackward(top[b], (Lp - l) / static_cast<double>(B));
    for (size_t k = 0; k < idx.size(); ++k) grad_logits(b, slot[idx[k]]) = g[k];
  }
  const RowMatrix W_active = W(out.active, Eigen::all);
  out.psi.noalias() = grad_logits * W_active.leftCols(d);
  out.W.resize(static_cast<Eigen::Index>(out.active.size()), d + 1);
  out.W.leftCols(d).noalias() = grad_logits.transpose() * psi;
  out.W.col(d) = grad_logits.colwise().sum().transpose();
  return out;
}

}  // namespace cmerl
