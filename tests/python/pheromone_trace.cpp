// pheromone_trace: the C++ side of the Python binding's bit-identity test. Flies a td3
// planner's PheromoneEnv (td3::env_options, planners/td3/td3_planner.hpp) over the scenario bench_all builds
// for (seed, I, h*) and prints every observation and reward as exact hexadecimal floats.
//   pheromone_trace PLANNER GU_COUNT SEED OVERRIDES_JSON START_X START_Y < actions
// Actions are lines "a0 a1" (any strtof format); START_X = nan keeps the scenario's start.
// Output: "reset" line with the observation, then per step "step REWARD TERMINAL TRUNCATED OBS...".
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "env/channel.hpp"
#include "env/params.hpp"
#include "env/scenario.hpp"
#include "planners/registry.hpp"
#include "planners/td3/td3_planner.hpp"

using namespace uavvlc;

namespace {
void print(const char* tag, const td3::VecF& s) {
  std::printf("%s", tag);
  for (int i = 0; i < s.size(); ++i) std::printf(" %a", static_cast<double>(s(i)));
  std::printf("\n");
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 7) {
    std::fprintf(stderr, "usage: pheromone_trace PLANNER GU_COUNT SEED OVERRIDES_JSON START_X START_Y < actions\n");
    return 2;
  }
  auto planner = make_planner(argv[1]);
  planner->set_params(nlohmann::json::parse(argv[4]));
  const td3::EnvOptions o = td3::env_options(*planner);
  const Channel ch(preset("paper-calibrated"));
  const Scenario sc = make_scenario(ch, std::atoi(argv[2]), ch.optimal_altitude(), std::strtoull(argv[3], nullptr, 10));
  td3::PheromoneEnv env(sc, o.reward, o.step_cap, o.encoding);
  td3::VecF s, s2, a(2);
  const double sx = std::strtod(argv[5], nullptr), sy = std::strtod(argv[6], nullptr);
  if (std::isnan(sx)) env.reset(s);
  else env.reset(s, {sx, sy});
  print("reset", s);
  std::string line;
  float a0 = 0, a1 = 0;
  while (std::cin >> a0 >> a1) {
    a << a0, a1;
    const td3::EnvStep st = env.step(a, s2);
    std::printf("step %a %d %d", static_cast<double>(st.reward), st.terminal ? 1 : 0, st.truncated ? 1 : 0);
    print("", s2);
    s.swap(s2);
    if (st.terminal || st.truncated) break;
  }
  return 0;
}
