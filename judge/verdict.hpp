#pragma once
// The judge's verdict on one path: its mission replay (env/mission.hpp, the only judge of
// what a path achieves), the certified lower bound of the scenario, the gap to it, and the
// order optimum behind the order vs routing split. bench/ records it; no planner sees it.
#include <optional>

#include <nlohmann/json.hpp>

#include "env/mission.hpp"
#include "env/scenario.hpp"

namespace uavvlc::judge {

struct JudgeOptions {
  bool lower_bound = true;    // compute the scenario's certified lower bound
  long bound_nodes = 3000;    // its order branch and bound: fixed-order evaluations
  double bound_budget_s = 0;  // and wall-clock cap (0: none; a cap makes it speed-dependent)
  bool order_split = true;    // the order optimum of a complete mission's served order
};

struct Verdict {
  ReplayResult replay;
  std::optional<double> lower_bound_m;    // unset when not asked for (or after Ctrl-C)
  nlohmann::json lower_bound;             // its parts (judge/lower_bound.hpp)
  std::optional<double> order_optimum_m;  // unset when not asked for or the mission is incomplete
};

// Replays `path` and adds what `opt` asks for. The bound depends on the scenario alone, so it
// is computed once per scenario and options per process, also when threads ask at once.
Verdict judge_path(const Scenario& sc, const Path& path, const JudgeOptions& opt);

// distance_m / lower_bound_m - 1 of a complete mission; null without a positive bound.
nlohmann::json gap_json(const ReplayResult& replay, const std::optional<double>& lower_bound_m);

}  // namespace uavvlc::judge
