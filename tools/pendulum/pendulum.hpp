#pragma once
// Gymnasium's Pendulum-v1 in C++, a task with a known answer for the TD3 engine (no part of
// the VLC environment): the engine driven through the TD3 authors' protocol on it should
// reach the published returns (TD3 reaches about -150 to -200 after 20 to 30 thousand steps).
#include <cstdint>
#include <functional>
#include <vector>

#include "util/rng.hpp"
#include "planners/td3/mlp.hpp"

namespace uavvlc::td3 {

/// Pendulum-v1 dynamics as Gymnasium defines them: max speed 8, max torque 2, dt 0.05,
/// g = 10, m = l = 1, reward -(theta^2 + 0.1 theta_dot^2 + 0.001 u^2), theta normalised to
/// [-pi, pi); observation (cos theta, sin theta, theta_dot); 200 steps, then truncation.
class Pendulum {
 public:
  static constexpr double kMaxSpeed = 8.0, kMaxTorque = 2.0, kDt = 0.05, kG = 10.0, kM = 1.0, kL = 1.0;
  static constexpr int kEpisodeSteps = 200;

  /// theta ~ U(-pi, pi), theta_dot ~ U(-1, 1), as Gymnasium's reset.
  void reset(Rng& rng);
  /// Applies torque u = 2 a (a in [-1, 1], clipped); returns the reward of the step.
  double step(double a);
  /// The observation (cos theta, sin theta, theta_dot) of the current state.
  VecF observe() const;
  /// The 200-step time limit: a truncation (bootstraps), never a terminal state.
  bool truncated() const { return t_ >= kEpisodeSteps; }
  double theta() const { return theta_; }
  double theta_dot() const { return theta_dot_; }
  void set_state(double theta, double theta_dot) { theta_ = theta, theta_dot_ = theta_dot, t_ = 0; }

 private:
  double theta_ = 0.0, theta_dot_ = 0.0;
  int t_ = 0;
};

/// The TD3 authors' protocol on Pendulum (Fujimoto et al. 2018, their main.py), with the
/// network width as a knob so a small test can run it.
struct PendulumProtocol {
  std::vector<int> hidden{256, 256};  // actor and critics
  long long total_steps = 30000;      // environment steps
  long long start_steps = 10000;      // uniform random actions before the policy acts (start_timesteps)
  double expl_noise = 0.1;            // Gaussian exploration std, in units of the max torque
  long long eval_every = 5000;        // greedy evaluation every K steps (and at step 0)
  int eval_episodes = 10;             // episodes per evaluation
  int batch = 256;
};

/// One point of the evaluation curve: the mean greedy return over eval_episodes.
struct PendulumEval {
  long long step = 0;
  double mean_return = 0.0;
};

/// Trains a fresh Td3Agent (seed) with the protocol; returns the evaluation curve and, when
/// given, hands each evaluation to on_eval as it is made (progress of a long run).
std::vector<PendulumEval> train_pendulum(const PendulumProtocol& p, std::uint64_t seed,
                                         const std::function<void(const PendulumEval&)>& on_eval = {});

}  // namespace uavvlc::td3
