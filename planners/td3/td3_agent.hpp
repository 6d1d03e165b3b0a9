#pragma once
// TD3 (Fujimoto, van Hoof, Meger 2018) exactly as its authors define it: twin
// critics with the min target, target policy smoothing, delayed actor and target
// updates, soft targets. All hyperparameters are in Td3Hyper.
#include <cstdint>
#include <vector>

#include "planners/td3/mlp.hpp"
#include "planners/td3/replay_buffer.hpp"

namespace uavvlc::td3 {

struct Td3Hyper {
  std::vector<int> actor_hidden{64, 64};   // ReLU hidden layers of the actor
  std::vector<int> critic_hidden{64, 64};  // ... and of each critic
  int batch = 256;                 // |B|
  float gamma = 0.99f;             // discount
  float tau = 0.005f;              // soft target rate
  float lr = 3e-4f;                // Adam, actor and critics
  float policy_noise = 0.2f;       // target policy smoothing std ...
  float noise_clip = 0.5f;         // ... clipped to +-0.5
  int policy_delay = 2;            // actor and targets every 2 critic updates
  int learning_starts = 2000;      // R_th: update only once |R| > R_th
  int buffer_capacity = 100000;   // transitions kept (ring); ~50 MB at I = 30
};

class Td3Agent {
 public:
  Td3Agent(int state_dim, int action_dim, const Td3Hyper& h, std::uint64_t seed);

  int state_dim() const { return sd_; }
  int action_dim() const { return ad_; }
  const Td3Hyper& hyper() const { return h_; }

  // Greedy action pi(s) in [-1, 1]^action_dim.
  const VecF& act(const VecF& s);
  // Stores a transition; done = terminal (does not bootstrap).
  void remember(const VecF& s, const VecF& a, float r, const VecF& s2, bool done) { R_.add(s, a, r, s2, done); }
  bool ready() const { return R_.size() > h_.learning_starts; }
  // One TD3 update: a critic step and, every policy_delay calls, an actor step and
  // the soft target updates. Batch indices and smoothing noise come from
  // Rng(mix(seed, update index)), so a restored checkpoint continues identically.
  void update();

  std::int64_t updates() const { return updates_; }
  float last_critic_loss() const { return last_critic_loss_; }
  ReplayBuffer& buffer() { return R_; }
  Mlp& actor() { return actor_; }
  Mlp& critic1() { return q1_; }
  Mlp& critic2() { return q2_; }

  // Visits every piece of learned or optimiser state (for checkpoints):
  // f(name, MatF&), f(name, VecF&), f(name, std::int64_t&).
  template <class F>
  void visit_state(F&& f, bool with_buffer) {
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
      o.set_steps(t);
    };
    net("actor", actor_);
    net("actor_target", actor_t_);
    net("critic1", q1_);
    net("critic1_target", q1_t_);
    net("critic2", q2_);
    net("critic2_target", q2_t_);
    adam("adam_actor", opt_actor_);
    adam("adam_critic1", opt_q1_);
    adam("adam_critic2", opt_q2_);
    f("updates", updates_);
    std::int64_t seed = static_cast<std::int64_t>(seed_);
    f("seed", seed);
    seed_ = static_cast<std::uint64_t>(seed);
    if (with_buffer) {
      std::int64_t size = R_.size(), next = R_.next_index();
      f("buffer_size", size);
      f("buffer_next", next);
      R_.restore(static_cast<int>(size), static_cast<int>(next));
      f("buffer_s", R_.states());
      f("buffer_a", R_.actions());
      f("buffer_r", R_.rewards());
      f("buffer_s2", R_.next_states());
      f("buffer_nd", R_.not_done());
    }
  }

 private:
  void critic_input(MlpWorkspace& ws, const MatF& s, const MatF& a) const;

  int sd_, ad_;
  Td3Hyper h_;
  std::uint64_t seed_;
  std::int64_t updates_ = 0;
  float last_critic_loss_ = 0.0f;
  Mlp actor_, actor_t_, q1_, q1_t_, q2_, q2_t_;
  Adam opt_actor_, opt_q1_, opt_q2_;
  ReplayBuffer R_;
  // Preallocated batch buffers.
  Batch batch_;
  MlpWorkspace ws_act1_;  // batch of 1, for act()
  MlpWorkspace ws_actor_, ws_actor_t_, ws_q1_, ws_q2_, ws_q1_t_, ws_q2_t_;
  MatF a2_, y_, dq_, da_;
  VecF act_out_;
};

}  // namespace uavvlc::td3
