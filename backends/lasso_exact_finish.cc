#include "backends/lasso_exact_finish.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace cmerl {

namespace {

struct SignedSupport {
  std::vector<int> atoms;
  std::vector<double> signs;
  Eigen::VectorXd SignVector() const {
    return Eigen::Map<const Eigen::VectorXd>(signs.data(), static_cast<Eigen::Index>(signs.size()));
  }
};

// The KKT system on the support: b_S = G_SS⁻¹(c_S − λs) with λ set by sᵀb_S = r,
// λ = (sᵀG_SS⁻¹c_S − r) / (sᵀG_SS⁻¹s). False when G_SS is not positive definite.
bool SolveOnSupport(const Eigen::MatrixXd& G, const Eigen::VectorXd& c, double radius,
                    const SignedSupport& S, Eigen::VectorXd* b_support, double* lambda) {
  const Eigen::LLT<Eigen::MatrixXd> llt(G(S.atoms, S.atoms));
  if (llt.info() != Eigen::Success) return false;
  const Eigen::VectorXd s = S.SignVector();
  const Eigen::VectorXd u = llt.solve(c(S.atoms)), w = llt.solve(s);
  const double sw = s.dot(w);
  if (!(sw > 0.0)) return false;
  *lambda = (s.dot(u) - radius) / sw;
  *b_support = u - *lambda * w;
  return b_support->allFinite() && std::isfinite(*lambda);
}

// The optimality conditions of b (support S, multiplier λ): signs as assumed, λ ≥ 0, and
// |c_j − (Gb)_j| ≤ λ off S, each to `slack`. Returns the worst violator off S (−1: none), or −2
// when a sign or λ is wrong.
int WorstViolator(const Eigen::MatrixXd& G, const Eigen::VectorXd& c, const SignedSupport& S,
                  const Eigen::VectorXd& b_support, double lambda, double slack) {
  if (lambda < -slack) return -2;
  for (size_t k = 0; k < S.atoms.size(); ++k)
    if (!(b_support[k] * S.signs[k] > 0.0)) return -2;
  const Eigen::VectorXd gradient = c - G(Eigen::all, S.atoms) * b_support;
  std::vector<bool> in(c.size(), false);
  for (int j : S.atoms) in[j] = true;
  int worst = -1;
  double worst_excess = slack;
  for (Eigen::Index j = 0; j < c.size(); ++j) {
    const double excess = std::abs(gradient[j]) - lambda;
    if (!in[j] && excess > worst_excess) worst = static_cast<int>(j), worst_excess = excess;
  }
  return worst;
}

// The lasso path by homotopy (LARS with the lasso modification; Osborne, Presnell & Turlach
// 2000, Efron et al. 2004) from λ_max: on a stretch with support S and signs s,
// G_SS b_S = c_S − λs, so b_S moves by t·G_SS⁻¹s as λ falls by t, until an atom off S reaches
// |c_j − (Gb)_j| = λ (it joins), a coefficient reaches 0 (it leaves), or ‖b‖₁ reaches the
// radius. Returns the signed support there; false if the path does not reach it.
bool SupportByHomotopy(const Eigen::MatrixXd& G, const Eigen::VectorXd& c, double radius,
                       SignedSupport* S) {
  const Eigen::Index m = c.size();
  Eigen::VectorXd b = Eigen::VectorXd::Zero(m), g = c;  // g = c − Gb, kept in step
  Eigen::Index first;
  double lambda = c.cwiseAbs().maxCoeff(&first);
  *S = {{static_cast<int>(first)}, {c[first] > 0 ? 1.0 : -1.0}};
  for (Eigen::Index step = 0; step < 4 * m + 10; ++step) {
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(G(S->atoms, S->atoms));
    const Eigen::VectorXd d = ldlt.solve(S->SignVector());
    const Eigen::VectorXd a = G(Eigen::all, S->atoms) * d;
    const double slope = S->SignVector().dot(d);
    if (!(slope > 0.0) || !d.allFinite()) return false;
    double t = (radius - b.lpNorm<1>()) / slope;
    int join = -1, leave = -1;
    std::vector<bool> in(m, false);
    for (int j : S->atoms) in[j] = true;
    for (Eigen::Index j = 0; j < m; ++j) {
      if (in[j]) continue;
      for (double sign : {1.0, -1.0}) {  // sign·(g_j − t a_j) = λ − t
        const double denominator = 1.0 - sign * a[j];
        if (denominator <= 1e-15) continue;
        const double tj = (lambda - sign * g[j]) / denominator;
        if (tj > 1e-15 && tj < t) t = tj, join = static_cast<int>(j), leave = -1;
      }
    }
    for (size_t k = 0; k < S->atoms.size(); ++k) {
      const double tk = -b[S->atoms[k]] / d[k];
      if (tk > 1e-15 && tk < t) t = tk, leave = static_cast<int>(k), join = -1;
    }
    if (t > lambda) return false;  // λ would reach 0 first: the constraint does not bind
    for (size_t k = 0; k < S->atoms.size(); ++k) b[S->atoms[k]] += t * d[k];
    g -= t * a;
    lambda -= t;
    if (join < 0 && leave < 0) return true;
    if (join >= 0) {
      S->atoms.push_back(join);
      S->signs.push_back(g[join] > 0 ? 1.0 : -1.0);
    } else {
      b[S->atoms[leave]] = 0.0;
      S->atoms.erase(S->atoms.begin() + leave);
      S->signs.erase(S->signs.begin() + leave);
    }
  }
  return false;
}

// b = the optimum on `support` when it satisfies every condition above (to `slack`, relative to
// the problem's own scale); *b untouched otherwise.
bool AcceptSupport(const Eigen::MatrixXd& G, const Eigen::VectorXd& c, double radius,
                   const SignedSupport& support, Eigen::VectorXd* b) {
  const double slack = 1e-10 * std::max(1.0, c.cwiseAbs().maxCoeff());
  Eigen::VectorXd b_support;
  double lambda = 0.0;
  if (support.atoms.empty() || !SolveOnSupport(G, c, radius, support, &b_support, &lambda) ||
      WorstViolator(G, c, support, b_support, lambda, slack) != -1)
    return false;
  b->setZero();
  (*b)(support.atoms) = b_support;
  return true;
}

}  // namespace

