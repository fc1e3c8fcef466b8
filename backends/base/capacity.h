#pragma once
// Matrices that grow every iteration (kernel systems, CME-Schur's support weights) keep their
// storage with capacity: a fresh n² buffer costs its first touch (~2.3 s/GiB on these machines)
// on top of the copy, every append.
#include <Eigen/Dense>
#include <algorithm>

#include "backends/base/heap_reuse.h"

namespace cmerl {

// Grows *m to at least rows × cols (by at least 1.25× in a dimension that must grow), keeping
// its top-left block; the rest of a new buffer is uninitialised.
inline void ReserveTopLeft(Eigen::MatrixXd* m, Eigen::Index rows, Eigen::Index cols) {
  if (m->rows() >= rows && m->cols() >= cols) return;
  const auto grow = [](Eigen::Index have, Eigen::Index need) {
    return have >= need ? have : std::max(need, have + have / 4);
  };
  Eigen::MatrixXd bigger(grow(m->rows(), rows), grow(m->cols(), cols));
  AdviseHugePages(bigger.data(), sizeof(double) * bigger.size());  // before the copy touches it
  const Eigen::Index r = std::min(m->rows(), rows), c = std::min(m->cols(), cols);
  bigger.topLeftCorner(r, c) = m->topLeftCorner(r, c);
  m->swap(bigger);
}

}  // namespace cmerl
