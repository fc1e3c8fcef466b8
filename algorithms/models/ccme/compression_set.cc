#include "algorithms/models/ccme/compression_set.h"

#include <cmath>

namespace cmerl {

bool CompressionSet::Project(const Eigen::VectorXd& s, bool stop_above, Eigen::VectorXd* l,
                             double* squared, std::string* error) {
  const int m = size();
  l->resize(m);
  for (int i = 0; i < m; ++i) (*l)[i] = kernel_(states_.row(i).transpose(), s);
  if (m > 0) factor_.triangularView<Eigen::Lower>().solveInPlace(*l);
  const double outside = std::max(0.0, 1.0 + kRidge - l->squaredNorm());
  *squared = m == 0 ? 1.0 : outside;
  if (m == 0 || (stop_above && outside > delta_ * delta_)) return true;
  if (lasso_size_ != m) {
    if (!lasso_) lasso_ = CreateConstrainedLasso(lasso_options_, error);
    if (!lasso_ || !lasso_->Setup(factor_.transpose(), error)) return false;
    lasso_size_ = m;
  }
  Eigen::MatrixXd b;
  if (!lasso_->Solve(*l, 1.0, &b, nullptr, error)) return false;
  *squared = outside + (factor_.transpose() * b - *l).squaredNorm();
  return true;
}

bool CompressionSet::Distance(const Eigen::VectorXd& s, double* distance, std::string* error) {
  Eigen::VectorXd l;
  double squared;
  if (!Project(s, false, &l, &squared, error)) return false;
  *distance = std::sqrt(squared);
  return true;
}

bool CompressionSet::Augment(const RowMatrix& candidates, int* added, std::string* error) {
  *added = 0;
  Eigen::VectorXd l;
  for (Eigen::Index k = 0; k < candidates.rows(); ++k) {
    double squared;
    if (!Project(candidates.row(k).transpose(), true, &l, &squared, error)) return false;
    if (size() > 0 && squared <= delta_ * delta_) continue;
    const int m = size();
    const double diagonal = std::sqrt(std::max(1.0 + kRidge - l.squaredNorm(), kRidge));
    factor_.conservativeResize(m + 1, m + 1);
    factor_.row(m).head(m) = l.transpose();
    factor_.col(m).head(m).setZero();
    factor_(m, m) = diagonal;
    states_.conservativeResize(m + 1, candidates.cols());
    states_.row(m) = candidates.row(k);
    ++*added;
  }
  return true;
}

}  // namespace cmerl
