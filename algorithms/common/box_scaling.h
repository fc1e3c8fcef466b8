#pragma once
// Inputs of one scale for a neural network: each coordinate mapped affinely from [lo, hi] to
// [−1, 1] (a zero-width range is only centred). The deep CMEs scale state and action value by
// the MDP's state box and action range, DQN the state by the box.
#include <Eigen/Dense>

#include "backends/kernel.h"

namespace cmerl {

class BoxScaling {
 public:
  BoxScaling() = default;
  BoxScaling(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi)
      : offset_(0.5 * (lo + hi)),
        scale_((hi - lo).unaryExpr([](double w) { return w > 0.0 ? 2.0 / w : 1.0; })) {}
  RowMatrix Apply(RowMatrix x) const {
    x.rowwise() -= offset_.transpose();
    x.array().rowwise() *= scale_.transpose().array();
    return x;
  }

 private:
  Eigen::VectorXd offset_, scale_;
};

}  // namespace cmerl
