#pragma once
// The registered TD3 planners (docs/planners.md): td3, td3-plain, td3-large, td3-paper.
#include <string>
#include <vector>

#include "planners/planner.hpp"
#include "planners/td3/pheromone_env.hpp"

namespace uavvlc {

/// The names of every registered TD3 variant, in one place (td3_planner.cpp's kVariants).
std::vector<std::string> td3_planner_names();

namespace td3 {

/// The pheromone environment a td3 planner's parameters describe: reward options, state and
/// action encoding, step cap.
struct EnvOptions {
  PheromoneReward reward;
  Encoding encoding;
  int step_cap = 300;
};

/// The environment `planner` (a td3 planner, parameters set) trains in and rolls out in: the
/// planner's own mapping, so the Python binding flies exactly the same environment.
/// InputError when `planner` is not a td3 planner.
EnvOptions env_options(const Planner& planner);

}  // namespace td3
}  // namespace uavvlc
