#pragma once
// The experience replay buffer R of Algorithm 1: a ring of transitions
// (s_n, a_n, r_n, s_{n+1}, not_done), one float32 column per transition, and a sampler
// that gathers a mini-batch into caller-owned matrices (no allocation per batch).
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "util/rng.hpp"
#include "planners/td3/mlp.hpp"

namespace uavvlc::td3 {

// A mini-batch, one transition per column.
struct Batch {
  MatF state, action, next_state;  // (dim x B)
  MatF reward, not_done;           // (1 x B); not_done = 0 on a terminal transition
  void resize(int state_dim, int action_dim, int B) {
    state.resize(state_dim, B);
    next_state.resize(state_dim, B);
    action.resize(action_dim, B);
    reward.resize(1, B);
    not_done.resize(1, B);
  }
};

// The ring of transitions.

class ReplayBuffer {
 public:
  using Rows = Eigen::Block<MatF>;  // some rows of the records, all transitions

  ReplayBuffer() = default;
  ReplayBuffer(int state_dim, int action_dim, int capacity)
      : records_(2 * state_dim + action_dim + 2, capacity), sd_(state_dim), ad_(action_dim), capacity_(capacity) {}

  // done = true only for a terminal transition (mission complete): it does not
  // bootstrap. Hitting the step cap is not terminal and is stored with done = false.
  // not_done holds `bootstrap` (1 for one-step TD3; gamma^{m-1} for an m-step return,
  // n_step.hpp) on a transition that bootstraps.
  template <class S, class A, class S2>
  void add(const S& s, const A& a, float r, const S2& s2, bool done, float bootstrap = 1.0f) {
    states().col(next_) = s;
    actions().col(next_) = a;
    next_states().col(next_) = s2;
    records_(reward_row(), next_) = r;
    records_(reward_row() + 1, next_) = done ? 0.0f : bootstrap;
    next_ = (next_ + 1) % capacity_;
    size_ = std::min(size_ + 1, capacity_);
  }

  // Uniform sample with replacement, like the authors' reference implementation. All
  // indices are drawn first (the same draws, in the same order, as one at a time) so
  // each transition's record can be prefetched a few samples ahead of the copy: the
  // buffer is far larger than the caches and the gather is otherwise latency-bound.
  void sample(Rng& rng, Batch& out) {
    const int B = static_cast<int>(out.state.cols());
    sample_index_.resize(static_cast<std::size_t>(B));
    for (int j = 0; j < B; ++j) sample_index_[j] = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(size_)));
    constexpr int kAhead = 8;
    for (int j = 0; j < std::min(kAhead, B); ++j) prefetch(sample_index_[j]);
    for (int j = 0; j < B; ++j) {
      if (j + kAhead < B) prefetch(sample_index_[j + kAhead]);
      const Eigen::Index i = sample_index_[j];
      out.state.col(j) = states().col(i);
      out.action.col(j) = actions().col(i);
      out.next_state.col(j) = next_states().col(i);
      out.reward(0, j) = records_(reward_row(), i);
      out.not_done(0, j) = records_(reward_row() + 1, i);
    }
  }

  // Sizes sample()'s scratch for batches of B, so that sampling never allocates.
  void reserve_batch(int B) { sample_index_.reserve(static_cast<std::size_t>(B)); }

  // Bytes a buffer of `capacity` transitions holds: 2 state_dim + action_dim + 2 floats
  // each (s, s', a, r, not_done), allocated up front by the constructor.
  static std::uint64_t bytes_for(int state_dim, int action_dim, long long capacity) {
    return static_cast<std::uint64_t>(2 * state_dim + action_dim + 2) * sizeof(float) *
           static_cast<std::uint64_t>(capacity);
  }

  int size() const { return size_; }
  int capacity() const { return capacity_; }
  int next_index() const { return next_; }
  // For checkpoints; the caller checks 0 <= size <= capacity and 0 <= next < capacity.
  void restore(int size, int next) {
    size_ = size;
    next_ = next;
  }
  // The fields, one column per transition (views into the records, for checkpoints).
  Rows states() { return records_.middleRows(0, sd_); }
  Rows actions() { return records_.middleRows(sd_, ad_); }
  Rows rewards() { return records_.middleRows(reward_row(), 1); }
  Rows not_done() { return records_.middleRows(reward_row() + 1, 1); }
  Rows next_states() { return records_.middleRows(reward_row() + 2, sd_); }

 private:
  int reward_row() const { return sd_ + ad_; }

  // Every cache line of transition i's record.
  void prefetch(Eigen::Index i) const {
    constexpr int kLine = 64 / sizeof(float);
    const float* first = &records_(0, i);
    for (Eigen::Index r = 0; r < records_.rows(); r += kLine) __builtin_prefetch(first + r);
    __builtin_prefetch(first + records_.rows() - 1);
  }

  // One column per transition: s, a, r, not_done, s' stored together, so that a sampled
  // transition is about 10 consecutive cache lines on one or two pages (five separate
  // arrays cost 13 lines on 5 pages: the gather from a ring larger than the caches waits
  // on each of them).
  MatF records_;
  int sd_ = 0, ad_ = 0;
  int capacity_ = 0, size_ = 0, next_ = 0;
  std::vector<Eigen::Index> sample_index_;  // scratch of sample(), sized once
};

// This machine's physical memory, sysconf(_SC_PHYS_PAGES) * page size (0 if unknown).
std::uint64_t physical_memory_bytes();

// Refuses (InputError naming `field`, e.g. "planners.td3.buffer_capacity") a buffer of
// `capacity` transitions that would not fit in `memory_bytes` of memory (physical memory by
// default) at `gu_count` GUs: checked before training starts, since the constructor
// allocates the whole ring at once and an oversized one ends in bad_alloc or the OOM killer.
void check_buffer_fits(const std::string& field, long long capacity, int state_dim, int action_dim, int gu_count,
                       std::uint64_t memory_bytes = physical_memory_bytes());

}  // namespace uavvlc::td3
