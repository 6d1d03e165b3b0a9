#pragma once
// The TD3 environment of paper Sec. III on top of env/'s Mission (which alone
// decides coverage and service): state, action mapping and the pheromone reward.
//
//  State s_n (2I + 3 floats): b_{i,n} (covered) and c_{i,n} (served) for every GU,
//  the UAV position w_n / D, and the pheromone as r_tanh(zeta_n) (bounded in (-1, 1);
//  zeta itself drifts without bound).
//  Action a in [-1, 1]^2 (the actor's tanh): heading theta = pi (a_0 + 1) in [0, 2 pi]
//  (0 and 2 pi are the same direction, the paper's (0, 2 pi]) and speed fraction
//  v / v_max = (a_1 + 1) / 2 in [0, 1], fed to Mission::step. v_max never enters on
//  its own: a slot moves v / v_max * d_max.
//  Pheromone, Eq. (12): zeta_n = zeta_{n-1} + I_cov,n kappa_cov
//        + sum_i delta(d_{i,n}) kappa^con_{i,n} - kappa_dis - P_ob [move refused],
//  delta of Eq. (13): 1 iff service radius < d_{i,n} <= reception radius and c_{i,n} = 0,
//  kappa^con_{i,n} = rho (d_{i,n-1} - d_{i,n}) (the sign that rewards approaching,
//  docs/paper.md). Reward, Eq. (6): r_n = r_tanh(zeta_n) (+ r_dis = 1 / sum d_n in the
//  slot that completes the mission), r_tanh(z) = 2 / (1 + exp(-z / (I kappa_cov))) - 1.
//  The original reward (td3-plain) is rho = 0; "large extra reward" is a large rho.
//  Options that deviate from the paper (reward_form = difference, rho_guide, nearest_k,
//  vector_action) are described, with their ablations, in docs/td3.md.
#include <utility>
#include <vector>

#include "env/mission.hpp"
#include "planners/td3/mlp.hpp"

namespace uavvlc::td3 {

struct PheromoneReward {
  double kappa_cov = 1.0;   // pheromone per GU served
  double kappa_dis = 0.02;  // fixed pheromone loss per slot
  double rho = 0.1;         // kappa_con scale per metre approached inside the reception annulus
  double P_ob = 0.5;        // penalty of a move refused by the boundary rule (measured: 0.05 lets greedy policies stall at the boundary)
  // Eq. (6) as printed pays the level r_tanh(zeta_n) every slot ("level"); "difference"
  // pays its change r_tanh(zeta_n) - r_tanh(zeta_{n-1}), so the undiscounted return
  // telescopes to the final shaped pheromone and finishing sooner is better.
  bool difference = false;
  double kappa_r_dis = 1.0;  // scale of r_dis = 1 / sum d_n at completion (paper: 1)
  double rho_guide = 0.0;    // guide beyond the reception radius: rho_guide (g_{n-1} - g_n) (paper: 0)
  // kappa_con of Eq. (13) as printed pays rho (d_{i,n-1} - d_{i,n}) for a step that ends in
  // the reception annulus: a step in from outside earns, the step back out costs nothing,
  // so flying to and fro across the reception radius gains pheromone without serving.
  // Clamped pays rho (c(d_{i,n-1}) - c(d_{i,n})), c = the distance clamped to [service
  // radius, reception radius]: potential-based, no gain from any loop (deviation; paper: false).
  bool con_clamped = false;
};

// How states and actions are encoded for the networks.
struct Encoding {
  int nearest_k = 0;           // relative vectors of the k nearest unserved GUs (paper: 0)
  bool vector_action = false;  // heading = atan2(a_1, a_0), speed = min(1, |a|) (paper: false)
};

struct EnvStep {
  float reward = 0.0f;
  bool terminal = false;   // mission complete (does not bootstrap)
  bool truncated = false;  // step cap reached (bootstraps)
  SlotOutcome slot;
};

class PheromoneEnv {
 public:
  PheromoneEnv(const Scenario& s, const PheromoneReward& r, int step_cap, Encoding enc = {});

  int state_dim() const { return state_dim_for(I_, k_); }
  // 2I + 3 floats, plus 3 per nearest unserved GU encoded (k <= I).
  static constexpr int state_dim_for(int gu_count, int nearest_k) {
    return 2 * gu_count + 3 + 3 * (nearest_k < gu_count ? nearest_k : gu_count);
  }
  static constexpr int action_dim() { return 2; }
  static double heading(float a0);     // [-1, 1] -> [0, 2 pi]
  static double speed_frac(float a1);  // [-1, 1] -> [0, 1]
  // The slot's (heading, speed fraction) for an action under this encoding.
  std::pair<double, double> command(const VecF& a) const;

  void reset(VecF& state);  // Algorithm 1 line 4: s_0 and zeta_0 = 0, at the scenario's start
  // The same from another start position (exploring starts, training only); the
  // Mission is rebuilt only when the start changes.
  void reset(VecF& state, Vec2 start);
  EnvStep step(const VecF& action, VecF& next_state);

  const Mission& mission() const { return m_; }
  double zeta() const { return zeta_; }
  int steps() const { return m_.slots(); }
  double r_tanh(double zeta) const;

 private:
  void observe(VecF& state) const;
  void distances(std::vector<double>& d) const;
  double guide(const std::vector<double>& d) const;  // g of distances d to the GUs, over the unserved ones
  double approach() const;  // kappa_con's distance term of this slot, summed over the unserved GUs

  Scenario sc_;
  Mission m_;
  PheromoneReward rw_;
  int step_cap_, I_, k_;
  bool vector_action_;
  double guide_prev_ = 0.0;  // g_{n-1}
  double rsv_, rrx_;  // service and reception radii
  double zeta_ = 0.0, level_prev_ = 0.0;  // zeta_n and r_tanh(zeta_{n-1})
  std::vector<double> d_prev_, d_now_;
  mutable std::vector<int> order_;  // scratch for the nearest-k features
};

}  // namespace uavvlc::td3
