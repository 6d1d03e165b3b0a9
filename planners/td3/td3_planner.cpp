// TD3-TDCTM (paper Sec. III, Algorithm 1): TD3 trained on the one scenario with the
// pheromone-driven reward; the planned trajectory is the greedy roll-out of the learned
// policy. The registered variants (kVariants) share this code and differ in their defaults;
// the design and every deviation from the paper are described in docs/td3.md.
// The planner never scores itself: bench/ replays the roll-out.
#include "planners/td3/td3_planner.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "util/errors.hpp"
#include "util/rng.hpp"
#include "util/text.hpp"
#include "planners/planner.hpp"
#include "planners/td3/learning_curve.hpp"
#include "planners/td3/memory_estimate.hpp"
#include "planners/td3/n_step.hpp"
#include "planners/td3/pheromone_env.hpp"
#include "planners/td3/td3_agent.hpp"
#include "planners/td3/td3_options.hpp"
#include "planners/td3/progress_bar.hpp"
#include "planners/td3/training.hpp"
#include "planners/allocators.hpp"

namespace uavvlc {
namespace {
using namespace td3;

// [-1, 1] is one turn of the heading (theta = pi (a + 1)): wrap a into it.
float wrap_unit(float a) {
  float u = std::fmod(a + 1.0f, 2.0f);
  if (u < 0.0f) u += 2.0f;
  return u - 1.0f;
}

class Td3Planner final : public Planner {
 public:
  explicit Td3Planner(const Variant& v) : o_(defaults_of(v)) { declare_all(); }

  PlanOutput solve(const Scenario& sc, std::uint64_t seed, const TerminationCondition& stop) override;
  // The replay buffer is allocated whole when training starts: refuse one that cannot fit.
  void check_resources(int gu_count) const override {
    const int sd = PheromoneEnv::state_dim_for(gu_count, o_.nearest_k), ad = PheromoneEnv::action_dim();
    check_buffer_fits("planners." + name() + ".buffer_capacity", o_.buffer_capacity, sd, ad, gu_count);
    check_networks_fit("planners." + name(), o_.hidden, sd, ad, hyper(), gu_count,  // memory_estimate.hpp
                       ReplayBuffer::bytes_for(sd, ad, o_.buffer_capacity), physical_memory_bytes());
  }

 private:
  void declare_all();
  void declare_environment_and_exploration();
  void declare_learning();
  Td3Hyper hyper() const;
  friend EnvOptions td3::env_options(const Planner& planner);
  EnvOptions environment() const;
  double episode_sigma(int ep) const;
  void explore_action(Td3Agent& agent, const VecF& s, double sigma, Rng& explore, long long transitions,
                      VecF& a) const;
  EpisodeStats train_episode(const Scenario& sc, PheromoneEnv& env, Td3Agent& agent, Rng& explore, int ep,
                             long long& transitions) const;
  bool train(const Scenario& sc, PheromoneEnv& env, PheromoneEnv& eval_env, TrainingState& st,
             const TerminationCondition& stop, const nlohmann::json& fingerprint) const;
  nlohmann::json fingerprint(const Scenario& sc, std::uint64_t seed) const;
  nlohmann::json info_json(const LearningCurve& curve, Td3Agent& agent, const PheromoneEnv& env, int episodes_run,
                           double train_s, const Snapshot& best, const Rollout& final_r) const;

