#include "planners/td3/checkpoint.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <fstream>
#include <string>

#include <unistd.h>

#include "util/checksum.hpp"
#include "util/errors.hpp"

namespace uavvlc::td3 {

// Visits every piece of learned or optimiser state of an agent, in file order:
// f(name, matrix) (a MatF, a VecF or rows of a MatF), f(name, std::int64_t&), and f.range(name, value, lo, hi)
// for each count that must lie in [lo, hi] for this agent.
struct CheckpointAccess {
  template <class F>
  static void visit(Td3Agent& agent, F& f, bool with_buffer) {
    auto net = [&](const char* n, Mlp& m) {
      for (int k = 0; k < m.layers(); ++k) {
        f(n, m.W()[k]);
        f(n, m.b()[k]);
      }
    };
    auto adam = [&](const char* n, Adam& o) {
      for (std::size_t k = 0; k < o.mW().size(); ++k) {
        f(n, o.mW()[k]);
        f(n, o.vW()[k]);
        f(n, o.mb()[k]);
        f(n, o.vb()[k]);
      }
      std::int64_t t = o.steps();
      f(n, t);
      f.range(n, t, 0, std::numeric_limits<std::int64_t>::max());
      o.set_steps(t);
    };
    net("actor", agent.actor_);
    net("actor_target", agent.actor_target_);
    net("critic1", agent.critic1_);
    net("critic1_target", agent.critic1_target_);
    net("critic2", agent.critic2_);
    net("critic2_target", agent.critic2_target_);
    adam("adam_actor", agent.actor_optimizer_);
    adam("adam_critic1", agent.critic1_optimizer_);
    adam("adam_critic2", agent.critic2_optimizer_);
    f("updates", agent.updates_);
    f.range("updates", agent.updates_, 0, std::numeric_limits<std::int64_t>::max());
    std::int64_t seed = static_cast<std::int64_t>(agent.seed_);
    f("seed", seed);
    agent.seed_ = static_cast<std::uint64_t>(seed);
    if (with_buffer) visit_buffer(agent.replay_, f);
  }

