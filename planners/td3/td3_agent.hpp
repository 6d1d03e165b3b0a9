#pragma once
// TD3 (Fujimoto, van Hoof, Meger 2018) exactly as its authors define it: twin
// critics with the min target, target policy smoothing, delayed actor and target
// updates, soft targets. All hyperparameters are in Td3Hyper; names follow the
// authors' TD3.py (next_action, target_Q, not_done, ...).
#include <cstdint>
#include <vector>

#include "util/rng.hpp"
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
  float grad_clip = 0.0f;          // max L2 norm of each net's gradient per step (0: none, the authors' TD3)
  int buffer_capacity = 1000000;  // transitions kept (ring), the authors' 1e6; pages fill as it does (592 MB full at I = 30)
};

// Target policy smoothing, in place: next_action <- clip(next_action + clip(N(0, policy_noise),
// -noise_clip, noise_clip), -1, 1), one draw per element in column order.
void smooth_target_action(MatF& next_action, Rng& rng, float policy_noise, float noise_clip);
// The clipped double-Q target: target_Q = reward + not_done * gamma * min(target_Q1, target_Q2).
void clipped_double_q_target(const MatF& reward, const MatF& not_done, float gamma, const MatF& target_Q1,
                             const MatF& target_Q2, MatF& target_Q);
// Floating-point operations of the layer products in one update, the actor step
// counted 1 / policy_delay times (elementwise work and Adam are not counted).
double td3_update_flops(int state_dim, int action_dim, const Td3Hyper& h);

class Td3Agent {
 public:
  Td3Agent(int state_dim, int action_dim, const Td3Hyper& h, std::uint64_t seed);

  int state_dim() const { return state_dim_; }
  int action_dim() const { return action_dim_; }

  // Greedy action pi(s) in [-1, 1]^action_dim.
  VecF act(const VecF& state);
  // Stores a transition; done = terminal (does not bootstrap); bootstrap scales the
  // discounted target of a multi-step return (ReplayBuffer::add).
  void remember(const VecF& s, const VecF& a, float r, const VecF& s2, bool done, float bootstrap = 1.0f) {
    replay_.add(s, a, r, s2, done, bootstrap);
  }
  bool ready() const { return replay_.size() > h_.learning_starts; }
  // One TD3 update: a critic step and, every policy_delay calls, an actor step and
  // the soft target updates. Batch indices and smoothing noise come from
  // Rng(mix(seed, update index)), so a restored checkpoint continues identically.
  // Precondition ready(): throws std::logic_error otherwise.
  void update();

  std::int64_t updates() const { return updates_; }
  float last_critic_loss() const { return last_critic_loss_; }
  // Mean of Q1(s, a) over the last critic step's batch, before the step: a drifting critic
  // shows Q away from the returns the policy reaches.
  float last_q_mean() const { return last_q_mean_; }
  // L2 norm of critic 1's gradient in the last critic step, before any clipping (grad_clip).
  float last_critic_grad_norm() const { return last_critic_grad_norm_; }
  ReplayBuffer& buffer() { return replay_; }
  Mlp& actor() { return actor_; }
  Mlp& critic1() { return critic1_; }
  Mlp& critic2() { return critic2_; }
  const Mlp& actor_target() const { return actor_target_; }
  const Mlp& critic2_target() const { return critic2_target_; }

 private:
  friend struct CheckpointAccess;  // checkpoint.cpp: reads and restores every private piece of state
  void critic_input(MlpWorkspace& ws, const MatF& state, const MatF& action) const;
  void compute_target_Q();
  void critic_step();
  void actor_step();

  int state_dim_, action_dim_;
  Td3Hyper h_;
  std::uint64_t seed_;
  std::int64_t updates_ = 0;
  float last_critic_loss_ = 0.0f;
  float last_q_mean_ = 0.0f;
  float last_critic_grad_norm_ = 0.0f;
  Mlp actor_, actor_target_, critic1_, critic1_target_, critic2_, critic2_target_;
  Adam actor_optimizer_, critic1_optimizer_, critic2_optimizer_;
  ReplayBuffer replay_;
  // Preallocated batch buffers.
  Batch batch_;
  MlpWorkspace ws_act1_;  // batch of 1, for act()
  MlpWorkspace ws_actor_, ws_critic1_, ws_critic2_;  // shared by each network and its target
  MatF next_action_, target_Q_, dLoss_dQ_, dLoss_daction_;
};

}  // namespace uavvlc::td3
