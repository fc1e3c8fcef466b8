#pragma once
// A build graph with a cache: the shape of `cmerl reproduce` (runs → per-figure aggregates →
// figures → the report). Each node's key hashes its own key material (config, source key)
// with its inputs' keys; a node whose stamp file holds its key and whose outputs exist is
// cached and not rebuilt. A node writes its outputs (atomically, by rename), then the DAG writes
// its stamp, so a process killed at any moment leaves either no stamp or a complete node:
// restarting rebuilds exactly what was missing.
#include <functional>
#include <string>
#include <vector>

namespace cmerl {

class ProgressDisplay;

struct DagNode {
  std::string name;          // shown in progress lines, e.g. "fig3_1 ks seed 2"
  bool is_run = false;       // runs are what the progress line counts
  std::string key_material;  // what the outputs depend on besides the inputs
  std::vector<int> inputs;   // indices of earlier nodes this one reads
  std::string stamp;         // file holding the key of the last successful build
  std::vector<std::string> outputs;  // must all exist for the node to count as cached
  // Builds the outputs; `summary` is shown when it finishes ("final return 41.2").
  std::function<bool(std::string* summary, std::string* error)> build;
  std::string key;           // filled by RunDag
};

struct DagOptions {
  int jobs = 1;        // nodes built at once; OpenMP threads are divided among them
  bool force = false;  // rebuild every node, ignoring stamps
};

struct DagStats {
  int built = 0, cached = 0, failed = 0, skipped = 0;  // skipped: an input failed
};

// Builds what is not cached, inputs before the nodes that read them. Returns false with the
// first failure's message when any node failed; the others still build where they can.
bool RunDag(std::vector<DagNode>* nodes, const DagOptions& options, ProgressDisplay* progress,
            DagStats* stats, std::string* error);

// Fills each node's key (inputs must come before their readers).
bool ComputeDagKeys(std::vector<DagNode>* nodes, std::string* error);
// The stamp holds the node's key and every output exists.
bool IsCached(const DagNode& node);

}  // namespace cmerl
