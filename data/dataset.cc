#include "data/dataset.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "backends/base/one_line.h"

namespace cmerl {

void Dataset::Append(const State& s, int a, double r, const State& next) {
  if (state_dim_ == 0) state_dim_ = static_cast<int>(s.size());
  states_.insert(states_.end(), s.data(), s.data() + s.size());
  next_states_.insert(next_states_.end(), next.data(), next.data() + next.size());
  actions_.push_back(a);
  rewards_.push_back(r);
}

Dataset Dataset::Head(int n) const {
  Dataset head(state_dim_);
  const auto d = static_cast<std::ptrdiff_t>(state_dim_);
  head.states_.assign(states_.begin(), states_.begin() + n * d);
  head.next_states_.assign(next_states_.begin(), next_states_.begin() + n * d);
  head.actions_.assign(actions_.begin(), actions_.begin() + n);
  head.rewards_.assign(rewards_.begin(), rewards_.begin() + n);
  return head;
}

RowMatrix Dataset::States() const {
  return Eigen::Map<const RowMatrix>(states_.data(), size(), state_dim_);
}
RowMatrix Dataset::NextStates() const {
  return Eigen::Map<const RowMatrix>(next_states_.data(), size(), state_dim_);
}
State Dataset::state(int i) const {
  return Eigen::Map<const Eigen::VectorXd>(states_.data() + i * state_dim_, state_dim_);
}
State Dataset::next_state(int i) const {
  return Eigen::Map<const Eigen::VectorXd>(next_states_.data() + i * state_dim_, state_dim_);
}

Eigen::VectorXd StateAction(const Mdp& mdp, const State& s, int a) {
  const Eigen::VectorXd av = mdp.ActionValue(a);
  Eigen::VectorXd x(s.size() + av.size());
  x << s, av;
  return x;
}

RowMatrix StateActionRows(const Mdp& mdp, const RowMatrix& states, int a) {
  const Eigen::VectorXd av = mdp.ActionValue(a);
  RowMatrix q(states.rows(), states.cols() + av.size());
  q.leftCols(states.cols()) = states;
  q.rightCols(av.size()) = av.transpose().replicate(states.rows(), 1);
  return q;
}

RowMatrix ActionValueRows(const Mdp& mdp) {
  RowMatrix values(mdp.NumActions(), mdp.ActionValue(0).size());
  for (int a = 0; a < mdp.NumActions(); ++a) values.row(a) = mdp.ActionValue(a).transpose();
  return values;
}

RowMatrix Dataset::StateActions(const Mdp& mdp) const {
  const int da = static_cast<int>(mdp.ActionValue(0).size());
  RowMatrix X(size(), state_dim_ + da);
  for (int i = 0; i < size(); ++i) X.row(i) = StateAction(mdp, state(i), actions_[i]).transpose();
  return X;
}

bool Dataset::Save(const std::string& path, std::string* error) const {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) {
    *error = "cannot write " + path;
    return false;
  }
  for (int j = 0; j < state_dim_; ++j) std::fprintf(f, "s%d,", j);
  std::fprintf(f, "a,r");
  for (int j = 0; j < state_dim_; ++j) std::fprintf(f, ",s'%d", j);
  std::fprintf(f, "\n");
  for (int i = 0; i < size(); ++i) {
    for (int j = 0; j < state_dim_; ++j) std::fprintf(f, "%.17g,", states_[i * state_dim_ + j]);
    std::fprintf(f, "%d,%.17g", actions_[i], rewards_[i]);
    for (int j = 0; j < state_dim_; ++j) std::fprintf(f, ",%.17g", next_states_[i * state_dim_ + j]);
    std::fprintf(f, "\n");
  }
  const bool ok = std::fclose(f) == 0;
  if (!ok) *error = "error writing " + path;
  return ok;
}

bool Dataset::Load(const std::string& path, int num_actions, Dataset* out, std::string* error) {
  // A regular file only: a device (/dev/zero) or a fifo would be read without end.
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec)) {
    *error = "cannot read dataset " + path + ": not a regular file";
    return false;
  }
  std::ifstream in(path);
  if (!in) {
    *error = "cannot read dataset " + path;
    return false;
  }
  std::string line;
  if (!std::getline(in, line)) {
    *error = path + ": empty file";
    return false;
  }
  int cols = 1;
  for (char c : line) cols += c == ',';
  if (cols < 4 || (cols - 2) % 2 != 0) {
    *error = path + ": header must be s0..,a,r,s'0..";
    return false;
  }
  const int d = (cols - 2) / 2;
  Dataset data(d);
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      char* end = nullptr;
      const double x = std::strtod(cell.c_str(), &end);
      if (end == cell.c_str() || *end != '\0') {
        *error = path + ":" + std::to_string(line_no) + ": not a number '" + OneLine(cell) + "'";
        return false;
      }
      if (!std::isfinite(x)) {
        *error = path + ":" + std::to_string(line_no) + ": non-finite value (" + OneLine(cell) + ")";
        return false;
      }
      v.push_back(x);
    }
    if (static_cast<int>(v.size()) != cols) {
      *error = path + ":" + std::to_string(line_no) + ": expected " + std::to_string(cols) +
               " values, got " + std::to_string(v.size());
      return false;
    }
    const double a = v[d];
    if (a != std::floor(a) || a < 0 || a >= num_actions) {
      *error = path + ":" + std::to_string(line_no) + ": action index out of range";
      return false;
    }
    data.Append(Eigen::Map<Eigen::VectorXd>(v.data(), d), static_cast<int>(a), v[d + 1],
                Eigen::Map<Eigen::VectorXd>(v.data() + d + 2, d));
  }
  *out = std::move(data);
  return true;
}

}  // namespace cmerl
