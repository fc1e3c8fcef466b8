#pragma once
// The `cholmod` kernel system: CHOLMOD's supernodal sparse Cholesky (SuiteSparse) of
// A = K + κI, K stored as its sparse lower triangle.
//   matrix path  K as given (exact zeros dropped): an exact solve of that matrix.
//   points path  K = the tapered kernel's Gram (backends/tapered_kernel.h): the model becomes
//                the CME of the compactly supported kernel k·W, an approximation of the
//                Gaussian CME whose quality the taper radius sets.
// The fill-reducing ordering (AMD) is computed at Factor and cached: Append extends it with the
// new rows last, so CHOLMOD re-runs only the symbolic analysis (elimination tree, counts,
// supernodes: O(nnz(L))) and the numeric factorisation, never the ordering.
#include <memory>

#include "backends/kernel_system.h"

namespace cmerl {

#ifdef CMERL_WITH_CHOLMOD
inline constexpr bool kCholmodCompiledIn = true;
#else
inline constexpr bool kCholmodCompiledIn = false;
#endif

// nullptr when built without WITH_CHOLMOD.
std::unique_ptr<KernelSystem> CreateCholmodSystem(const KernelSystemOptions& options);

}  // namespace cmerl
