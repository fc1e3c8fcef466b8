#include "algorithms/common/rkhs_norm_pursuit.h"

namespace cmerl {

RkhsNormPursuit RkhsNormMatchingPursuit(const Eigen::MatrixXd& K, const Eigen::MatrixXd& W,
                                        int max_basis) {
  const Eigen::Index d = K.rows();
  RkhsNormPursuit out;
  Eigen::MatrixXd R = K * W;  // r(b_j) = h(b_j), row j
  // ‖h − f‖²_H with f's coefficients over the centres: cᵀKc for c = W − (f's weights).
  Eigen::MatrixXd c = W;
  std::vector<bool> taken(d, false);
  std::vector<Eigen::RowVectorXd> chosen;
  while (static_cast<int>(out.basis.size()) < max_basis) {
    Eigen::Index best = -1;
    double gain = 0.0;
    for (Eigen::Index j = 0; j < d; ++j) {
      if (taken[j] || !(K(j, j) > 0.0)) continue;
      const double g = R.row(j).squaredNorm() / K(j, j);  // eq. A.9: the decrease of ‖r‖²_H
      if (g > gain) {
        gain = g;
        best = j;
      }
    }
    if (best < 0) break;  // nothing lowers the residue
    const Eigen::RowVectorXd w = R.row(best) / K(best, best);  // eq. A.8
    R -= K.col(best) * w;                                       // Alg 24 line 11
    c.row(best) -= w;
    taken[best] = true;
    out.basis.push_back(static_cast<int>(best));
    chosen.push_back(w);
    out.residual.push_back((c.transpose() * K * c).trace());
  }
  out.weights.resize(static_cast<Eigen::Index>(chosen.size()), W.cols());
  for (size_t l = 0; l < chosen.size(); ++l) out.weights.row(static_cast<Eigen::Index>(l)) = chosen[l];
  return out;
}

}  // namespace cmerl
