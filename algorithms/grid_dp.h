#pragma once
// The optimal finite-horizon return of a low-dimensional MDP from its start state, by dynamic
// programming on a fine grid with multilinear interpolation of the deterministic (noise-off)
// successor. This is the "configured MDP's own optimum" every return figure draws beside the
// thesis's line (SPEC §2: mountain car read literally cannot reach its line of 40).
#include "algorithms/finite_mdp.h"
#include "backends/kernel.h"
#include "data/mdps/mdp.h"

namespace cmerl {

struct GridDpOptions {
  int points = 401;     // grid points per dimension (periodic dimensions: over one period)
  int horizon = 100;    // decisions
  double gamma = 0.99;
  bool IsValid(std::string* error) const;
};

struct GridDpResult {
  double start_return = 0.0;  // V_horizon at the (deterministic) start state
  int num_states = 0;
};

// `mdp` must have its noise switched off. Returns false with a message otherwise.
bool GridOptimalReturn(const Mdp& mdp, const GridDpOptions& options, GridDpResult* result,
                       std::string* error);

// The grid as a finite MDP (exposed for tests): state k ↔ grid point k in row-major order.
FiniteMdp BuildGridMdp(const Mdp& mdp, const GridDpOptions& options, RowMatrix* grid_points);

// Interpolation weights of point x over the grid (at most 2^d non-zeros, summing to 1).
void GridInterpolation(const Mdp& mdp, const GridDpOptions& options, const State& x,
                       std::vector<std::pair<int, double>>* weights);

}  // namespace cmerl
