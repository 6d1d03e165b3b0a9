#pragma once
// The record of a TD3 planner's training (docs/td3.md): the per-episode learning curve, the
// greedy roll-outs, the best policy snapshot, and the whole state between two episodes that a
// progress file holds, so that a stopped training goes on to the result it would have had.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "geom/geometry.hpp"
#include "util/rng.hpp"
#include "planners/td3/pheromone_env.hpp"
#include "planners/td3/td3_agent.hpp"

namespace uavvlc::td3 {

/// A greedy roll-out of a policy: the path flown and what it achieved.
struct Rollout {
  Path path;
  int served = 0;
  bool complete = false;
  double distance_m = 0.0;
  int slots = 0;
};
void to_json(nlohmann::json& j, const Rollout& r);
void from_json(const nlohmann::json& j, Rollout& r);

/// Greedy roll-out of `actor` (no noise) on `env` until completion or the step cap.
Rollout greedy_rollout(const Mlp& actor, PheromoneEnv& env);

/// Better greedy result: more GUs served, then shorter.
bool better(const Rollout& a, const Rollout& b);

/// What one training episode yields: its return, its critics' summed loss, Q1 and critic 1's
/// gradient norm over its updates.
struct EpisodeStats {
  double ret = 0.0, critic_loss_sum = 0.0, q_sum = 0.0, grad_norm_sum = 0.0;
  int updates = 0;
};

/// The per-episode record of a training run, and the greedy evaluations (info.learning_curve).
struct LearningCurve {
  nlohmann::json episode = nlohmann::json::array(), episode_return = nlohmann::json::array(),
                 episode_length = nlohmann::json::array(), served = nlohmann::json::array(),
                 greedy_eval = nlohmann::json::array();
  nlohmann::json critic_loss = nlohmann::json::array();  // per-episode mean: diverging critics show here
  nlohmann::json q_mean = nlohmann::json::array();       // per-episode mean of Q1 over the batches: a drifting critic shows here
  nlohmann::json critic_grad_norm = nlohmann::json::array();  // per-episode mean, before clipping: scale of grad_clip
  std::vector<double> returns;  // = episode_return, for analyze_curve
  std::vector<int> lengths;     // = episode_length
  int first_served_all = -1;

  void add_episode(int ep, const EpisodeStats& st, int length, int served_count);
  void add_eval(int ep, const Rollout& r);
};
void to_json(nlohmann::json& j, const LearningCurve& c);
void from_json(const nlohmann::json& j, LearningCurve& c);

/// The best greedy policy seen so far (select = best), and the episode it was evaluated after.
struct Snapshot {
  Mlp actor;
  Rollout rollout;
  int episode = 0;
  bool have = false;

  void offer(const Mlp& a, const Rollout& r, int ep);
};

/// A training run between two episodes: everything the episodes still to come depend on.
struct TrainingState {
  TrainingState(Td3Agent a, Rng e) : agent(std::move(a)), explore(e) {}
  Td3Agent agent;
  Rng explore;  // exploration noise, warm-up actions and random starts
  LearningCurve curve;
  Snapshot best;
  long long transitions = 0;  // environment steps taken (the warm-up counts them)
  int episode = 0;            // episodes finished
  double elapsed_s = 0.0;     // training wall time so far, over every process that ran it
};

/// Writes `st` to the progress file `path`: the agent with its replay buffer in
/// PATH.agent.<episode> (checkpoint.hpp), the rest with `fingerprint` (what the run is: planner,
/// parameters, scenario, seed) as JSON in PATH, replaced atomically, then the agent file of the
/// previous save is removed. A save is consistent at every instant: PATH names a complete file.
/// Call between episodes, at most once per episode. InputError naming the file on failure.
void save_progress(TrainingState& st, const std::string& path, const nlohmann::json& fingerprint);

/// Restores `st` from the progress file `path`; false (and `st` unchanged) when there is none.
/// InputError naming the file, `st` unchanged, when it is damaged or was written for another
/// run (its fingerprint differs from `fingerprint`).
bool load_progress(TrainingState& st, const std::string& path, const nlohmann::json& fingerprint);

}  // namespace uavvlc::td3
