#pragma once
// The transition dataset D = {(s, a, r, s')}: appended to by rollouts, read by models.
// States are rows of row-major matrices (one transition contiguous in memory).
// Files are CSV with a header `s0..s(d-1),a,r,s'0..s'(d-1)` and 17 significant digits, so
// Save followed by Load reproduces every double exactly.
#include <string>
#include <vector>

#include "backends/kernel.h"
#include "data/mdps/mdp.h"

namespace cmerl {

class Dataset {
 public:
  explicit Dataset(int state_dim = 0) : state_dim_(state_dim) {}

  void Append(const State& s, int a, double r, const State& next);
  int size() const { return static_cast<int>(actions_.size()); }
  int state_dim() const { return state_dim_; }

  // Row views, materialised on demand (n × d).
  RowMatrix States() const;
  RowMatrix NextStates() const;
  const std::vector<int>& actions() const { return actions_; }
  const std::vector<double>& rewards() const { return rewards_; }
  State state(int i) const;
  State next_state(int i) const;

  // The first n transitions (D_j of a run whose D_k this is: rollouts only append).
  Dataset Head(int n) const;

  // State-action points [s, a-value] (n × (d + action_dim)) for the state-action kernel.
  RowMatrix StateActions(const Mdp& mdp) const;

  bool Save(const std::string& path, std::string* error) const;
  // Fails with a message naming the line on a malformed row, a NaN/inf, or a bad action index.
  static bool Load(const std::string& path, int num_actions, Dataset* out, std::string* error);

 private:
  int state_dim_;
  std::vector<double> states_, next_states_, rewards_;
  std::vector<int> actions_;
};

// [s, value(a)] as one row of the state-action kernel's input.
Eigen::VectorXd StateAction(const Mdp& mdp, const State& s, int a);
// The same for every row of `states`, all with action a.
RowMatrix StateActionRows(const Mdp& mdp, const RowMatrix& states, int a);
// Every action's value, one row per action (|A| × action dimension): the input of the action
// factor k_A of a product kernel.
RowMatrix ActionValueRows(const Mdp& mdp);

}  // namespace cmerl
