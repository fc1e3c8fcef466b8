// cmerl._core: the C++ side of `import cmerl` (python/cmerl/__init__.py wraps it).
//   Env          one MDP as a Gymnasium-style environment, with its own seeded engine
//   Model        a transition model fitted on numpy arrays, queried for its weights α(s, a)
//   run          one run of the explorative loop from a config, results as columns
// Python values reach the C++ layers as YAML nodes, so a dict is checked exactly as the same
// YAML file would be (pipelines/run/config.h), with the same one-line messages (ValueError here).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <memory>
#include <optional>
#include <random>

#include "algorithms/learners/registry.h"
#include "data/mdps/registry.h"
#include "pipelines/run/config.h"
#include "pipelines/run/data_root.h"
#include "pipelines/run/run_directory.h"
#include "pipelines/run/run_log.h"
#include "pipelines/run/run_loop.h"
#include "pipelines/run/run_output.h"
#include "reports/csv_table.h"
#include "reports/results_schema.h"

namespace py = pybind11;

namespace cmerl {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

[[noreturn]] void Throw(const std::string& message) { throw py::value_error(message); }

// A Python value as the YAML a config file would hold: dicts are maps, lists, tuples and
// arrays are sequences, floats keep their shortest round-trip text (repr).
YAML::Node ToYaml(const py::handle& h) {
  if (h.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(h)) return YAML::Node(h.cast<bool>() ? "true" : "false");
  // Through Python's own int and float, so that a numpy scalar (a float subclass) prints as one.
  const auto object = py::reinterpret_borrow<py::object>(h);
  if (py::isinstance<py::int_>(h)) return YAML::Node(py::repr(py::int_(object)).cast<std::string>());
  if (py::isinstance<py::float_>(h))
    return YAML::Node(py::repr(py::float_(object)).cast<std::string>());
  if (py::isinstance<py::str>(h)) return YAML::Node(h.cast<std::string>());
  if (py::isinstance<py::dict>(h)) {
    YAML::Node map(YAML::NodeType::Map);
    for (const auto& kv : h.cast<py::dict>()) map[py::str(kv.first).cast<std::string>()] = ToYaml(kv.second);
    return map;
  }
  if (py::hasattr(h, "tolist")) return ToYaml(h.attr("tolist")());  // numpy arrays and scalars
  if (py::isinstance<py::sequence>(h)) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (const auto& item : h.cast<py::sequence>()) seq.push_back(ToYaml(item));
    return seq;
  }
  Throw("cannot use a " + py::str(py::type::of(h)).cast<std::string>() + " in a config");
}

Params ToParams(const py::dict& values, const std::string& section) {
  Params p;
  std::string error;
  if (!YamlToParams(ToYaml(values), section, &p, &error)) Throw(error);
  return p;
}

std::unique_ptr<Mdp> BuildMdp(const std::string& name, bool noise, const py::dict& params) {
  std::string error;
  Params p = ToParams(params, "mdp");
  auto mdp = MakeMdp(name, noise, p, &error);
  if (!mdp) Throw(error);
  return mdp;
}

py::array_t<double> ToNumpy(const Eigen::VectorXd& v) {
  py::array_t<double> out(v.size());
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}

py::array_t<double> ToNumpy(const RowMatrix& m) {
  py::array_t<double> out({m.rows(), m.cols()});
  std::copy(m.data(), m.data() + m.size(), out.mutable_data());
  return out;
}

// n × d rows, every entry finite; `what` names the array in messages.
RowMatrix ToRows(const Array& a, int cols, const std::string& what) {
  if (a.ndim() != 2 || a.shape(1) != cols)
    Throw(what + " must have shape (n, " + std::to_string(cols) + ")");
  RowMatrix m(a.shape(0), cols);
  std::copy(a.data(), a.data() + a.size(), m.data());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    if (!m.row(i).allFinite()) Throw(what + " row " + std::to_string(i) + " is not finite");
  return m;
}

// ---- Env -------------------------------------------------------------------------------------

class Env {
 public:
  Env(const std::string& name, bool noise, const py::dict& params,
      std::optional<int> max_episode_steps)
      : mdp_(BuildMdp(name, noise, params)), max_steps_(max_episode_steps) {
    if (max_steps_ && *max_steps_ < 1) Throw("max_episode_steps must be >= 1");
  }

