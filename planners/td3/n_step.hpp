#pragma once
// n-step returns for the replay buffer (parameter n_step; docs/td3.md, "Levers"): the
// transition stored for slot t is (s_t, a_t, R, s_{t+m}, done) with
// R = sum_{k<m} gamma^k r_{t+k} and the bootstrap weighted by gamma^{m-1} on top of the
// agent's own gamma, so that the target is R + gamma^m min Q'(s_{t+m}, .). m = n inside an
// episode; at its end the pending slots are flushed with m < n, bootstrapping when the
// episode was truncated at the step cap and not when it completed. n = 1 stores exactly
// (s_t, a_t, r_t, s_{t+1}, done) with weight 1: the one-step TD3 of the authors.
#include <vector>

#include "planners/td3/mlp.hpp"

namespace uavvlc::td3 {

/// The last n (s, a, r) of an episode, emitted oldest first as n-step transitions.
class NStepWindow {
 public:
  NStepWindow(int n, float gamma) : n_(n), gamma_(gamma), s_(n), a_(n), r_(n) {}

  void clear() { count_ = 0; }
  bool full() const { return count_ == n_; }

  void push(const VecF& s, const VecF& a, float r) {
    const int i = (head_ + count_) % n_;
    s_[i] = s;
    a_[i] = a;
    r_[i] = r;
    ++count_;
  }

  /// Emits the oldest slot with next state s2: sink(s, a, R, s2, done, bootstrap weight).
  template <class Sink>
  void emit_oldest(const VecF& s2, bool done, Sink&& sink) {
    float R = 0.0f, g = 1.0f, weight = 1.0f;  // weight ends as gamma^{m-1}
    for (int k = 0; k < count_; ++k, g *= gamma_) {
      weight = g;
      R += g * r_[(head_ + k) % n_];
    }
    sink(s_[head_], a_[head_], R, s2, done, weight);
    head_ = (head_ + 1) % n_;
    --count_;
  }

  /// End of an episode at s2: every pending slot, done = the episode completed.
  template <class Sink>
  void flush(const VecF& s2, bool done, Sink&& sink) {
    while (count_ > 0) emit_oldest(s2, done, sink);
  }

 private:
  int n_;
  float gamma_;
  std::vector<VecF> s_, a_;
  std::vector<float> r_;
  int head_ = 0, count_ = 0;
};

}  // namespace uavvlc::td3
