// Google Benchmark: the cetsp planner and the certified lower bound on the
// paper-calibrated scenarios (h = 13 m, r = 13 m). Targets: both under 1 s at I = 30.
#include <benchmark/benchmark.h>

#include "env/channel.hpp"
#include "env/scenario.hpp"
#include "judge/lower_bound.hpp"
#include "geom/touching.hpp"
#include "planners/registry.hpp"

using namespace uavvlc;

static Scenario scenario(int I, std::uint64_t seed) {
  const Channel ch(preset("paper-calibrated"));
  return make_scenario(ch, I, ch.optimal_altitude(), seed);
}

static void BM_CetspPlanner(benchmark::State& st) {
  const Scenario s = scenario(static_cast<int>(st.range(0)), 1);
  auto p = make_planner("cetsp");
  for (auto _ : st) {
    auto out = p->solve(s, 7, TerminationCondition());
    benchmark::DoNotOptimize(out.path.data());
  }
}
BENCHMARK(BM_CetspPlanner)->Arg(10)->Arg(20)->Arg(30)->Unit(benchmark::kMillisecond);

static void BM_CetspLowerBound(benchmark::State& st) {
  const Scenario s = scenario(static_cast<int>(st.range(0)), 1);
  for (auto _ : st) {
    auto lb = judge::cetsp_lower_bound(s);
    benchmark::DoNotOptimize(lb.value);
  }
}
BENCHMARK(BM_CetspLowerBound)->Arg(10)->Arg(20)->Arg(30)->Unit(benchmark::kMillisecond);

static void BM_TouchingPoints(benchmark::State& st) {
  const Scenario s = scenario(static_cast<int>(st.range(0)), 2);
  const std::vector<geom::Disk> d = s.service_disks();
  for (auto _ : st) {
    auto t = geom::optimise_touching(s.start, d, false);
    benchmark::DoNotOptimize(t.length);
  }
}
BENCHMARK(BM_TouchingPoints)->Arg(30)->Unit(benchmark::kMicrosecond);