  // Gymnasium: a seed reseeds the engine; without one, the first reset seeds it from the OS.
  py::tuple Reset(std::optional<std::uint64_t> seed) {
    if (seed)
      rng_.seed(*seed);
    else if (!seeded_)
      rng_.seed(std::random_device{}());
    seeded_ = true;
    state_ = mdp_->Reset(rng_);
    steps_ = 0;
    started_ = true;
    return py::make_tuple(ToNumpy(state_), py::dict());
  }

  // The reward is r(s, a) at the state where the action is taken (data/mdps/mdp.h); terminated
  // when the successor is absorbing (the quadrocopter's crash, which earns 0 from then on).
  py::tuple Step(long long action) {
    if (!started_) Throw("call reset() before step()");
    const int a = CheckAction(action);
    const double reward = mdp_->Reward(state_, a);
    state_ = mdp_->Step(state_, a, rng_);
    ++steps_;
    const bool terminated = mdp_->IsAbsorbing(state_);
    const bool truncated = max_steps_ && steps_ >= *max_steps_ && !terminated;
    return py::make_tuple(ToNumpy(state_), reward, terminated, truncated, py::dict());
  }

  // r(s, a) at any state (the MDP's known reward, thesis §2.5).
  double Reward(const Array& state, long long action) const {
    if (state.ndim() != 1 || state.shape(0) != mdp_->StateDim())
      Throw("state must have shape (" + std::to_string(mdp_->StateDim()) + ",)");
    const State s = Eigen::Map<const Eigen::VectorXd>(state.data(), state.shape(0));
    if (!s.allFinite()) Throw("state is not finite");
    return mdp_->Reward(s, CheckAction(action));
  }

  const Mdp& mdp() const { return *mdp_; }
  std::optional<int> max_episode_steps() const { return max_steps_; }

 private:
  int CheckAction(long long action) const {
    if (action < 0 || action >= mdp_->NumActions())
      Throw("action " + std::to_string(action) + " is outside 0.." +
            std::to_string(mdp_->NumActions() - 1));
    return static_cast<int>(action);
  }

  std::unique_ptr<Mdp> mdp_;
  std::optional<int> max_steps_;
  Rng rng_;
  bool seeded_ = false, started_ = false;
  State state_;
  int steps_ = 0;
};

// ---- Model -----------------------------------------------------------------------------------

py::dict ParamsDict(const Params& p) {
  py::dict d;
  for (const auto& [k, v] : p.values()) {
    if (v.size() == 1)
      d[py::str(k)] = v[0];
    else
      d[py::str(k)] = v;
  }
  return d;
}

class Model {
 public:
  Model(const std::string& name, const std::string& mdp_name, bool noise, const py::dict& mdp,
        const py::dict& kernel, const std::string& backend, const py::dict& backend_options,
        const py::dict& model)
      : mdp_(BuildMdp(mdp_name, noise, mdp)) {
    LearnerSettings settings;
    settings.kernel = ToParams(kernel, "kernel");
    settings.model = ToParams(model, "model");
    settings.backend = backend;
    settings.backend_options = ToParams(backend_options, "backend");
    std::string error;
    model_ = MakeTransitionModel(name, *mdp_, settings, &parameters_, &error);
    if (!model_) Throw(error);
  }

  void Fit(const Array& states, const py::array_t<long long, py::array::forcecast>& actions,
           const Array& next_states, std::optional<Array> rewards, std::uint64_t seed) {
    const int d = mdp_->StateDim();
    const RowMatrix s = ToRows(states, d, "S"), next = ToRows(next_states, d, "S_next");
    if (s.rows() != next.rows() || actions.ndim() != 1 || actions.shape(0) != s.rows())
      Throw("S, A and S_next must have the same number of rows (A one-dimensional)");
    if (rewards && (rewards->ndim() != 1 || rewards->shape(0) != s.rows()))
      Throw("R must be one-dimensional with a value per row of S");
    Dataset data(d);
    for (Eigen::Index i = 0; i < s.rows(); ++i) {
      const long long a = actions.at(i);
      if (a < 0 || a >= mdp_->NumActions())
        Throw("A[" + std::to_string(i) + "] = " + std::to_string(a) + " is not an action of " +
              mdp_->Name());
      const State si = s.row(i).transpose();
      const double r = rewards ? rewards->at(i) : mdp_->Reward(si, static_cast<int>(a));
      if (!std::isfinite(r)) Throw("R[" + std::to_string(i) + "] is not finite");
      data.Append(si, static_cast<int>(a), r, next.row(i).transpose());
    }
    Rng rng(seed);
    std::string error;
    bool ok;
    {
      py::gil_scoped_release release;
      ok = model_->Fit(data, rng, &summary_, &error);
    }
    if (!ok) Throw(error);
    fitted_ = true;
  }

