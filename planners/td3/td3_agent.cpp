#include "planners/td3/td3_agent.hpp"

#include <algorithm>

#include "env/rng.hpp"

namespace uavvlc::td3 {
namespace {
std::vector<int> layer_sizes(int in, const std::vector<int>& hidden, int out) {
  std::vector<int> s{in};
  s.insert(s.end(), hidden.begin(), hidden.end());
  s.push_back(out);
  return s;
}
}  // namespace

Td3Agent::Td3Agent(int state_dim, int action_dim, const Td3Hyper& h, std::uint64_t seed)
    : sd_(state_dim), ad_(action_dim), h_(h), seed_(seed),
      actor_(layer_sizes(state_dim, h.actor_hidden, action_dim), OutputActivation::tanh, mix_seed(seed, 1)),
      q1_(layer_sizes(state_dim + action_dim, h.critic_hidden, 1), OutputActivation::identity, mix_seed(seed, 2)),
      q2_(layer_sizes(state_dim + action_dim, h.critic_hidden, 1), OutputActivation::identity, mix_seed(seed, 3)),
      R_(state_dim, action_dim, h.buffer_capacity) {
  // Algorithm 1, line 2: theta' <- theta, phi' <- phi.
  actor_t_ = actor_;
  q1_t_ = q1_;
  q2_t_ = q2_;
  const AdamConfig ac{h.lr};
  opt_actor_ = Adam(actor_, ac);
  opt_q1_ = Adam(q1_, ac);
  opt_q2_ = Adam(q2_, ac);
  const int B = h.batch;
  batch_.resize(sd_, ad_, B);
  actor_.prepare(ws_act1_, 1);
  actor_.prepare(ws_actor_, B);
  actor_.prepare(ws_actor_t_, B);
  for (auto* ws : {&ws_q1_, &ws_q2_, &ws_q1_t_, &ws_q2_t_}) q1_.prepare(*ws, B);
  a2_.resize(ad_, B);
  y_.resize(1, B);
  dq_.resize(1, B);
  da_.resize(ad_, B);
  act_out_.resize(ad_);
}

const VecF& Td3Agent::act(const VecF& s) {
  ws_act1_.act[0].col(0) = s;
  act_out_ = actor_.forward(ws_act1_).col(0);
  return act_out_;
}

void Td3Agent::critic_input(MlpWorkspace& ws, const MatF& s, const MatF& a) const {
  ws.act[0].topRows(sd_) = s;
  ws.act[0].bottomRows(ad_) = a;
}

void Td3Agent::update() {
  const int B = h_.batch;
  const float inv_B = 1.0f / static_cast<float>(B);
  Rng rng(mix_seed(seed_, static_cast<std::uint64_t>(updates_), 0x7D3));
  ++updates_;
  R_.sample(rng, batch_);

  // Target: y = r + not_done * gamma * min(Q1'(s', a~), Q2'(s', a~)),
  // a~ = clip(pi'(s') + clip(N(0, 0.2), -0.5, 0.5), -1, 1).
  ws_actor_t_.act[0] = batch_.s2;
  a2_ = actor_t_.forward(ws_actor_t_);
  for (int j = 0; j < B; ++j)
    for (int i = 0; i < ad_; ++i) {
      const float eps = std::clamp(h_.policy_noise * static_cast<float>(rng.normal()), -h_.noise_clip, h_.noise_clip);
      a2_(i, j) = std::clamp(a2_(i, j) + eps, -1.0f, 1.0f);
    }
  critic_input(ws_q1_t_, batch_.s2, a2_);
  const MatF& q1t = q1_t_.forward(ws_q1_t_);
  ws_q2_t_.act[0] = ws_q1_t_.act[0];
  const MatF& q2t = q2_t_.forward(ws_q2_t_);
  y_ = batch_.r.array() + h_.gamma * batch_.nd.array() * q1t.array().min(q2t.array());

  // Critic step: L = mean (Q1 - y)^2 + mean (Q2 - y)^2.
  critic_input(ws_q1_, batch_.s, batch_.a);
  ws_q2_.act[0] = ws_q1_.act[0];
  float loss = 0.0f;
  for (auto [net, ws, opt] : {std::tuple{&q1_, &ws_q1_, &opt_q1_}, std::tuple{&q2_, &ws_q2_, &opt_q2_}}) {
    const MatF& q = net->forward(*ws);
    dq_ = q - y_;
    loss += dq_.squaredNorm() * inv_B;
    dq_ *= 2.0f * inv_B;
    net->backward(*ws, dq_, true, false);
    opt->step(*net);
  }
  last_critic_loss_ = loss;

  if (updates_ % h_.policy_delay != 0) return;
  // Delayed actor step: L = -mean Q1(s, pi(s)); dL/da through Q1's input.
  ws_actor_.act[0] = batch_.s;
  critic_input(ws_q1_, batch_.s, actor_.forward(ws_actor_));
  q1_.forward(ws_q1_);
  dq_.setConstant(-inv_B);
  q1_.backward(ws_q1_, dq_, false, true);
  da_ = ws_q1_.input_grad.bottomRows(ad_);
  actor_.backward(ws_actor_, da_, true, false);
  opt_actor_.step(actor_);
  // Soft target updates.
  q1_.soft_update_into(q1_t_, h_.tau);
  q2_.soft_update_into(q2_t_, h_.tau);
  actor_.soft_update_into(actor_t_, h_.tau);
}

}  // namespace uavvlc::td3
