#pragma once
// The sweep: parameters -> scenario -> planner -> path -> mission replay -> metrics.
// bench/ only wires env/, planners/ and judge/; the replay is the only judge.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/lib/config.hpp"
#include "env/channel.hpp"
#include "env/mission.hpp"
#include "env/scenario.hpp"
#include "planners/planner.hpp"

namespace uavvlc {

struct Cell {
  std::string planner;
  int gu_count = 0;
  double altitude_m = 0.0;
  int seed = 0;
};

struct RunRecord {
  Cell cell;
  std::string status;  // the planner's PlanStatus
  ReplayResult replay;
  double plan_time_s = 0.0;
  std::size_t waypoints = 0;
  nlohmann::json info;  // planner extras
  Scenario scenario;    // what was flown over (GUs, radii at this altitude), for the JSON
  std::optional<double> lower_bound_m;  // unset when config.lower_bound is false;  // certified lower bound on the scenario's optimum (judge/lower_bound.hpp)
  nlohmann::json lower_bound;  // its parts
  std::optional<double> order_optimum_m;  // judge/order_split.hpp; unset when off or incomplete
};

// Resolved altitudes ("opt" -> Eq. (11)), each checked for feasibility before any planning.
std::vector<double> resolve_altitudes(const BenchConfig& c, const Channel& ch);

// Cells in a fixed order: planner (as listed), gu_count, altitude, seed.
std::vector<Cell> make_cells(const BenchConfig& c, const std::vector<double>& altitudes);

// Seed of a cell's planner: depends on (seed, I) only, the same for every planner.
std::uint64_t planner_seed(const Cell& cell);

// `progress`: where the planner may keep its progress (planner.hpp, ProgressFile); none by default.
RunRecord run_cell(const BenchConfig& c, const Channel& ch, const Cell& cell, const ProgressFile& progress = {});
// The same on a given scenario (run_cell builds it from the cell; --instance imports it).
RunRecord run_scenario(const BenchConfig& c, const Scenario& sc, const Cell& cell, const ProgressFile& progress = {});
// The judging half of run_scenario: the judge's verdict on a planner's output
// (judge/verdict.hpp) as a run. bench_all score uses it for paths produced outside the suite.
RunRecord judge_path(const BenchConfig& c, const Scenario& sc, const Cell& cell, PlanOutput out, double plan_time_s);

// Every run carries the service and reception radii at its altitude; with
// record_path also `flown_path` and the full `scenario` (GUs, start, area) so a
// trajectory can be drawn (Fig. 2(b)) from the JSON alone.
nlohmann::json to_json(const RunRecord& r, bool record_path);

}  // namespace uavvlc
