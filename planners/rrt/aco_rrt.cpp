// ACO-RRT (paper Sec. IV): the visiting order comes from an Ant Colony System
// (aco.hpp) over the open path from the start position through every GU; the GUs
// are then reached in that order by RRT legs (leg_router.hpp), skipping those the
// path has served on the way already.
//
// Edge cost ("edge_cost"):
//  - "center" (default): centre-to-centre distance |w_i - w_j| (and |w_0 - w_j| from the
//    start), the classical TSP over the GU positions;
//  - "reduced": max(0, |w_i - w_j| - r), r the service radius: the leg only has to
//    reach the disk's edge.
#include <algorithm>
#include <string>
#include <utility>

#include "util/rng.hpp"
#include "planners/rrt/aco.hpp"
#include "planners/rrt/order_then_route.hpp"
#include "planners/allocators.hpp"

namespace uavvlc {
namespace {

enum class EdgeCost { center, reduced };

/// ACO-RRT: the visiting order from an Ant Colony System, then RRT legs (paper Sec. IV).
/// Registered twice: aco-rrt (smoothed legs) and aco-rrt-raw (raw OMPL RRT legs, simplify off).
class AcoRrt final : public rrt::OrderThenRoutePlanner {
 public:
  explicit AcoRrt(bool simplify) : OrderThenRoutePlanner(simplify) {
    declare_param("iterations", acs_.iterations, {0, 1000000}, "ACS iterations (each: every ant builds one path)");
    declare_param("ants", acs_.ants, {1, 10000}, "ACS colony size m");
    declare_param("alpha", acs_.alpha, {0.0, 10.0}, "ACS pheromone exponent");
    declare_param("beta", acs_.beta, {0.0, 20.0}, "ACS heuristic exponent (eta = 1 / edge cost)");
    declare_param("rho", acs_.rho, {0.0, 1.0}, "ACS global evaporation");
    declare_param("xi", acs_.xi, {0.0, 1.0}, "ACS local evaporation");
    declare_param("q0", acs_.q0, {0.0, 1.0}, "ACS exploitation probability");
    declare_param("edge_cost", edge_cost_, {{"center", EdgeCost::center}, {"reduced", EdgeCost::reduced}},
                  "center: |w_i - w_j|; reduced: max(0, |w_i - w_j| - service radius)");
  }

 protected:
  rrt::VisitPolicy make_policy(const Scenario& s, std::uint64_t seed, nlohmann::json& info) const override {
    const int I = s.gu_count();
    const bool reduced = edge_cost_ == EdgeCost::reduced;
    std::vector<Vec2> nodes{s.start};
    nodes.insert(nodes.end(), s.gus.begin(), s.gus.end());
    aco::CostMatrix cost(I + 1, std::vector<double>(I + 1, 0.0));
    for (int i = 0; i <= I; ++i)
      for (int j = 0; j <= I; ++j) {
        const double d = dist(nodes[i], nodes[j]);
        cost[i][j] = i == j ? 0.0 : reduced ? std::max(0.0, d - s.service_radius_m) : d;
      }
    const aco::AcsResult r = aco::solve_acs(cost, acs_, mix_seed(seed, 0xAC5ULL));
    info["order_length_m"] = r.length;
    info["nn_order_length_m"] = r.nn_length;
    info["acs_best_iteration"] = r.best_iteration;
    // order[k] - 1 is the k-th GU; the policy takes the first one still open.
    std::vector<int> gu_order;
    for (std::size_t k = 1; k < r.order.size(); ++k) gu_order.push_back(r.order[k] - 1);
    return [gu_order](Vec2, const std::vector<char>& open) {
      for (int g : gu_order)
        if (open[g]) return g;
      return -1;
    };
  }

 private:
  aco::AcsParams acs_;  // its defaults are the parameters' defaults
  EdgeCost edge_cost_ = EdgeCost::center;
};

}  // namespace
}  // namespace uavvlc

UAVVLC_PLANNER_ALLOCATOR(aco_rrt) { return std::make_unique<uavvlc::AcoRrt>(true); }
UAVVLC_PLANNER_ALLOCATOR(aco_rrt_raw) { return std::make_unique<uavvlc::AcoRrt>(false); }
