#include "planners/td3/td3_agent.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <tuple>

namespace uavvlc::td3 {
namespace {
std::vector<int> layer_sizes(int in, const std::vector<int>& hidden, int out) {
  std::vector<int> s{in};
  s.insert(s.end(), hidden.begin(), hidden.end());
  s.push_back(out);
  return s;
}

// 2 B sum_k s_k s_{k+1} over the layers from `first` on: one pass of products.
double pass_flops(const std::vector<int>& s, int batch, std::size_t first = 0) {
  double macs = 0.0;
  for (std::size_t k = first; k + 1 < s.size(); ++k) macs += static_cast<double>(s[k]) * s[k + 1];
  return 2.0 * batch * macs;
}
}  // namespace

void smooth_target_action(MatF& next_action, Rng& rng, float policy_noise, float noise_clip) {
  for (Eigen::Index j = 0; j < next_action.cols(); ++j)
    for (Eigen::Index i = 0; i < next_action.rows(); ++i) {
      const float noise = std::clamp(policy_noise * static_cast<float>(rng.normal()), -noise_clip, noise_clip);
      next_action(i, j) = std::clamp(next_action(i, j) + noise, -1.0f, 1.0f);
    }
}

void clipped_double_q_target(const MatF& reward, const MatF& not_done, float gamma, const MatF& target_Q1,
                             const MatF& target_Q2, MatF& target_Q) {
  target_Q = reward.array() + gamma * not_done.array() * target_Q1.array().min(target_Q2.array());
}

double td3_update_flops(int state_dim, int action_dim, const Td3Hyper& h) {
  const auto actor = layer_sizes(state_dim, h.actor_hidden, action_dim);
  const auto critic = layer_sizes(state_dim + action_dim, h.critic_hidden, 1);
  const int B = h.batch;
  const double fa = pass_flops(actor, B), fc = pass_flops(critic, B);
  // Target: pi'(s'), Q1'(s', a~), Q2'(s', a~).
  const double target = fa + 2.0 * fc;
  // Each critic: forward, dW, and dX of every layer but the first.
  const double critics = 2.0 * (2.0 * fc + pass_flops(critic, B, 1));
  // Actor: pi(s), Q1(s, pi(s)), Q1's dX of every layer, the actor's dW and dX but the first.
  const double actor_step = fa + 2.0 * fc + fa + pass_flops(actor, B, 1);
  return target + critics + actor_step / h.policy_delay;
}

Td3Agent::Td3Agent(int state_dim, int action_dim, const Td3Hyper& h, std::uint64_t seed)
    : state_dim_(state_dim), action_dim_(action_dim), h_(h), seed_(seed),
      actor_(layer_sizes(state_dim, h.actor_hidden, action_dim), OutputActivation::tanh, mix_seed(seed, 1)),
      critic1_(layer_sizes(state_dim + action_dim, h.critic_hidden, 1), OutputActivation::identity, mix_seed(seed, 2)),
      critic2_(layer_sizes(state_dim + action_dim, h.critic_hidden, 1), OutputActivation::identity, mix_seed(seed, 3)),
      replay_(state_dim, action_dim, h.buffer_capacity) {
  // Algorithm 1, line 2: theta' <- theta, phi' <- phi.
  actor_target_ = actor_;
  critic1_target_ = critic1_;
  critic2_target_ = critic2_;
  const AdamConfig ac{h.lr};
  actor_optimizer_ = Adam(actor_, ac);
  critic1_optimizer_ = Adam(critic1_, ac);
  critic2_optimizer_ = Adam(critic2_, ac);
  const int B = h.batch;
  batch_.resize(state_dim_, action_dim_, B);
  replay_.reserve_batch(B);
  actor_.prepare(ws_act1_, 1);
  actor_.prepare(ws_actor_, B);
  critic1_.prepare(ws_critic1_, B);
  critic1_.prepare(ws_critic2_, B);
  next_action_.resize(action_dim_, B);
  target_Q_.resize(1, B);
  dLoss_dQ_.resize(1, B);
  dLoss_daction_.resize(action_dim_, B);
}

VecF Td3Agent::act(const VecF& state) {
  ws_act1_.act[0].col(0) = state;
  return actor_.forward(ws_act1_).col(0);
}

void Td3Agent::critic_input(MlpWorkspace& ws, const MatF& state, const MatF& action) const {
  ws.act[0].topRows(state_dim_) = state;
  ws.act[0].bottomRows(action_dim_) = action;
}

void Td3Agent::update() {
  if (!ready())
    throw std::logic_error("Td3Agent::update: the replay buffer holds " + std::to_string(replay_.size()) +
                           " transitions, and updates need more than learning_starts = " +
                           std::to_string(h_.learning_starts));
  Rng rng(mix_seed(seed_, static_cast<std::uint64_t>(updates_), 0x7D3));
  ++updates_;
  replay_.sample(rng, batch_);
  // Each target network computes in its online network's workspace: its activations are
  // dead once target_Q is formed, so it needs no buffers of its own. Inputs are read in
  // place: the actors read the batch's states, critic 2 the input critic_input() writes
  // into critic 1's workspace.
  ws_critic2_.input = &ws_critic1_.act[0];
  // Target: next_action = clip(pi'(s') + clip(N(0, 0.2), -0.5, 0.5), -1, 1).
  ws_actor_.input = &batch_.next_state;
  next_action_ = actor_target_.forward(ws_actor_);
  smooth_target_action(next_action_, rng, h_.policy_noise, h_.noise_clip);
  compute_target_Q();
  critic_step();
  if (updates_ % h_.policy_delay != 0) return;
  actor_step();
  // Soft target updates.
  critic1_.soft_update_into(critic1_target_, h_.tau);
  critic2_.soft_update_into(critic2_target_, h_.tau);
  actor_.soft_update_into(actor_target_, h_.tau);
}

void Td3Agent::compute_target_Q() {
  critic_input(ws_critic1_, batch_.next_state, next_action_);
  const MatF& target_Q1 = critic1_target_.forward(ws_critic1_);  // in two workspaces: both outputs are read below
  const MatF& target_Q2 = critic2_target_.forward(ws_critic2_);
  clipped_double_q_target(batch_.reward, batch_.not_done, h_.gamma, target_Q1, target_Q2, target_Q_);
}

// Critic step: L = mean (Q1 - target_Q)^2 + mean (Q2 - target_Q)^2.
void Td3Agent::critic_step() {
  const float inv_B = 1.0f / static_cast<float>(h_.batch);
  critic_input(ws_critic1_, batch_.state, batch_.action);
  float loss = 0.0f;
  for (auto [net, ws, opt] : {std::tuple{&critic1_, &ws_critic1_, &critic1_optimizer_},
                              std::tuple{&critic2_, &ws_critic2_, &critic2_optimizer_}}) {
    const MatF& current_Q = net->forward(*ws);
    if (net == &critic1_) last_q_mean_ = current_Q.mean();
    dLoss_dQ_ = current_Q - target_Q_;
    loss += dLoss_dQ_.squaredNorm() * inv_B;
    dLoss_dQ_ *= 2.0f * inv_B;
    net->backward(*ws, dLoss_dQ_, ParamGrad::write, InputGrad::skip);
    if (net == &critic1_)
      last_critic_grad_norm_ = static_cast<float>(net->clip_gradient_norm(h_.grad_clip));
    else if (h_.grad_clip > 0.0f)
      net->clip_gradient_norm(h_.grad_clip);
    opt->step(*net);
  }
  last_critic_loss_ = loss;
}

// Delayed actor step: L = -mean Q1(s, pi(s)); dL/da through Q1's input. Critic 1's
// input still holds the batch's states from the critic step: only the actions change,
// and only the action rows of dL/d(input) are computed.
void Td3Agent::actor_step() {
  const float inv_B = 1.0f / static_cast<float>(h_.batch);
  ws_actor_.input = &batch_.state;
  ws_critic1_.act[0].bottomRows(action_dim_) = actor_.forward(ws_actor_);
  critic1_.forward(ws_critic1_);
  dLoss_dQ_.setConstant(-inv_B);
  critic1_.backward(ws_critic1_, dLoss_dQ_, ParamGrad::skip, InputGrad::write, state_dim_);
  dLoss_daction_ = ws_critic1_.input_grad.bottomRows(action_dim_);
  actor_.backward(ws_actor_, dLoss_daction_, ParamGrad::write, InputGrad::skip);
  if (h_.grad_clip > 0.0f) actor_.clip_gradient_norm(h_.grad_clip);
  actor_optimizer_.step(actor_);
}

}  // namespace uavvlc::td3
