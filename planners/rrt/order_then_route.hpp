#pragma once
// The order-then-route planners of the paper's Sec. IV (GREEDY-RRT, ACO-RRT): a
// visiting policy picks the next GU, the shared LegRouter flies an RRT leg into its
// service disk, and the environment's replay of the path so far tells which GUs are
// served already (also those served on the way to another target): those are never
// targeted again. That replay is only the planner's belief while planning; the
// bench scores the final path with its own replay.
#include <functional>
#include <vector>

#include "planners/planner.hpp"
#include "planners/rrt/leg_router.hpp"

namespace uavvlc::rrt {

// Next GU to visit from position `at`, among those with open[i] true (at least one).
using VisitPolicy = std::function<int(Vec2 at, const std::vector<char>& open)>;

// The routing parameters, shared by every order-then-route planner: their defaults, which
// OrderThenRoutePlanner's constructor declares (LegRouterOptions is filled from them).
struct RouteOptions {
  int rrt_max_iterations = 5000;
  double range_factor = 1.0, goal_bias = 0.05, disk_margin_m = 0.01;
  bool simplify = true;
};

/// An order-then-route planner: a visiting policy (make_policy) and RRT legs to each GU.
class OrderThenRoutePlanner : public Planner {
 public:
  // Declares the routing parameters; `simplify` is the default of the `simplify` parameter
  // (the "-raw" variants fly raw OMPL RRT legs).
  explicit OrderThenRoutePlanner(bool simplify = true);
  PlanOutput solve(const Scenario& s, std::uint64_t seed, const TerminationCondition& stop) override;

 protected:
  // Builds the policy for one solve (e.g. runs ACS); may add to `info`.
  virtual VisitPolicy make_policy(const Scenario& s, std::uint64_t seed, nlohmann::json& info) const = 0;

 private:
  RouteOptions route_;
};

}  // namespace uavvlc::rrt
