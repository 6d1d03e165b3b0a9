#include "tools/pendulum/pendulum.hpp"

#include <algorithm>
#include <cmath>

#include "planners/td3/td3_agent.hpp"

namespace uavvlc::td3 {
namespace {

// Gymnasium's angle_normalize: ((x + pi) mod 2 pi) - pi.
double angle_normalize(double x) {
  const double two_pi = 2.0 * M_PI;
  double u = std::fmod(x + M_PI, two_pi);
  if (u < 0.0) u += two_pi;
  return u - M_PI;
}

// Mean greedy return over p.eval_episodes fresh starts (the authors' eval_policy).
double evaluate(Td3Agent& agent, const PendulumProtocol& p, std::uint64_t seed) {
  Rng rng(mix_seed(seed, 0xE7A1));
  Pendulum env;
  double total = 0.0;
  for (int e = 0; e < p.eval_episodes; ++e) {
    env.reset(rng);
    while (!env.truncated()) total += env.step(agent.act(env.observe())(0));
  }
  return total / p.eval_episodes;
}

}  // namespace

void Pendulum::reset(Rng& rng) {
  theta_ = rng.uniform(-M_PI, M_PI);
  theta_dot_ = rng.uniform(-1.0, 1.0);
  t_ = 0;
}

double Pendulum::step(double a) {
  const double u = std::clamp(a, -1.0, 1.0) * kMaxTorque;
  const double th = angle_normalize(theta_);
  const double cost = th * th + 0.1 * theta_dot_ * theta_dot_ + 0.001 * u * u;
  // Semi-implicit Euler, as Gymnasium: the new speed (clipped) moves the angle.
  double w = theta_dot_ + (3.0 * kG / (2.0 * kL) * std::sin(theta_) + 3.0 / (kM * kL * kL) * u) * kDt;
  w = std::clamp(w, -kMaxSpeed, kMaxSpeed);
  theta_ += w * kDt;
  theta_dot_ = w;
  ++t_;
  return -cost;
}

VecF Pendulum::observe() const {
  VecF o(3);
  o << static_cast<float>(std::cos(theta_)), static_cast<float>(std::sin(theta_)), static_cast<float>(theta_dot_);
  return o;
}

std::vector<PendulumEval> train_pendulum(const PendulumProtocol& p, std::uint64_t seed,
                                         const std::function<void(const PendulumEval&)>& on_eval) {
  Td3Hyper h;
  h.actor_hidden = h.critic_hidden = p.hidden;
  h.batch = p.batch;
  h.buffer_capacity = static_cast<int>(std::max<long long>(p.total_steps, 1));
  // The authors train from their 0-based step start_timesteps on: once the buffer holds
  // more than start_steps transitions (Td3Agent::ready is |R| > learning_starts).
  h.learning_starts = static_cast<int>(p.start_steps);
  Td3Agent agent(3, 1, h, mix_seed(seed, 0xA6E));
  Rng rng(mix_seed(seed, 0xE8));
  Pendulum env;
  env.reset(rng);
  std::vector<PendulumEval> curve;
  auto record = [&](long long t) {
    curve.push_back({t, evaluate(agent, p, seed)});
    if (on_eval) on_eval(curve.back());
  };
  record(0);
  VecF s = env.observe(), a(1);
  for (long long t = 1; t <= p.total_steps; ++t) {
    if (t <= p.start_steps) a(0) = static_cast<float>(rng.uniform(-1.0, 1.0));
    else a(0) = std::clamp(agent.act(s)(0) + static_cast<float>(p.expl_noise * rng.normal()), -1.0f, 1.0f);
    const float r = static_cast<float>(env.step(a(0)));
    const VecF s2 = env.observe();
    agent.remember(s, a, r, s2, false);  // the 200-step limit is a truncation: it bootstraps
    if (agent.ready()) agent.update();
    s = s2;
    if (env.truncated()) {
      env.reset(rng);
      s = env.observe();
    }
    if (t % p.eval_every == 0) record(t);
  }
  return curve;
}

}  // namespace uavvlc::td3
