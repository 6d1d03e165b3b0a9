#include "planners/hybrid/route_order.hpp"

#include <algorithm>
#include <cmath>

#include "env/mission.hpp"
#include "geom/order.hpp"
#include "geom/touching.hpp"
#include "planners/registry.hpp"

namespace uavvlc::hybrid {

std::vector<int> completed_served_order(const Scenario& s, const Path& path, int* appended) {
  std::vector<int> order = path.empty() ? std::vector<int>{} : replay(s, path).served_order;
  std::vector<char> open(s.gus.size(), 1);
  for (int i : order) open[i] = 0;
  const Vec2 at = order.empty() ? s.start : s.gus[order.back()];
  const std::vector<int> rest = geom::nearest_neighbour_order(at, s.gus, std::move(open));
  order.insert(order.end(), rest.begin(), rest.end());
  if (appended) *appended = static_cast<int>(rest.size());
  return order;
}

namespace {

// The shortest touching path visiting the disks of `order` (radius shrunk by the
// relative `margin`, so each waypoint lies strictly inside its disk), waypoints
// clamped to the area, back to the start in closed-tour mode. *length: its length.
Path touching_path(const Scenario& s, const std::vector<int>& order, double margin, double* length) {
  const geom::TouchingResult t = geom::optimise_touching(s.start, s.service_disks(order, 1.0 - margin), s.closed_tour);
  Path path{s.start};
  // Projection onto the convex area never lengthens the path and keeps each point in
  // its disk (every GU lies in the area).
  for (const Vec2& p : t.points) path.push_back({std::clamp(p.x, 0.0, s.area_m), std::clamp(p.y, 0.0, s.area_m)});
  if (s.closed_tour) path.push_back(s.start);
  if (length) *length = path_length(path);
  return path;
}

}  // namespace

RouteOrderPlanner::RouteOrderPlanner(std::string base) : base_(std::move(base)) {
  declare_params_of(*make_planner(base_), base_params_);
  declare_param("route_margin", route_margin_, {0.0, 0.1},
                "relative shrink of each service disk for the touching points (rounding slack)");
}

PlanOutput RouteOrderPlanner::solve(const Scenario& s, std::uint64_t seed, const TerminationCondition& stop) {
  auto base = make_planner(base_);
  base->set_params(base_params_);
  PlanOutput b = base->solve(s, seed, stop);  // same seed: the same order as the base planner's run
  PlanOutput out;
  out.info["base"] = base_;
  out.info["base_status"] = to_string(b.status);
  out.info["base_info"] = std::move(b.info);
  if (b.path.empty() || !(s.service_radius_m > 0)) {
    out.info["reason"] = "base planner returned no path";
    return out;
  }
  int appended = 0;
  const std::vector<int> order = completed_served_order(s, b.path, &appended);
  double len = 0.0;
  out.path = touching_path(s, order, route_margin_, &len);
  out.status = status_from_replay(s, out.path, b.status == PlanStatus::timeout);
  out.info["base_path_length_m"] = path_length(b.path);
  out.info["order"] = order;
  out.info["appended_gus"] = appended;
  out.info["touching_length_m"] = len;
  return out;
}

}  // namespace uavvlc::hybrid
