// GREEDY-RRT (paper Sec. IV): the next target is always the nearest unserved GU
// (centre distance from the UAV's current position, ties to the lower index),
// reached by an RRT leg (leg_router.hpp).
#include <string>
#include <utility>

#include "geom/order.hpp"
#include "planners/rrt/order_then_route.hpp"
#include "planners/allocators.hpp"

namespace uavvlc {
namespace {

/// GREEDY-RRT: always the nearest unserved GU next, reached by an RRT leg (paper Sec. IV).
/// Registered twice: greedy-rrt (smoothed legs) and greedy-rrt-raw (raw OMPL RRT legs).
class GreedyRrt final : public rrt::OrderThenRoutePlanner {
 public:
  explicit GreedyRrt(bool simplify) : OrderThenRoutePlanner(simplify) {}

 protected:
  rrt::VisitPolicy make_policy(const Scenario& s, std::uint64_t, nlohmann::json& info) const override {
    info["order"] = "nearest unserved GU from the current position";
    return [&s](Vec2 at, const std::vector<char>& open) { return geom::nearest_open(at, s.gus, open); };
  }

};

}  // namespace
}  // namespace uavvlc

UAVVLC_PLANNER_ALLOCATOR(greedy_rrt) { return std::make_unique<uavvlc::GreedyRrt>(true); }
UAVVLC_PLANNER_ALLOCATOR(greedy_rrt_raw) { return std::make_unique<uavvlc::GreedyRrt>(false); }
