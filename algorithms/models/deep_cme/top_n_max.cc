#include "algorithms/models/deep_cme/top_n_max.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace cmerl {

TopNMaxResult TopNMax(const Eigen::Ref<const Eigen::VectorXd>& logits, int n) {
  const int m = static_cast<int>(logits.size());
  const int keep = std::min(n, m);
  TopNMaxResult out;
  out.index.resize(m);
  std::iota(out.index.begin(), out.index.end(), 0);
  const auto larger = [&](int a, int b) {
    return logits[a] > logits[b] || (logits[a] == logits[b] && a < b);
  };
  // `larger` is a strict total order (ties by index), so the N largest, sorted, are one
  // sequence however they are found: selecting them in O(m) and sorting only those gives
  // partial_sort's result without its heap over the whole row (ACCME's rollouts ask for
  // |A| × states rows of |C| logits each step).
  if (keep < m)
    std::nth_element(out.index.begin(), out.index.begin() + (keep - 1), out.index.end(), larger);
  out.index.resize(keep);
  std::sort(out.index.begin(), out.index.end(), larger);
  out.probability.resize(keep);
  const double top = logits[out.index[0]];  // subtracted for overflow-free exponentials
  for (int i = 0; i < keep; ++i) out.probability[i] = std::exp(logits[out.index[i]] - top);
  out.probability /= out.probability.sum();
  return out;
}

Eigen::VectorXd TopNMaxBackward(const TopNMaxResult& forward,
                                const Eigen::Ref<const Eigen::VectorXd>& alpha_gradient) {
  const Eigen::VectorXd& p = forward.probability;
  return p.cwiseProduct(alpha_gradient.array().matrix() -
                        Eigen::VectorXd::Constant(p.size(), p.dot(alpha_gradient)));
}

}  // namespace cmerl
