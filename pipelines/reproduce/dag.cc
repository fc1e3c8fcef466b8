#include "pipelines/reproduce/dag.h"

#include <omp.h>

#include <algorithm>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "backends/base/blas_threads.h"
#include "data/atomic_file.h"
#include "pipelines/reproduce/progress.h"
#include "pipelines/run/config.h"

namespace cmerl {

namespace fs = std::filesystem;

bool IsCached(const DagNode& node) {
  std::ifstream in(node.stamp);
  std::string key;
  if (!(in >> key) || key != node.key) return false;
  return std::all_of(node.outputs.begin(), node.outputs.end(),
                     [](const std::string& p) { return fs::exists(p); });
}

bool ComputeDagKeys(std::vector<DagNode>* nodes, std::string* error) {
  for (size_t i = 0; i < nodes->size(); ++i) {
    DagNode& node = (*nodes)[i];
    std::string material = node.key_material;
    for (int in : node.inputs) {
      if (in < 0 || static_cast<size_t>(in) >= i) {
        *error = "DAG node '" + node.name + "' reads a node that is not before it";
        return false;
      }
      material += "\ninput " + (*nodes)[in].key;
    }
    node.key = Fnv1aHex(material);
  }
  return true;
}

namespace {

enum class State { kPending, kRunning, kDone, kFailed };

}  // namespace

bool RunDag(std::vector<DagNode>* nodes_ptr, const DagOptions& options, ProgressDisplay* progress,
            DagStats* stats, std::string* error) {
  auto& nodes = *nodes_ptr;
  *stats = {};
  if (!ComputeDagKeys(nodes_ptr, error)) return false;
  std::vector<State> state(nodes.size(), State::kPending);
  for (size_t i = 0; i < nodes.size(); ++i)
    if (!options.force && IsCached(nodes[i])) {
      state[i] = State::kDone;
      ++stats->cached;
    }

  std::mutex mu;
  std::condition_variable changed;
  std::string first_error;
  int running = 0;
  // The next node whose inputs are all built, or −1; marks failed inputs' readers as skipped.
  auto next_ready = [&]() -> int {
    for (size_t i = 0; i < nodes.size(); ++i) {
      if (state[i] != State::kPending) continue;
      bool ready = true, blocked = false;
      for (int in : nodes[i].inputs) {
        ready &= state[in] == State::kDone;
        blocked |= state[in] == State::kFailed;
      }
      if (blocked) {
        state[i] = State::kFailed;
        ++stats->skipped;
        continue;
      }
      if (ready) return static_cast<int>(i);
    }
    return -1;
  };
  auto pending = [&] {
    return std::any_of(state.begin(), state.end(), [](State s) { return s == State::kPending; });
  };
  const int threads_per_job = std::max(1, omp_get_max_threads() / options.jobs);
  const ScopedBlasThreads blas(threads_per_job);  // process-wide, so shared out like OpenMP's
  auto worker = [&] {
    omp_set_num_threads(threads_per_job);
    std::unique_lock<std::mutex> lock(mu);
    for (;;) {
      int i;
      changed.wait(lock, [&] { return (i = next_ready()) >= 0 || !pending() || running == 0; });
      if (i < 0) break;  // nothing pending, or nothing running that could unblock it
      state[i] = State::kRunning;
      ++running;
      DagNode& node = nodes[i];
      lock.unlock();
      if (progress) progress->Started(node.name);
      std::string summary, err;
      bool ok = node.build(&summary, &err);
      if (ok) {
        std::error_code ec;
        fs::create_directories(fs::path(node.stamp).parent_path(), ec);
        ok = WriteFileAtomically(node.stamp, node.key + "\n", &err);
      }
      if (progress) progress->Finished(node.name, node.is_run, ok, ok ? summary : err);
      lock.lock();
      --running;
      state[i] = ok ? State::kDone : State::kFailed;
      ++(ok ? stats->built : stats->failed);
      if (!ok && first_error.empty()) first_error = node.name + ": " + err;
      changed.notify_all();
    }
    changed.notify_all();
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, options.jobs); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (progress) progress->Done();
  if (!first_error.empty()) {
    *error = first_error;
    return false;
  }
  return true;
}

}  // namespace cmerl
