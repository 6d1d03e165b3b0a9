// Google Benchmark: the environment's hot paths. Target: one mission step at
// I = 30 in under 200 ns on the project's 2-core machine.
#include <benchmark/benchmark.h>

#include <cmath>

#include "env/channel.hpp"
#include "env/mission.hpp"
#include "util/rng.hpp"

using namespace uavvlc;

static void BM_ChannelGain(benchmark::State& st) {
  const Channel ch(preset("paper-calibrated"));
  Rng rng(1);
  double x = rng.uniform(0, 20), acc = 0;
  for (auto _ : st) {
    acc += ch.gain({x, 1.0, 13.0}, {0.0, 0.0, 0.0});
    x = x > 20 ? 0.0 : x + 0.01;
  }
  benchmark::DoNotOptimize(acc);
}
BENCHMARK(BM_ChannelGain);

static void BM_MissionStep(benchmark::State& st) {
  const Channel ch(preset("paper-calibrated"));
  const Scenario s = make_scenario(ch, static_cast<int>(st.range(0)), ch.optimal_altitude(), 1);
  Mission m(s);
  Rng rng(2);
  double heading = 0;
  for (auto _ : st) {
    heading += 0.3;
    const auto o = m.step(heading, 1.0);
    if (o.complete) m.reset();
    benchmark::DoNotOptimize(o);
  }
}
BENCHMARK(BM_MissionStep)->Arg(10)->Arg(30);
