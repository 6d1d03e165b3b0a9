#pragma once
// The options of the TD3 planners: every parameter's field and default, and what distinguishes
// the registered variants. Td3Planner (td3_planner.cpp) declares each field under its name.
#include <string>
#include <vector>

#include "planners/td3/pheromone_env.hpp"
#include "planners/td3/td3_agent.hpp"

namespace uavvlc::td3 {

// What distinguishes the registered variants (docs/planners.md): their extra reward, and
// whether the deviations of docs/td3.md are on. rho: "suitable" 0.1 and "large" 2.0 per
// metre approached (Fig. 2(c)); rho_guide: the guide beyond the reception radius.
struct Variant {
  const char* name;
  double rho, rho_guide;
  bool deviations;
};
constexpr Variant kVariants[] = {
    {"td3", 0.1, 0.05, true},
    {"td3-plain", 0.0, 0.0, true},
    {"td3-large", 2.0, 0.05, true},
    {"td3-paper", 0.1, 0.0, false},
};

enum class RewardForm { difference, level };
enum class ConForm { printed, clamped };
enum class AtCap { bootstrap, terminal };
enum class ActionForm { vector, angle };
enum class ExplSchedule { episode, budget };
enum class HeadingNoise { clip, wrap };
enum class Select { best, final };

// "64,64" for {64, 64}: how the `hidden` parameter spells Td3Hyper's layer widths.
inline std::string widths_text(const std::vector<int>& widths) {
  std::string out;
  for (int w : widths) out += (out.empty() ? "" : ",") + std::to_string(w);
  return out;
}

// Every parameter of a TD3 planner; Td3Planner's constructor binds each to its name. Where
// Td3Hyper (the engine's own struct) has the value, the default is read from it, not repeated.
struct Td3Options {
  int episodes = 300, step_cap = 300;
  AtCap at_cap = AtCap::bootstrap;
  std::string hidden = widths_text(Td3Hyper{}.actor_hidden);
  PheromoneReward reward;  // kappa_cov, kappa_dis, rho, P_ob, kappa_r_dis, rho_guide
  RewardForm reward_form = RewardForm::difference;
  ConForm con_form = ConForm::printed;
  int nearest_k = 3;
  ActionForm action = ActionForm::vector;
  int warmup = Td3Hyper{}.learning_starts;
  ExplSchedule expl_schedule = ExplSchedule::episode;
  double expl_noise = 1.0, expl_decay = 0.999, expl_floor = 0.0;
  int batch = Td3Hyper{}.batch, learning_starts = Td3Hyper{}.learning_starts,
      buffer_capacity = Td3Hyper{}.buffer_capacity, policy_delay = Td3Hyper{}.policy_delay;
  // Stored as double (the JSON config records these values); Td3Hyper holds them as float.
  double lr = Td3Hyper{}.lr, gamma = Td3Hyper{}.gamma, tau = Td3Hyper{}.tau,
         policy_noise = Td3Hyper{}.policy_noise, noise_clip = Td3Hyper{}.noise_clip, grad_clip = Td3Hyper{}.grad_clip;
  HeadingNoise heading_noise = HeadingNoise::clip;
  double random_start = 0.5;
  int updates_per_step = 1, n_step = 1;  // levers (docs/td3.md): 1 and 1 are the authors' TD3
  int eval_every = 1;
  Select select = Select::best;
  bool progress = true;
};

inline Td3Options defaults_of(const Variant& v) {
  Td3Options o;
  o.reward.rho = v.rho;
  o.reward.rho_guide = v.rho_guide;
  if (!v.deviations) {  // the paper as printed (docs/td3.md, "The deviations")
    o.reward_form = RewardForm::level;
    o.nearest_k = 0;
    o.action = ActionForm::angle;
    o.warmup = 0;
    o.expl_noise = 0.6;
    o.random_start = 0.0;
  }
  return o;
}

}  // namespace uavvlc::td3