  // α(q, a) for every row q of `states`: dense rows, or the CSR arrays (data, indices, indptr,
  // shape) that the Python side makes a scipy sparse array of.
  py::object Weights(const Array& states, int a) const {
    if (!fitted_) Throw("call fit() before weights()");
    if (a < 0 || a >= mdp_->NumActions())
      Throw("action " + std::to_string(a) + " is outside 0.." +
            std::to_string(mdp_->NumActions() - 1));
    const RowMatrix q = ToRows(states, mdp_->StateDim(), "states");
    WeightMatrix w;
    {
      py::gil_scoped_release release;
      w = model_->Weights(q, a);
    }
    if (!w.is_sparse()) return ToNumpy(w.dense());
    const SparseRowMatrix& m = w.sparse();
    const Eigen::Index nnz = m.nonZeros();
    py::array_t<double> data(nnz);
    py::array_t<int> indices(nnz), indptr(m.rows() + 1);
    std::copy(m.valuePtr(), m.valuePtr() + nnz, data.mutable_data());
    std::copy(m.innerIndexPtr(), m.innerIndexPtr() + nnz, indices.mutable_data());
    std::copy(m.outerIndexPtr(), m.outerIndexPtr() + m.rows() + 1, indptr.mutable_data());
    return py::make_tuple(data, indices, indptr, py::make_tuple(m.rows(), m.cols()));
  }

  py::array_t<double> Support() const {
    if (!fitted_) Throw("call fit() before support");
    return ToNumpy(model_->Support());
  }

  py::dict Summary() const {
    return py::dict(py::arg("bandwidth") = summary_.bandwidth, py::arg("ridge") = summary_.ridge,
                    py::arg("cross_validated") = summary_.cross_validated,
                    py::arg("cv_loss") = summary_.cv_loss,
                    py::arg("solver_iterations") = summary_.solver_iterations,
                    py::arg("solver_residual") = summary_.solver_residual);
  }

  py::dict Parameters() const {
    return py::dict(py::arg("kernel") = ParamsDict(parameters_.kernel),
                    py::arg("model") = ParamsDict(parameters_.model),
                    py::arg("backend") = parameters_.backend,
                    py::arg("backend_options") = ParamsDict(parameters_.backend_options));
  }

  std::string Name() const { return model_->Name(); }

 private:
  std::unique_ptr<Mdp> mdp_;  // before model_, which refers to it
  std::unique_ptr<TransitionModel> model_;
  EffectiveParameters parameters_;
  FitSummary summary_;
  bool fitted_ = false;
};

// ---- run -------------------------------------------------------------------------------------

// A CSV text's columns: numbers as float64 (int64 when every entry is an integer), text as str.
void AddColumns(const std::string& csv, const std::vector<std::string>& names, py::dict* out) {
  CsvTable t;
  std::string error;
  if (!CsvTable::Parse(csv, "results", &t, &error)) Throw(error);
  for (const auto& name : names) {
    if (out->contains(name)) continue;
    bool numeric = true, integral = true;
    for (int r = 0; r < t.rows(); ++r) {
      const double x = t.Number(name, r);
      numeric = numeric && !std::isnan(x);
      integral = integral && t.Text(name, r).find_first_of(".eE") == std::string::npos;
    }
    if (!numeric) {
      py::list values;
      for (int r = 0; r < t.rows(); ++r) values.append(t.Text(name, r));
      (*out)[py::str(name)] = py::module_::import("numpy").attr("array")(values);
    } else if (integral) {
      py::array_t<long long> a(t.rows());
      for (int r = 0; r < t.rows(); ++r) a.mutable_at(r) = static_cast<long long>(t.Number(name, r));
      (*out)[py::str(name)] = a;
    } else {
      py::array_t<double> a(t.rows());
      for (int r = 0; r < t.rows(); ++r) a.mutable_at(r) = t.Number(name, r);
      (*out)[py::str(name)] = a;
    }
  }
}

