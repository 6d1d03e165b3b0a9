#pragma once
// Why a planner flies long: the split of its excess over the best known flight into
// a visiting-order part and a routing part, computed from the judge's replay only.
//
// For a run that completed its mission with served order pi (the order of the
// replay's service events):
//   order_optimum_m  = the shortest path from the start that serves the GUs in the
//                      order pi (touching points optimised by geom/touching.hpp,
//                      full service radius, the scenario's open / closed rule);
//   routing_excess   = distance_m / order_optimum_m - 1   (the path for that order),
//   order_excess     = order_optimum_m / best_known_m - 1  (the order itself),
// where best_known_m is the shortest of every distance_m and order_optimum_m of the
// document's runs on the same scenario (gu_count, altitude_m, seed). So
// distance / best_known = (1 + order_excess) (1 + routing_excess), both parts >= 0.
// best_known_m depends on the whole document: it is computed where the document is
// assembled (annotate_order_split), never inside a shard.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "env/scenario.hpp"

namespace uavvlc {

// The shortest path serving the GUs of `served_order` (GU indices, each once) in that
// order; GUs not in the list are ignored. InputError if an index is out of range or repeated.
double order_optimum(const Scenario& sc, const std::vector<int>& served_order);

// distance / order_optimum - 1, or null when either is missing or the optimum is 0.
nlohmann::json routing_excess_json(const nlohmann::json& distance_m, const nlohmann::json& order_optimum_m);

// Sets best_known_m and order_excess of every run (null where the run has no
// order_optimum_m); overwrites whatever a shard or a resumed document wrote.
void annotate_order_split(nlohmann::json& runs);

// Adds order_excess_mean, routing_excess_mean, routing_over_best_mean and n_split to
// each summary row (planner x gu_count x altitude) from the annotated runs.
// routing_over_best = (distance - order_optimum) / best_known, so that
// order_excess + routing_over_best = distance / best_known - 1 (the stacked bars).
void add_split_means(const nlohmann::json& runs, nlohmann::json& summary);

}  // namespace uavvlc
