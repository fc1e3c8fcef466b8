#pragma once
// Figures 4.1 and 4.2 (thesis §4.1.5) from the files pipelines/studies/figures/regression_demo.h writes under
// DIR/data: per target, (a) the function with the first run's matching-pursuit centres marked
// along t, (b) the held-out error against the basis size, log–log, for matching pursuit with
// and without backfitting and for kernel ridge regression on all training points, each with
// its 95% t-interval over runs.
#include <string>

namespace cmerl {

bool DrawRegressionFigures(const std::string& dir, int train, int runs, double noise,
                           std::string* error);

}  // namespace cmerl
