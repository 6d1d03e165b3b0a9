#pragma once
// Order-then-optimal-route hybrids: run a base planner, take the order in which its
// own path serves the GUs (the planner replays its own path, as the rrt planners do
// while planning; the bench still scores the result with its own replay), and fly
// the shortest touching path for that order (geom/touching.hpp). The
// result isolates the quality of the base planner's visiting order.
#include <string>
#include <vector>

#include "planners/planner.hpp"

namespace uavvlc::hybrid {

// The order in which `path` serves the GUs, then any GU it leaves unserved, appended
// nearest-neighbour from the last served GU (from the start if none). *appended: how many.
std::vector<int> completed_served_order(const Scenario& s, const Path& path, int* appended);

// A base planner (registered name) followed by the optimal route for its served order.
// Declares the base planner's parameters plus `route_margin`.
class RouteOrderPlanner final : public Planner {
 public:
  explicit RouteOrderPlanner(std::string base);
  PlanOutput solve(const Scenario& s, std::uint64_t seed, const TerminationCondition& stop) override;

 private:
  std::string base_;
  nlohmann::json base_params_;  // the base planner's parameters in force
  double route_margin_ = 1e-6;
};

}  // namespace uavvlc::hybrid