  Td3Options o_;
};

// Each parameter once, bound to its field of o_; the defaults are the variant's.
void Td3Planner::declare_all() {
  declare_environment_and_exploration();
  declare_learning();
}

// The episode, the reward of Eqs. (6), (12), (13), the encoding and the exploration.
void Td3Planner::declare_environment_and_exploration() {
  declare_param("episodes", o_.episodes, {1, 1e6}, "training episodes N_max (paper: 8000)");
  declare_param("step_cap", o_.step_cap, {1, 1e6}, "slots per episode before truncation");
  declare_param("at_cap", o_.at_cap, {{"bootstrap", AtCap::bootstrap}, {"terminal", AtCap::terminal}},
                "the transition cut by the step cap: bootstrap (time limits as TD3's authors treat them) or terminal "
                "(no bootstrap, as if the mission ended there; lever, docs/td3.md)");
  declare_param("hidden", o_.hidden, {}, "hidden layer widths of the actor and both critics");
  declare_param("kappa_cov", o_.reward.kappa_cov, {1e-9, 1e9}, "pheromone per GU served, Eq. (12)");
  declare_param("kappa_dis", o_.reward.kappa_dis, {0, 1e9}, "pheromone lost per slot, Eq. (12)");
  declare_param("rho", o_.reward.rho, {0, 1e9},
                "kappa_con = rho (d_{i,n-1} - d_{i,n}) in the reception annulus, Eqs. (12)-(13)");
  declare_param("P_ob", o_.reward.P_ob, {0, 1e9}, "pheromone penalty of a move refused at the area's boundary");
  declare_param("reward_form", o_.reward_form, {{"difference", RewardForm::difference}, {"level", RewardForm::level}},
                "Eq. (6): level pays r_tanh(zeta_n) every slot (as printed); difference pays its change "
                "(deviation, docs/td3.md)");
  declare_param("con_form", o_.con_form, {{"printed", ConForm::printed}, {"clamped", ConForm::clamped}},
                "kappa_con, Eq. (13): printed pays a step that ends in the reception annulus (flying to and fro across "
                "the reception radius gains pheromone); clamped pays the change of the distance clamped to the annulus "
                "(potential-based; deviation, docs/td3.md)");
  declare_param("rho_guide", o_.reward.rho_guide, {0, 1e9},
                "guide beyond the reception radius, potential-based (deviation, docs/td3.md; paper: 0)");
  declare_param("nearest_k", o_.nearest_k, {0, 64},
                "the state also holds the relative position of the k nearest unserved GUs (deviation, docs/td3.md; "
                "paper: 0)");
  declare_param("action", o_.action, {{"vector", ActionForm::vector}, {"angle", ActionForm::angle}},
                "angle = heading pi (a_0 + 1), speed (a_1 + 1) / 2 (paper); vector = heading atan2(a_1, a_0), "
                "speed min(1, |a|) (deviation, docs/td3.md)");
  declare_param("kappa_r_dis", o_.reward.kappa_r_dis, {0, 1e9},
                "scale of r_dis = 1 / (distance flown) at completion (paper: 1)");
  declare_param("warmup", o_.warmup, {0, 1e9},
                "uniformly random actions for the first N transitions (TD3's start_timesteps), then pi(s) + noise");
  declare_param("expl_schedule", o_.expl_schedule,
                {{"episode", ExplSchedule::episode}, {"budget", ExplSchedule::budget}},
                "noise std = expl_noise * expl_decay^k: k = episode (paper), or k = episode * 8000 / episodes "
                "(the paper's N_max = 8000 schedule compressed to the budget)");
  declare_param("expl_noise", o_.expl_noise, {0, 10}, "exploration noise std at episode 0 (paper: 0.6, N(0, 0.36))");
  declare_param("expl_decay", o_.expl_decay, {0, 1}, "per-episode decay of the exploration std (paper's sigma)");
  declare_param("expl_floor", o_.expl_floor, {0, 10},
                "lower bound of the decayed exploration std (paper: 0; TD3's authors: a constant 0.1)");
}

// TD3's own hyperparameters, the levers, the evaluation and the output.
void Td3Planner::declare_learning() {
  declare_param("batch", o_.batch, {1, 65536}, "mini-batch |B|");
  declare_param("learning_starts", o_.learning_starts, {0, 1e9}, "R_th: updates start once |R| > R_th");
  declare_param("buffer_capacity", o_.buffer_capacity, {1, 1e8},
                "replay buffer transitions (ring; TD3's authors: 1e6; the earlier 1e5 collapsed training, docs/paper-budget.md)");
  declare_param("lr", o_.lr, {1e-9, 1}, "Adam learning rate (actor and critics)");
  declare_param("gamma", o_.gamma, {0, 1}, "discount");
  declare_param("tau", o_.tau, {0, 1}, "soft target update rate");
  declare_param("policy_noise", o_.policy_noise, {0, 10}, "target policy smoothing std");
  declare_param("noise_clip", o_.noise_clip, {0, 10}, "target policy smoothing clip");
  declare_param("policy_delay", o_.policy_delay, {1, 1000}, "critic updates per actor / target update");
  declare_param("grad_clip", o_.grad_clip, {0, 1e9},
                "max L2 norm of each network's gradient per step, clip_grad_norm_ (lever, docs/td3.md; 0 = none, "
                "TD3's authors)");
  declare_param("heading_noise", o_.heading_noise, {{"clip", HeadingNoise::clip}, {"wrap", HeadingNoise::wrap}},
                "action = angle only: noise on the heading a_0 is clipped to [-1, 1] like the speed (TD3), or "
                "wrapped around the circle (measured: explores less far); the vector action always clips");
  declare_param("random_start", o_.random_start, {0, 1},
                "fraction of training episodes started at a uniform random position (exploring starts; deviation, "
                "docs/td3.md; paper: 0)");
  declare_param("updates_per_step", o_.updates_per_step, {1, 64},
                "TD3 updates after each environment step (lever, docs/td3.md; TD3's authors: 1)");
  declare_param("n_step", o_.n_step, {1, 64},
                "n-step returns in the replay buffer: R = sum_{k<n} gamma^k r, bootstrapped with gamma^n (lever, "
                "docs/td3.md; TD3's authors: 1)");
  declare_param("eval_every", o_.eval_every, {1, 1e6}, "greedy evaluation every K episodes (learning curve)");
  declare_param("select", o_.select, {{"best", Select::best}, {"final", Select::final}},
                "planned path: greedy roll-out of the best-evaluated policy snapshot, or of the final policy");
  declare_param("progress", o_.progress, "progress bar on stderr while training (only when stderr is a terminal)");
}

Td3Hyper Td3Planner::hyper() const {
  Td3Hyper h;
  h.actor_hidden = h.critic_hidden = parse_layer_widths(o_.hidden, "planners." + name() + ".hidden");
  h.batch = o_.batch;
  h.learning_starts = o_.learning_starts;
  h.buffer_capacity = o_.buffer_capacity;
  h.lr = static_cast<float>(o_.lr);
  h.gamma = static_cast<float>(o_.gamma);
  h.tau = static_cast<float>(o_.tau);
  h.policy_noise = static_cast<float>(o_.policy_noise);
  h.noise_clip = static_cast<float>(o_.noise_clip);
  h.policy_delay = o_.policy_delay;
  h.grad_clip = static_cast<float>(o_.grad_clip);
  return h;
}

// The parameters of the environment (td3::env_options): the one mapping to PheromoneEnv's options.
EnvOptions Td3Planner::environment() const {
  EnvOptions e;
  e.reward = o_.reward;
  e.reward.difference = o_.reward_form == RewardForm::difference;
  e.reward.con_clamped = o_.con_form == ConForm::clamped;
  e.encoding = {o_.nearest_k, o_.action == ActionForm::vector};
  e.step_cap = o_.step_cap;
  return e;
}

// Exploration std of episode `ep`: max(expl_floor, expl_noise * expl_decay^k) (sigma of Algorithm 1).
double Td3Planner::episode_sigma(int ep) const {
  const double scale = o_.expl_schedule == ExplSchedule::budget ? 8000.0 / o_.episodes : 1.0;
  return std::max(o_.expl_floor, o_.expl_noise * std::pow(o_.expl_decay, ep * scale));
}

// Algorithm 1 line 6: a = pi(s) + sigma eps, kept inside the action box (TD3 clips;
// heading_noise = wrap wraps the angle action's heading around the circle instead); uniform
// random actions for the first `warmup` transitions (TD3's start_timesteps).
void Td3Planner::explore_action(Td3Agent& agent, const VecF& s, double sigma, Rng& explore, long long transitions,
                                VecF& a) const {
  if (transitions < o_.warmup) {
    for (int k = 0; k < 2; ++k) a(k) = static_cast<float>(2.0 * explore.uniform() - 1.0);
    return;
  }
  // Wrapping is for the angle action only: under the vector action a_0 is a coordinate.
  const bool wrap_heading = o_.heading_noise == HeadingNoise::wrap && o_.action == ActionForm::angle;
  const VecF pi = agent.act(s);
  a(0) = pi(0) + static_cast<float>(sigma * explore.normal());
  a(1) = std::clamp(pi(1) + static_cast<float>(sigma * explore.normal()), -1.0f, 1.0f);
  a(0) = wrap_heading ? wrap_unit(a(0)) : std::clamp(a(0), -1.0f, 1.0f);
}

// One training episode (Algorithm 1, lines 4-12).
EpisodeStats Td3Planner::train_episode(const Scenario& sc, PheromoneEnv& env, Td3Agent& agent, Rng& explore, int ep,
                                       long long& transitions) const {
  const double sigma = episode_sigma(ep);
  const double D = sc.area_m;
  // Exploring starts (random_start, docs/td3.md): a training episode from a uniform random
  // position; the planned roll-out always starts at the scenario's start.
  VecF s, s2, a(2);
  if (o_.random_start > 0.0 && explore.uniform() < o_.random_start)
    env.reset(s, {explore.uniform(0.0, D), explore.uniform(0.0, D)});
  else
    env.reset(s);
  NStepWindow window(o_.n_step, static_cast<float>(o_.gamma));
  const auto remember = [&agent](const VecF& s0, const VecF& a0, float R, const VecF& sn, bool done, float w) {
    agent.remember(s0, a0, R, sn, done, w);
  };
  EpisodeStats st;
  bool done = env.mission().complete();
  while (!done) {
    explore_action(agent, s, sigma, explore, transitions, a);
    ++transitions;
    const EnvStep step = env.step(a, s2);
    window.push(s, a, step.reward);
    if (step.terminal || step.truncated)
      window.flush(s2, step.terminal || (step.truncated && o_.at_cap == AtCap::terminal), remember);
    else if (window.full())
      window.emit_oldest(s2, false, remember);
    for (int k = 0; k < o_.updates_per_step && agent.ready(); ++k) {
      agent.update();
      st.critic_loss_sum += agent.last_critic_loss();
      st.q_sum += agent.last_q_mean();
      st.grad_norm_sum += agent.last_critic_grad_norm();
      ++st.updates;
    }
    st.ret += step.reward;
    s.swap(s2);
    done = step.terminal || step.truncated;
  }
  return st;
}

// What a progress file must have been written for: this planner, its parameters in force
// (the progress bar aside), the scenario and the seed.
nlohmann::json Td3Planner::fingerprint(const Scenario& sc, std::uint64_t seed) const {
  nlohmann::json params = this->params();
  params.erase("progress");
  nlohmann::json fp = {{"planner", name()}, {"params", params}, {"scenario", sc}, {"seed", seed}};
  if (!progress_file().context.empty()) fp["context"] = progress_file().context;  // the sweep's config
  return fp;
}

// Algorithm 1's outer loop from st.episode on, with a greedy evaluation every eval_every
// episodes; the progress file, if any, is written every every_s seconds and when stopped.
// Returns true when stopped before the last episode.
bool Td3Planner::train(const Scenario& sc, PheromoneEnv& env, PheromoneEnv& eval_env, TrainingState& st,
                       const TerminationCondition& stop, const nlohmann::json& fingerprint) const {
  using clock = std::chrono::steady_clock;
  const ProgressFile& pf = progress_file();
  const auto t0 = clock::now();
  auto last_save = t0;
  const double elapsed_before = st.elapsed_s;
  int saved_at = st.episode;  // a save at this episode count exists (or nothing to save yet)
  const auto save = [&] {
    st.elapsed_s = elapsed_before + std::chrono::duration<double>(clock::now() - t0).count();
    save_progress(st, pf.path, fingerprint);
    saved_at = st.episode;
    last_save = clock::now();
  };
  const ProgressBar bar(o_.progress, name(), sc.gu_count(), o_.episodes);
  while (st.episode < o_.episodes) {
    if (stop()) {
      if (!pf.path.empty() && saved_at != st.episode) save();
      return true;
    }
    const int ep = st.episode;
    const EpisodeStats es = train_episode(sc, env, st.agent, st.explore, ep, st.transitions);
    st.curve.add_episode(ep + 1, es, env.steps(), env.mission().served_count());
    if ((ep + 1) % o_.eval_every == 0 || ep + 1 == o_.episodes) {
      const Rollout r = greedy_rollout(st.agent.actor(), eval_env);
      st.curve.add_eval(ep + 1, r);
      st.best.offer(st.agent.actor(), r, ep + 1);
    }
    ++st.episode;
    bar.update(st.episode, es.ret, env.mission().served_count(), st.best.rollout);
    // No save after the last episode: the finished training is about to be returned.
    if (!pf.path.empty() && st.episode < o_.episodes &&
        std::chrono::duration<double>(clock::now() - last_save).count() >= pf.every_s)
      save();
  }
  st.elapsed_s = elapsed_before + std::chrono::duration<double>(clock::now() - t0).count();
  return false;
}

PlanOutput Td3Planner::solve(const Scenario& sc, std::uint64_t seed, const TerminationCondition& stop) {
  const EnvOptions e = environment();
  PheromoneEnv env(sc, e.reward, e.step_cap, e.encoding), eval_env(sc, e.reward, e.step_cap, e.encoding);
  TrainingState st{Td3Agent(env.state_dim(), env.action_dim(), hyper(), mix_seed(seed, 0xA6E)),
                   Rng(mix_seed(seed, 0xE8))};
  st.best = {st.agent.actor(), {}, 0, false};
  const nlohmann::json fp = fingerprint(sc, seed);
  if (!progress_file().path.empty() && progress_file().resume) load_progress(st, progress_file().path, fp);
  const bool stopped = train(sc, env, eval_env, st, stop, fp);

  const Rollout final_r = greedy_rollout(st.agent.actor(), eval_env);
  st.best.offer(st.agent.actor(), final_r, st.episode);
  const Rollout& chosen = o_.select == Select::best ? st.best.rollout : final_r;
  PlanOutput out;
  out.path = chosen.path;
  out.status = stopped ? PlanStatus::timeout : chosen.complete ? PlanStatus::exact : PlanStatus::approximate;
  out.info = info_json(st.curve, st.agent, env, st.episode, st.elapsed_s, st.best, final_r);
  return out;
}

nlohmann::json Td3Planner::info_json(const LearningCurve& curve, Td3Agent& agent, const PheromoneEnv& env,
                                     int episodes_run, double train_s, const Snapshot& best,
                                     const Rollout& final_r) const {
  const bool best_select = o_.select == Select::best;
  const Rollout& chosen = best_select ? best.rollout : final_r;
  const CurveSummary cs = analyze_curve(curve.returns, curve.lengths);
  return {
      {"episodes_run", episodes_run},
      {"train_time_s", train_s},
      {"updates", agent.updates()},
      {"transitions", agent.buffer().size()},
      {"state_dim", env.state_dim()},
      {"parameters", {{"actor", agent.actor().parameter_count()}, {"critic", agent.critic1().parameter_count()}}},
      {"convergence_episode", cs.convergence_episode},
      {"convergence_steps", cs.convergence_steps},
      {"convergence_rule",
       "first episode at which the moving average (window " + std::to_string(cs.window) +
           " = max(10, episodes/20)) of the episode return comes within 5% of its range of its highest value; "
           "steps: the slots flown up to it"},
      {"curve", cs},
      {"first_greedy_served_all_episode", curve.first_served_all},
      {"selected", best_select ? "best" : "final"},
      {"selected_episode", best_select ? best.episode : episodes_run},
      {"greedy_served", chosen.served},
      {"greedy_complete", chosen.complete},
      {"greedy_distance_m", chosen.distance_m},
      {"final_policy", {{"served", final_r.served}, {"complete", final_r.complete}, {"distance_m", final_r.distance_m}}},
      {"learning_curve",
       {{"episode", curve.episode},
        {"episode_return", curve.episode_return},
        {"episode_length", curve.episode_length},
        {"served", curve.served},
        {"critic_loss", curve.critic_loss},
        {"q_mean", curve.q_mean},
        {"critic_grad_norm", curve.critic_grad_norm},
        {"eval_every", o_.eval_every},
        {"greedy_eval", curve.greedy_eval}}},
  };
}

std::unique_ptr<Planner> make_variant(const char* name) {
  for (const auto& v : kVariants)
    if (std::string(v.name) == name) return std::make_unique<Td3Planner>(v);
  throw std::logic_error(std::string("no TD3 variant ") + name);
}

}  // namespace

std::vector<std::string> td3_planner_names() {
  std::vector<std::string> out;
  for (const auto& v : kVariants) out.emplace_back(v.name);
  return out;
}

td3::EnvOptions td3::env_options(const Planner& planner) {
  const auto* t = dynamic_cast<const Td3Planner*>(&planner);
  if (!t) throw InputError("planner " + planner.name() + ": not a td3 planner (its environment is a td3 planner's)");
  return t->environment();
}

}  // namespace uavvlc

UAVVLC_PLANNER_ALLOCATOR(td3) { return uavvlc::make_variant("td3"); }
UAVVLC_PLANNER_ALLOCATOR(td3_plain) { return uavvlc::make_variant("td3-plain"); }
UAVVLC_PLANNER_ALLOCATOR(td3_large) { return uavvlc::make_variant("td3-large"); }
UAVVLC_PLANNER_ALLOCATOR(td3_paper) { return uavvlc::make_variant("td3-paper"); }
