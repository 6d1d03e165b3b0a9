#include "judge/order_split.hpp"

#include <algorithm>
#include <map>

#include "util/errors.hpp"
#include "geom/touching.hpp"

namespace uavvlc {
namespace {

bool is_num(const nlohmann::json& r, const char* key) { return r.contains(key) && r.at(key).is_number(); }

// The scenario a run flew over, as the document identifies it.
std::string scenario_key(const nlohmann::json& r) {
  return nlohmann::json({r.at("gu_count"), r.at("altitude_m").get<double>(), r.at("seed")}).dump();
}

}  // namespace

double order_optimum(const Scenario& sc, const std::vector<int>& served_order) {
  std::vector<char> seen(sc.gus.size(), 0);
  for (int i : served_order) {
    if (i < 0 || i >= sc.gu_count())
      throw InputError("served_order: GU index " + std::to_string(i) + " is out of range [0, " +
                       std::to_string(sc.gu_count() - 1) + "]");
    if (seen[i]) throw InputError("served_order: GU index " + std::to_string(i) + " is repeated");
    seen[i] = 1;
  }
  // Full radius: the judge's Eq. (3).
  return geom::optimise_touching(sc.start, sc.service_disks(served_order), sc.closed_tour).length;
}

nlohmann::json routing_excess_json(const nlohmann::json& distance_m, const nlohmann::json& order_optimum_m) {
  if (!distance_m.is_number() || !order_optimum_m.is_number() || !(order_optimum_m.get<double>() > 0))
    return nullptr;
  return distance_m.get<double>() / order_optimum_m.get<double>() - 1.0;
}

void annotate_order_split(nlohmann::json& runs) {
  std::map<std::string, double> best;
  for (const auto& r : runs) {
    if (!is_num(r, "order_optimum_m") || !is_num(r, "distance_m")) continue;
    const double v = std::min(r.at("distance_m").get<double>(), r.at("order_optimum_m").get<double>());
    const auto [it, fresh] = best.emplace(scenario_key(r), v);
    if (!fresh) it->second = std::min(it->second, v);
  }
  for (auto& r : runs) {
    if (!r.contains("order_optimum_m")) continue;  // written with order_split off
    r["best_known_m"] = nullptr;
    r["order_excess"] = nullptr;
    if (!is_num(r, "order_optimum_m")) continue;
    const double b = best.at(scenario_key(r));
    r["best_known_m"] = b;
    if (b > 0) r["order_excess"] = r.at("order_optimum_m").get<double>() / b - 1.0;
  }
}

void add_split_means(const nlohmann::json& runs, nlohmann::json& summary) {
  struct Acc {
    int n = 0;
    double order = 0, routing = 0, over_best = 0;
  };
  std::map<std::string, Acc> acc;
  bool any = false;
  for (const auto& r : runs) {
    any = any || r.contains("order_optimum_m");
    if (!is_num(r, "order_excess") || !is_num(r, "routing_excess")) continue;
    Acc& a = acc[nlohmann::json({r.at("planner"), r.at("gu_count"), r.at("altitude_m")}).dump()];
    const double d = r.at("distance_m").get<double>(), o = r.at("order_optimum_m").get<double>();
    ++a.n;
    a.order += r.at("order_excess").get<double>();
    a.routing += r.at("routing_excess").get<double>();
    a.over_best += (d - o) / r.at("best_known_m").get<double>();
  }
  if (!any) return;  // order_split off: the summary keeps its old shape
  for (auto& s : summary) {
    const auto it = acc.find(nlohmann::json({s.at("planner"), s.at("gu_count"), s.at("altitude_m")}).dump());
    const Acc a = it == acc.end() ? Acc{} : it->second;
    auto mean = [&](double sum) { return a.n > 0 ? nlohmann::json(sum / a.n) : nlohmann::json(nullptr); };
    s["order_excess_mean"] = mean(a.order);
    s["routing_excess_mean"] = mean(a.routing);
    s["routing_over_best_mean"] = mean(a.over_best);
    s["n_split"] = a.n;
  }
}

}  // namespace uavvlc
