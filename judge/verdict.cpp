#include "judge/verdict.hpp"

#include <string>
#include <utility>

#include "judge/lower_bound.hpp"
#include "judge/order_split.hpp"
#include "util/interrupt.hpp"
#include "util/once_cache.hpp"

namespace uavvlc::judge {
namespace {

// The bound is a pure function of the scenario and costs ~0.3 s at I = 30, while every
// planner of a sweep flies the same scenarios: compute it once per scenario (and bound
// budget) per process, also when several threads reach the same scenario at once.
std::pair<double, nlohmann::json> lower_bound_of(const Scenario& sc, const JudgeOptions& o) {
  static OnceCache<std::string, std::pair<double, nlohmann::json>> memo;
  const std::string key = nlohmann::json(sc).dump() + std::to_string(o.bound_nodes) + "/" + std::to_string(o.bound_budget_s);
  return memo.get(key, [&] {
    LowerBoundOptions opt;
    opt.bnb_nodes = o.bound_nodes;
    opt.bnb_time_s = o.bound_budget_s;
    const auto lb = cetsp_lower_bound(sc, opt);
    return std::pair<double, nlohmann::json>{lb.value, to_json(lb)};
  });
}

}  // namespace

Verdict judge_path(const Scenario& sc, const Path& path, const JudgeOptions& opt) {
  Verdict v;
  v.replay = replay(sc, path);
  // After Ctrl-C the run is discarded anyway: do not keep the user waiting for its bound.
  if (opt.lower_bound && !interrupt_flag().load())
    std::tie(v.lower_bound_m, v.lower_bound) = lower_bound_of(sc, opt);
  if (opt.order_split && v.replay.complete) v.order_optimum_m = order_optimum(sc, v.replay.served_order);
  return v;
}

nlohmann::json gap_json(const ReplayResult& replay, const std::optional<double>& lower_bound_m) {
  if (!lower_bound_m || !replay.complete || !(*lower_bound_m > 0)) return nullptr;
  return replay.distance_m / *lower_bound_m - 1.0;
}

}  // namespace uavvlc::judge
