#pragma once
// The routing part shared by GREEDY-RRT and ACO-RRT (paper Sec. IV): one leg is
// OMPL's RRT (ompl::geometric::RRT) in the 2-D horizontal plane [0, D]^2, from
// where the previous leg ended to the next GU's service disk, taken as a goal region.
//
// Decisions (all visible in the JSON config through the planners' parameters):
//  - the goal disk is the service disk shrunk by `disk_margin_m`, so that the last
//    waypoint, which the replay makes a slot end, lies strictly inside the service
//    disk despite rounding in the slot discretization;
//  - RRT's range (longest tree edge) is range_factor * d_max;
//  - planning stops on an iteration budget (never wall time) or the suite's
//    TerminationCondition (Ctrl-C / safety limit);
//  - OMPL's PathSimplifier (simplifyMax) shortens each leg unless `simplify` is off;
//  - if RRT does not reach the disk within its budget, the leg ends with a straight
//    segment from the closest tree state to the disk (counted as a fallback leg).
//
// Determinism: no result depends on OMPL's process-wide seed sequence. The state
// sampler and the goal region draw from util/rng.hpp's Rng seeded from the leg seed;
// the sampler does the goal biasing itself (RRT's own goal-bias coin is set to 0,
// so its internal RNG is never consulted); nearest neighbours are searched linearly
// (OMPL's default GNAT picks random pivots); the simplifier's RNG gets a local seed
// derived from the leg seed.
#include <cstdint>

#include "geom/geometry.hpp"
#include "env/scenario.hpp"
#include "planners/planner.hpp"

namespace uavvlc::rrt {

// Filled from the planners' declared routing parameters (RouteOptions, order_then_route.cpp's
// leg_options): no default of its own, so that none can differ from the declared one.
struct LegRouterOptions {
  double range_m{};        // RRT range
  double goal_bias{};      // probability that a sample is drawn in the goal disk
  int max_iterations{};    // RRT iterations per leg
  double disk_margin_m{};  // goal disk radius = service radius - margin
  bool simplify{};         // OMPL PathSimplifier::simplifyMax on each leg
};

struct LegResult {
  Path waypoints;          // after `from`, the last one inside the goal disk (empty if already inside)
  bool reached = true;     // RRT reached the goal disk on its own
  bool interrupted = false;
  long iterations = 0;     // RRT iterations used
};

// Silences OMPL's console and sets OMPL's global seed, once per process, before
// this code creates any OMPL object.
void init_ompl_once();

class LegRouter {
 public:
  LegRouter(const Scenario& s, const LegRouterOptions& o);
  double goal_radius_m() const { return goal_radius_; }
  bool in_goal(Vec2 p, Vec2 gu) const { return dist(p, gu) <= goal_radius_; }
  // Thread-safe and free of hidden state: the result depends on the arguments only.
  LegResult route(Vec2 from, Vec2 gu, std::uint64_t leg_seed, const TerminationCondition& stop) const;

 private:
  double area_m_;
  double goal_radius_;
  LegRouterOptions o_;
};

}  // namespace uavvlc::rrt