 private:
  template <class F>
  static void visit_buffer(ReplayBuffer& R, F& f) {
    std::int64_t size = R.size(), next = R.next_index();
    const std::int64_t capacity = R.capacity();
    f("buffer_size", size);
    f.range("buffer_size", size, 0, capacity);
    f("buffer_next", next);
    if (size < capacity)
      f.range("buffer_next", next, size, size);  // a ring not yet full is filled from slot 0
    else
      f.range("buffer_next", next, 0, capacity - 1);
    R.restore(static_cast<int>(size), static_cast<int>(next));
    // The filled transitions only (a ring fills from slot 0).
    const Eigen::Index cols = size;
    f("buffer_s", R.states().leftCols(cols));
    f("buffer_a", R.actions().leftCols(cols));
    f("buffer_r", R.rewards().leftCols(cols));
    f("buffer_s2", R.next_states().leftCols(cols));
    f("buffer_nd", R.not_done().leftCols(cols));
  }
};

namespace {

constexpr char kMagic[] = "UAVVLCTD3";
// Version 3 ends with the checksum of every byte before it; only it is read, so that a
// damaged file (one flipped bit in a weight changes the resumed training) is always refused.
constexpr std::uint32_t kVersion = 3;

struct Writer {
  std::ofstream& out;
  Fnv1a64 sum{};
  void put(const char* p, std::size_t n) {
    out.write(p, static_cast<std::streamsize>(n));
    sum.add(p, n);
  }
  template <class T>
  void raw(const T& v) {
    put(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void name(const char* n) {
    const auto len = static_cast<std::uint32_t>(std::strlen(n));
    raw(len);
    put(n, len);
  }
  void operator()(const char* n, std::int64_t& v) {
    name(n);
    raw(std::uint8_t{0});
    raw(v);
  }
  template <class M>
  void operator()(const char* n, M&& m) {
    name(n);
    raw(std::uint8_t{1});
    raw(static_cast<std::int64_t>(m.rows()));
    raw(static_cast<std::int64_t>(m.cols()));
    for (Eigen::Index c = 0; c < m.cols(); ++c)  // column by column: m may be rows of a larger matrix
      put(reinterpret_cast<const char*>(m.col(c).data()), sizeof(float) * static_cast<std::size_t>(m.rows()));
  }
  void range(const char*, std::int64_t, std::int64_t, std::int64_t) {}
  std::uint32_t version() const { return kVersion; }
};

struct Reader {
  std::ifstream& in;
  const std::string& path;
  std::uint32_t file_version = kVersion;
  Fnv1a64 sum{};
  bool get(char* p, std::size_t n) {
    if (!in.read(p, static_cast<std::streamsize>(n))) return false;
    sum.add(p, n);
    return true;
  }
  std::uint32_t version() const { return file_version; }
  std::string where(const std::string& what) const { return "checkpoint " + path + ": " + what; }
  template <class T>
  T raw(const char* what) {
    T v{};
    if (!get(reinterpret_cast<char*>(&v), sizeof(T))) throw InputError(where("truncated at " + std::string(what)));
    return v;
  }
  void expect(const char* n, std::uint8_t kind) {
    const auto len = raw<std::uint32_t>(n);
    std::string got(len < 256 ? len : 0, '\0');
    if (len >= 256 || !get(got.data(), len) || got != n)
      throw InputError(where("expected item " + std::string(n) + ", found \"" + got + "\" (damaged file?)"));
    if (raw<std::uint8_t>(n) != kind) throw InputError(where("item " + std::string(n) + " has the wrong kind"));
  }
  void operator()(const char* n, std::int64_t& v) {
    expect(n, 0);
    v = raw<std::int64_t>(n);
  }
  template <class M>
  void operator()(const char* n, M&& m) {
    expect(n, 1);
    const auto r = raw<std::int64_t>(n), c = raw<std::int64_t>(n);
    if (r != m.rows() || c != m.cols())
      throw InputError(where("item " + std::string(n) + " is " + std::to_string(r) + "x" + std::to_string(c) +
                             " but this agent has " + std::to_string(m.rows()) + "x" + std::to_string(m.cols()) +
                             " (different state size, hidden sizes or buffer capacity)"));
    for (Eigen::Index col = 0; col < m.cols(); ++col)
      if (!get(reinterpret_cast<char*>(m.col(col).data()), sizeof(float) * static_cast<std::size_t>(m.rows())))
        throw InputError(where("truncated in " + std::string(n)));
  }
  void range(const char* n, std::int64_t v, std::int64_t lo, std::int64_t hi) {
    if (v < lo || v > hi)
      throw InputError(where("item " + std::string(n) + " = " + std::to_string(v) + " is outside [" + std::to_string(lo) +
                             ", " + std::to_string(hi) + "] for this agent"));
  }
};

}  // namespace

void save_checkpoint(Td3Agent& agent, const std::string& path, bool with_buffer) {
  // Written beside the target, then renamed over it: a reader (or a --resume after a kill in
  // the middle of a save) sees the previous checkpoint or the new one, never a part.
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError("checkpoint " + path + ": cannot be written");
    Writer w{out};
    w.put(kMagic, sizeof(kMagic) - 1);
    w.raw(kVersion);
    CheckpointAccess::visit(agent, w, with_buffer);
    const std::uint64_t sum = w.sum.value();
    out.write(reinterpret_cast<const char*>(&sum), sizeof(sum));
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw InputError("checkpoint " + path + ": write failed");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError("checkpoint " + path + ": cannot be written (rename failed)");
  }
}

void load_checkpoint(Td3Agent& agent, const std::string& path, bool with_buffer) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("checkpoint " + path + ": cannot be read");
  Reader r{in, path};
  char magic[sizeof(kMagic) - 1];
  if (!r.get(magic, sizeof(magic)) || std::memcmp(magic, kMagic, sizeof(magic)) != 0)
    throw InputError("checkpoint " + path + ": not a TD3 checkpoint (bad magic)");
  r.file_version = r.raw<std::uint32_t>("version");
  if (r.file_version != kVersion)
    throw InputError("checkpoint " + path + ": unsupported version " + std::to_string(r.file_version) +
                     " (this build reads version " + std::to_string(kVersion) + ", which carries a checksum)");
  Td3Agent loaded = agent;  // read into a copy: a damaged file leaves `agent` as it was
  CheckpointAccess::visit(loaded, r, with_buffer);
  const std::uint64_t computed = r.sum.value();
  std::uint64_t stored = 0;
  if (!in.read(reinterpret_cast<char*>(&stored), sizeof(stored))) throw InputError(r.where("truncated at the checksum"));
  if (stored != computed)
    throw InputError(r.where("checksum mismatch: the file is damaged; delete it (and its progress file) to train afresh"));
  if (in.peek() != std::char_traits<char>::eof()) throw InputError(r.where("trailing bytes after the last item"));
  agent = std::move(loaded);
}

}  // namespace uavvlc::td3
