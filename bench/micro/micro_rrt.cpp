// Google Benchmark: planning time of GREEDY-RRT and ACO-RRT per scenario at I = 30
// (paper-calibrated, h = h*), and of the ACS order alone. Target: ACO-RRT with
// default iterations under 100 ms per scenario on the project's 2-core machine.
// Each iteration plans a different scenario (seeds cycle over 16 layouts).
#include <benchmark/benchmark.h>

#include "env/channel.hpp"
#include "planners/registry.hpp"
#include "planners/rrt/aco.hpp"

using namespace uavvlc;

namespace {

std::vector<Scenario> layouts(int I) {
  const Channel ch(preset("paper-calibrated"));
  std::vector<Scenario> out;
  for (std::uint64_t seed = 1; seed <= 16; ++seed) out.push_back(make_scenario(ch, I, ch.optimal_altitude(), seed));
  return out;
}

void plan_bench(benchmark::State& st, const char* name) {
  const auto scenarios = layouts(static_cast<int>(st.range(0)));
  auto planner = make_planner(name);
  const TerminationCondition stop;
  std::size_t k = 0;
  for (auto _ : st) {
    const auto out = planner->solve(scenarios[k % scenarios.size()], k, stop);
    benchmark::DoNotOptimize(out.path.data());
    ++k;
  }
}

}  // namespace

static void BM_GreedyRrtPlan(benchmark::State& st) { plan_bench(st, "greedy-rrt"); }
BENCHMARK(BM_GreedyRrtPlan)->Arg(10)->Arg(30)->Unit(benchmark::kMillisecond);

static void BM_AcoRrtPlan(benchmark::State& st) { plan_bench(st, "aco-rrt"); }
BENCHMARK(BM_AcoRrtPlan)->Arg(10)->Arg(30)->Unit(benchmark::kMillisecond);

static void BM_AcsOrder(benchmark::State& st) {
  const auto scenarios = layouts(static_cast<int>(st.range(0)));
  std::vector<aco::CostMatrix> costs;
  for (const auto& s : scenarios) {
    std::vector<Vec2> nodes{s.start};
    nodes.insert(nodes.end(), s.gus.begin(), s.gus.end());
    aco::CostMatrix c(nodes.size(), std::vector<double>(nodes.size()));
    for (std::size_t i = 0; i < nodes.size(); ++i)
      for (std::size_t j = 0; j < nodes.size(); ++j) c[i][j] = dist(nodes[i], nodes[j]);
    costs.push_back(std::move(c));
  }
  std::size_t k = 0;
  for (auto _ : st) {
    const auto r = aco::solve_acs(costs[k % costs.size()], aco::AcsParams{}, k);
    benchmark::DoNotOptimize(r.length);
    ++k;
  }
}
BENCHMARK(BM_AcsOrder)->Arg(30)->Unit(benchmark::kMillisecond);
