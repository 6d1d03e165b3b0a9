#include "planners/rrt/order_then_route.hpp"

#include "env/mission.hpp"
#include "util/rng.hpp"

namespace uavvlc::rrt {

OrderThenRoutePlanner::OrderThenRoutePlanner(bool simplify) {
  route_.simplify = simplify;
  declare_param("rrt_max_iterations", route_.rrt_max_iterations, {1, 10000000},
                "RRT iterations per leg (the budget; never wall time)");
  declare_param("range_factor", route_.range_factor, {0.01, 100.0},
                "RRT range (longest tree edge) = range_factor * d_max");
  declare_param("goal_bias", route_.goal_bias, {0.0, 1.0}, "probability that an RRT sample is drawn in the goal disk");
  declare_param("disk_margin_m", route_.disk_margin_m, {0.0, 1.0},
                "goal disk = service disk shrunk by this many metres (the last waypoint of a leg lies inside it)", "m");
  declare_param("simplify", route_.simplify, "shorten each leg with OMPL's PathSimplifier::simplifyMax (the paper does not say; the -raw variants: off)");
}

namespace {

LegRouterOptions leg_options(const RouteOptions& route, const Scenario& sc) {
  LegRouterOptions o;
  o.range_m = route.range_factor * sc.d_max_m;
  o.goal_bias = route.goal_bias;
  o.max_iterations = route.rrt_max_iterations;
  o.disk_margin_m = route.disk_margin_m;
  o.simplify = route.simplify;
  return o;
}

// The legs flown so far: leg k targets GU targets[k] and ends at waypoint leg_ends[k].
struct Legs {
  int count = 0, fallback = 0, given_up = 0;
  long iterations = 0;
  bool interrupted = false;
  std::vector<int> targets, leg_ends;
};

// One RRT leg after another to the GU the policy picks, until the replay serves every GU.
Legs fly_legs(const Scenario& sc, std::uint64_t seed, const LegRouter& router, const VisitPolicy& next_target,
              const TerminationCondition& stop, Path& path) {
  const int I = sc.gu_count();
  std::vector<char> open(I, 1);  // not served (per the replay) and not given up
  int open_count = I;
  auto refresh = [&] {
    const ReplayResult r = replay(sc, path);
    for (int i = 0; i < I; ++i)
      if (open[i] && r.served_slot[i] >= 0) open[i] = 0, --open_count;
  };
  refresh();  // slot 0 may serve GUs at the start already
  Legs legs;
  while (open_count > 0) {
    if (stop()) {
      legs.interrupted = true;
      break;
    }
    const int t = next_target(path.back(), open);
    const LegResult leg =
        router.route(path.back(), sc.gus[t], mix_seed(seed, static_cast<std::uint64_t>(legs.count), 0x1E6), stop);
    path.insert(path.end(), leg.waypoints.begin(), leg.waypoints.end());
    legs.iterations += leg.iterations;
    legs.fallback += leg.reached ? 0 : 1;
    legs.interrupted = legs.interrupted || leg.interrupted;
    legs.targets.push_back(t);
    legs.leg_ends.push_back(static_cast<int>(path.size()) - 1);
    ++legs.count;
    refresh();
    if (open[t]) {  // should not happen: the leg ends inside t's service disk
      open[t] = 0;
      --open_count;
      ++legs.given_up;
    }
  }
  return legs;
}

}  // namespace

PlanOutput OrderThenRoutePlanner::solve(const Scenario& sc, std::uint64_t seed, const TerminationCondition& stop) {
  PlanOutput out;
  const LegRouterOptions o = leg_options(route_, sc);
  if (!(sc.service_radius_m > o.disk_margin_m)) {
    out.info["reason"] = "service radius not above disk_margin_m: empty goal disk";
    return out;
  }
  const LegRouter router(sc, o);
  const VisitPolicy next_target = make_policy(sc, seed, out.info);
  out.path = {sc.start};
  const Legs legs = fly_legs(sc, seed, router, next_target, stop, out.path);
  out.status = status_from_replay(sc, out.path, legs.interrupted);
  out.info["legs"] = legs.count;
  out.info["targets"] = legs.targets;
  out.info["leg_ends"] = legs.leg_ends;
  out.info["rrt_iterations"] = legs.iterations;
  out.info["fallback_legs"] = legs.fallback;
  out.info["unserved_targets"] = legs.given_up;
  out.info["goal_radius_m"] = router.goal_radius_m();
  out.info["rrt_range_m"] = o.range_m;
  return out;
}

}  // namespace uavvlc::rrt
