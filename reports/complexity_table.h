#pragma once
// Table 7.1 measured: per method, the per-iteration seconds of its four components, model
// build, model evaluation (the weights α over the support), planning evaluation (T^π) and
// planning improvement, each fitted as a power of the size the thesis's complexity column
// names (n for the kernel methods over all data and PCME, |C| for the compressed ones): the
// least-squares slope of log seconds on log size over the iterations from the third on, all
// seeds pooled. Beside it, the thesis's complexity (Table 7.1; its OCR is partly unreadable,
// and the cells that could not be read say so).
#include <string>
#include <vector>

namespace cmerl {

// The HTML table over the runs of the given experiments (directories with experiment.json).
std::string ComplexityTable(const std::vector<std::string>& experiment_dirs);

// Least-squares slope of log y on log x over the pairs with x, y > 0; NaN with fewer than three
// distinct x.
double LogLogSlope(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace cmerl