py::dict Run(const py::object& config, std::optional<std::string> out, bool progress) {
  RunConfig c;
  std::string error;
  const bool is_path = py::isinstance<py::str>(config) ||
                       py::isinstance(config, py::module_::import("os").attr("PathLike"));
  if (is_path) {
    const std::string path = py::str(config).cast<std::string>();
    if (!LoadRunConfig(path, {}, &c, &error)) Throw(error);
  } else if (py::isinstance<py::dict>(config)) {
    if (!ParseRunConfig(ToYaml(config), &c, &error)) Throw(error);
  } else {
    Throw("config must be a path or a dict");
  }
  if (!ValidateRunConfig(c, &error)) Throw(error);
  RunResult result;
  bool ok;
  {
    py::gil_scoped_release release;
    RunDirectoryCallbacks callbacks;
    if (progress)
      callbacks.on_iteration = [&](const IterationRecord& r) {
        std::fprintf(stderr, "%s\n", IterationLine(c, r).c_str());
      };
    ok = out ? RunIntoDirectory(c, *out, callbacks, &result, &error)
             : RunExplorativePseudoPi(c, callbacks.on_iteration, &result, &error);
  }
  if (!ok) Throw(error);
  py::dict columns;
  AddColumns(ResultsCsv(c, result), ResultsColumns(), &columns);
  AddColumns(TimingsCsv(c, result), TimingsColumns(), &columns);
  return columns;
}

}  // namespace
}  // namespace cmerl

PYBIND11_MODULE(_core, m) {
  using namespace cmerl;
  m.doc() = "cmerl's C++ core; use the cmerl package";
  m.def("mdp_names", &MdpNames, "the MDPs cmerl.make knows");
  m.def("algorithm_names", &AlgorithmNames, "the algorithms cmerl.run and cmerl.models know");
  m.def("data_root", &DataRoot, "where experiments and reference data are read from");
  m.def("code_version", &CodeVersion);

  py::class_<Env>(m, "Env")
      .def(py::init<const std::string&, bool, const py::dict&, std::optional<int>>(),
           py::arg("name"), py::arg("noise") = true, py::arg("params") = py::dict(),
           py::arg("max_episode_steps") = py::none())
      .def("reset", &Env::Reset, py::arg("seed") = py::none())
      .def("step", &Env::Step, py::arg("action"))
      .def_property_readonly("name", [](const Env& e) { return e.mdp().Name(); })
      .def_property_readonly("num_actions", [](const Env& e) { return e.mdp().NumActions(); })
      .def_property_readonly("state_dim", [](const Env& e) { return e.mdp().StateDim(); })
      .def_property_readonly("noisy", [](const Env& e) { return e.mdp().Noisy(); })
      .def_property_readonly("lower", [](const Env& e) { return ToNumpy(e.mdp().StateLower()); })
      .def_property_readonly("upper", [](const Env& e) { return ToNumpy(e.mdp().StateUpper()); })
      .def_property_readonly("max_episode_steps", &Env::max_episode_steps)
      .def("action_value", [](const Env& e, int a) { return ToNumpy(e.mdp().ActionValue(a)); })
      .def("reward", &Env::Reward, py::arg("state"), py::arg("action"));

  py::class_<Model>(m, "Model")
      .def(py::init<const std::string&, const std::string&, bool, const py::dict&,
                    const py::dict&, const std::string&, const py::dict&, const py::dict&>(),
           py::arg("name"), py::arg("mdp"), py::arg("noise"), py::arg("mdp_params"),
           py::arg("kernel"), py::arg("backend"), py::arg("backend_options"), py::arg("model"))
      .def("fit", &Model::Fit, py::arg("S"), py::arg("A"), py::arg("S_next"),
           py::arg("R") = py::none(), py::arg("seed") = 1)
      .def("weights", &Model::Weights, py::arg("states"), py::arg("a"))
      .def_property_readonly("support", &Model::Support)
      .def_property_readonly("fit_summary", &Model::Summary)
      .def_property_readonly("parameters", &Model::Parameters)
      .def_property_readonly("name", &Model::Name);

  m.def("run", &Run, py::arg("config"), py::arg("out") = py::none(), py::arg("progress") = false);
}
