#include "bench/lib/sweep.hpp"

#include <algorithm>
#include <chrono>

#include "env/scenario.hpp"
#include "judge/order_split.hpp"
#include "judge/verdict.hpp"
#include "planners/registry.hpp"
#include "util/errors.hpp"
#include "util/rng.hpp"

namespace uavvlc {

std::vector<double> resolve_altitudes(const BenchConfig& c, const Channel& ch) {
  std::vector<double> out;
  for (const auto& a : c.sweep.altitudes) {
    const double h = a.is_string() ? ch.optimal_altitude() : a.get<double>();
    check_feasible(ch, h);
    if (std::find(out.begin(), out.end(), h) != out.end())
      throw InputError("sweep.altitudes (--altitudes): " + a.dump() + " resolves to h = " + nlohmann::json(h).dump() +
                       " m, which is already listed: each altitude must appear once");
    out.push_back(h);
  }
  return out;
}

std::vector<Cell> make_cells(const BenchConfig& c, const std::vector<double>& altitudes) {
  std::vector<Cell> cells;
  for (const auto& p : c.sweep.planners)
    for (int I : c.sweep.gu_counts)
      for (double h : altitudes)
        for (int seed = 1; seed <= c.sweep.seeds; ++seed) cells.push_back({p, I, h, seed});
  return cells;
}

std::uint64_t planner_seed(const Cell& cell) {
  return mix_seed(static_cast<std::uint64_t>(cell.seed), static_cast<std::uint64_t>(cell.gu_count), 0x91A77E5ULL);
}

RunRecord run_cell(const BenchConfig& c, const Channel& ch, const Cell& cell, const ProgressFile& progress) {
  Scenario sc = make_scenario(ch, cell.gu_count, cell.altitude_m, static_cast<std::uint64_t>(cell.seed));
  sc.closed_tour = c.closed_tour;
  return run_scenario(c, sc, cell, progress);
}

RunRecord run_scenario(const BenchConfig& c, const Scenario& sc, const Cell& cell, const ProgressFile& progress) {
  auto planner = make_planner(cell.planner);
  planner->set_params(c.planners.contains(cell.planner) ? c.planners.at(cell.planner) : nlohmann::json::object());
  planner->set_progress_file(progress);
  const TerminationCondition stop;
  const auto t0 = std::chrono::steady_clock::now();
  PlanOutput out = planner->solve(sc, planner_seed(cell), stop);
  const auto t1 = std::chrono::steady_clock::now();
  return judge_path(c, sc, cell, std::move(out), std::chrono::duration<double>(t1 - t0).count());
}

RunRecord judge_path(const BenchConfig& c, const Scenario& sc, const Cell& cell, PlanOutput out, double plan_time_s) {
  RunRecord r;
  r.cell = cell;
  r.status = to_string(out.status);
  r.plan_time_s = plan_time_s;
  r.waypoints = out.path.size();
  r.info = std::move(out.info);
  r.scenario = sc;
  judge::JudgeOptions opt;
  opt.lower_bound = c.lower_bound;
  opt.bound_nodes = c.bound_nodes;
  opt.bound_budget_s = c.bound_budget_s;
  opt.order_split = c.order_split;
  judge::Verdict v = judge::judge_path(sc, out.path, opt);  // the judge
  r.replay = std::move(v.replay);
  r.lower_bound_m = v.lower_bound_m;
  r.lower_bound = std::move(v.lower_bound);
  r.order_optimum_m = v.order_optimum_m;
  return r;
}

nlohmann::json to_json(const RunRecord& r, bool record_path) {
  nlohmann::json j = {{"planner", r.cell.planner},
                      {"gu_count", r.cell.gu_count},
                      {"altitude_m", r.cell.altitude_m},
                      {"seed", r.cell.seed},
                      {"status", r.status},
                      {"served_all", r.replay.served_all},
                      {"served_count", r.replay.served_count},
                      {"distance_m", r.replay.distance_m},
                      {"slots", r.replay.slots},
                      {"plan_time_s", r.plan_time_s},
                      {"path_length_m", r.replay.path_length_m},
                      {"waypoints", r.waypoints},
                      {"refused_moves", r.replay.refused_moves},
                      {"max_slot_m", r.replay.max_slot_m},
                      {"service_radius_m", r.scenario.service_radius_m},
                      {"reception_radius_m", r.scenario.reception_radius_m},
                      {"lower_bound_m", r.lower_bound_m ? nlohmann::json(*r.lower_bound_m) : nlohmann::json(nullptr)},
                      {"gap", judge::gap_json(r.replay, r.lower_bound_m)},
                      {"lower_bound", r.lower_bound},
                      {"served_order", r.replay.served_order},
                      {"order_optimum_m", r.order_optimum_m ? nlohmann::json(*r.order_optimum_m) : nlohmann::json(nullptr)},
                      {"info", r.info}};
  j["routing_excess"] = routing_excess_json(j["distance_m"], j["order_optimum_m"]);
  if (record_path) {
    j["flown_path"] = r.replay.flown;
    j["scenario"] = r.scenario;
  }
  return j;
}

}  // namespace uavvlc
