#include "pipelines/run/run_checkpoint.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <type_traits>

#include "data/atomic_file.h"

namespace cmerl {

namespace {

// Records are plain numbers, stored as their bytes: a checkpoint is read back only by the
// build that wrote it (the key holds the source key), so layout and endianness agree.
static_assert(std::is_trivially_copyable_v<IterationRecord>);

constexpr char kMagic[] = "cmerl-checkpoint 1\n";

class Writer {
 public:
  template <typename T>
  void Pod(const T& x) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&x), sizeof x);
  }
  void Text(const std::string& s) {
    Pod(static_cast<std::uint64_t>(s.size()));
    bytes_ += s;
  }
  void Engine(const Rng& rng) {
    std::ostringstream os;
    os << rng;
    Text(os.str());
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class Reader {
 public:
  explicit Reader(std::string bytes) : bytes_(std::move(bytes)) {}
  template <typename T>
  bool Pod(T* x) {
    if (bytes_.size() - at_ < sizeof *x) return false;
    std::memcpy(x, bytes_.data() + at_, sizeof *x);
    at_ += sizeof *x;
    return true;
  }
  bool Text(std::string* s) {
    std::uint64_t n = 0;
    if (!Pod(&n) || bytes_.size() - at_ < n) return false;
    *s = bytes_.substr(at_, n);
    at_ += n;
    return true;
  }
  bool Engine(Rng* rng) {
    std::string text;
    if (!Text(&text)) return false;
    std::istringstream is(text);
    is >> *rng;
    return !is.fail();
  }
  bool AtEnd() const { return at_ == bytes_.size(); }
  std::size_t remaining() const { return bytes_.size() - at_; }

 private:
  std::string bytes_;
  std::size_t at_ = 0;
};

}  // namespace

bool SaveRunCheckpoint(const std::string& path, const RunCheckpoint& c, std::string* error) {
  Writer w;
  w.Text(kMagic);
  w.Text(c.key);
  w.Pod(static_cast<std::uint64_t>(c.iterations.size()));
  for (std::size_t k = 0; k < c.iterations.size(); ++k) {
    w.Pod(c.iterations[k]);
    w.Engine(c.engines_before_update[k]);
  }
  w.Engine(c.engine_after);
  const Dataset& d = c.data;
  w.Pod(static_cast<std::int32_t>(d.state_dim()));
  w.Pod(static_cast<std::int32_t>(d.size()));
  for (int i = 0; i < d.size(); ++i) {
    const State s = d.state(i), next = d.next_state(i);
    for (Eigen::Index j = 0; j < s.size(); ++j) w.Pod(s[j]);
    w.Pod(static_cast<std::int32_t>(d.actions()[i]));
    w.Pod(d.rewards()[i]);
    for (Eigen::Index j = 0; j < next.size(); ++j) w.Pod(next[j]);
  }
  return WriteFileAtomically(path, w.bytes(), error);
}

CheckpointLoad LoadRunCheckpoint(const std::string& path, const std::string& key,
                                 RunCheckpoint* c, std::string* error) {
  if (!std::filesystem::exists(path)) return CheckpointLoad::kAbsent;
  Reader r(ReadFileText(path));
  const auto unreadable = [&] {
    *error = path + ": not a checkpoint this build can read; delete it to start the run afresh";
    return CheckpointLoad::kUnreadable;
  };
  std::string magic;
  if (!r.Text(&magic) || magic != kMagic || !r.Text(&c->key)) return unreadable();
  if (c->key != key) return CheckpointLoad::kOtherKey;
  // Counts are checked against the bytes left before anything is allocated for them.
  std::uint64_t k = 0;
  if (!r.Pod(&k) || k > r.remaining() / sizeof(IterationRecord)) return unreadable();
  c->iterations.assign(k, IterationRecord{});
  c->engines_before_update.assign(k, Rng{});
  for (std::uint64_t j = 0; j < k; ++j)
    if (!r.Pod(&c->iterations[j]) || !r.Engine(&c->engines_before_update[j])) return unreadable();
  std::int32_t dim = 0, n = 0;
  if (!r.Engine(&c->engine_after) || !r.Pod(&dim) || !r.Pod(&n) || dim <= 0 || n < 0 ||
      static_cast<std::uint64_t>(n) * (2 * static_cast<std::uint64_t>(dim) + 1) * 8 > r.remaining())
    return unreadable();
  c->data = Dataset(dim);
  // Sized only when there are transitions, whose bytes then bound the dimension.
  State s(n > 0 ? dim : 0), next(n > 0 ? dim : 0);
  for (std::int32_t i = 0; i < n; ++i) {
    std::int32_t a = 0;
    double reward = 0.0;
    for (int j = 0; j < dim; ++j)
      if (!r.Pod(&s[j])) return unreadable();
    if (!r.Pod(&a) || !r.Pod(&reward)) return unreadable();
    for (int j = 0; j < dim; ++j)
      if (!r.Pod(&next[j])) return unreadable();
    if (a < 0 || !std::isfinite(reward) || !s.allFinite() || !next.allFinite()) return unreadable();
    c->data.Append(s, a, reward, next);
  }
  if (!r.AtEnd()) return unreadable();
  // The resume replays each iteration's update on the first `samples` transitions.
  int previous = 0;
  for (const auto& it : c->iterations) {
    if (it.samples < previous || it.samples > n) return unreadable();
    previous = it.samples;
  }
  return CheckpointLoad::kLoaded;
}

}  // namespace cmerl