bool FinishLassoExactly(const Eigen::MatrixXd& G, const Eigen::VectorXd& c, double radius,
                        Eigen::VectorXd* b) {
  const Eigen::Index m = b->size();
  if (!(radius > 0.0) || m == 0) return false;
  SignedSupport S;
  for (Eigen::Index j = 0; j < m; ++j)
    if ((*b)[j] != 0.0) S.atoms.push_back(static_cast<int>(j)), S.signs.push_back((*b)[j] > 0 ? 1 : -1);
  // Near the optimum the iterative solution has its support and signs; else the path finds them.
  if (AcceptSupport(G, c, radius, S, b)) return true;
  return SupportByHomotopy(G, c, radius, &S) && AcceptSupport(G, c, radius, S, b);
}

bool SolveLassoByHomotopy(const Eigen::MatrixXd& G, const Eigen::VectorXd& c, double radius,
                          Eigen::VectorXd* b) {
  SignedSupport path;
  if (!(radius > 0.0) || c.size() == 0 || !SupportByHomotopy(G, c, radius, &path)) return false;
  // In the atoms' order, as FinishLassoExactly reads an iterative solution's support: the same
  // support gives the same KKT solve, bit for bit.
  std::vector<int> order(path.atoms.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::sort(order.begin(), order.end(), [&](int x, int y) { return path.atoms[x] < path.atoms[y]; });
  SignedSupport sorted;
  for (int k : order) sorted.atoms.push_back(path.atoms[k]), sorted.signs.push_back(path.signs[k]);
  return AcceptSupport(G, c, radius, sorted, b);
}

}  // namespace cmerl
