#include "bench/lib/report.hpp"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <map>
#include <sstream>

#include "judge/order_split.hpp"
#include "bench/lib/platform.hpp"
#include "bench/lib/summary_table.hpp"
#include "util/errors.hpp"

namespace uavvlc {

// The mean split per planner (columns) and I (rows), "order% + routing%" over the best
// known, one block per altitude; empty when no row has a split.
static std::string split_table(const nlohmann::json& summary) {
  SummaryTable t;
  t.title = "Excess over the best known flight [%], mean order part + routing part over the best known";
  t.column_width = 15;
  t.takes = [](const nlohmann::json& row) { return row.contains("n_split"); };
  t.cell = [](const nlohmann::json* row) {
    if (!row || row->at("order_excess_mean").is_null()) return std::string("-");
    std::ostringstream e;
    e << std::fixed << std::setprecision(1) << 100 * row->at("order_excess_mean").get<double>() << " + "
      << 100 * row->at("routing_over_best_mean").get<double>();
    return e.str();
  };
  return format_summary_table(summary, t);
}


nlohmann::json derived_json(const Channel& ch) {
  const double h = ch.optimal_altitude();
  nlohmann::json h00 = nullptr;
  if (auto v = ch.h00()) h00 = *v;
  return {{"lambertian_order", ch.lambertian_order()},
          {"concentrator_gain", ch.concentrator_gain()},
          {"sigma_w", ch.sigma_w()},
          {"H_th", ch.H_th()},
          {"lambda", ch.lambda()},
          {"h0", ch.h0()},
          {"h00", h00},
          {"h_opt_m", h},
          {"max_serving_altitude_m", ch.max_serving_altitude()},
          {"service_radius_m", ch.service_radius(h)},
          {"reception_radius_m", ch.reception_radius(h)}};
}

nlohmann::json summarize(const nlohmann::json& runs) {
  struct Acc {
    int n = 0, n_served = 0;
    double mean = 0, m2 = 0, time = 0;  // Welford: equal distances give m2 == 0 exactly
    int n_gap = 0;
    double sum_gap = 0;
    nlohmann::json key;
  };
  std::vector<std::string> order;
  std::map<std::string, Acc> acc;
  for (const auto& r : runs) {
    const nlohmann::json key = {r.at("planner"), r.at("gu_count"), r.at("altitude_m")};
    const std::string k = key.dump();
    if (!acc.count(k)) {
      order.push_back(k);
      acc[k].key = key;
    }
    Acc& a = acc[k];
    ++a.n;
    a.time += r.at("plan_time_s").get<double>();
    if (r.contains("gap") && r.at("gap").is_number()) {
      ++a.n_gap;
      a.sum_gap += r.at("gap").get<double>();
    }
    if (r.at("served_all").get<bool>()) {
      const double d = r.at("distance_m").get<double>();
      ++a.n_served;
      const double delta = d - a.mean;
      a.mean += delta / a.n_served;
      a.m2 += delta * (d - a.mean);
    }
  }
  nlohmann::json out = nlohmann::json::array();
  for (const auto& k : order) {
    const Acc& a = acc[k];
    nlohmann::json mean = nullptr, sd = nullptr;
    if (a.n_served > 0) {
      mean = a.mean;
      sd = a.n_served > 1 ? std::sqrt(std::max(0.0, a.m2 / (a.n_served - 1))) : 0.0;
    }
    out.push_back({{"planner", a.key[0]},
                   {"gu_count", a.key[1]},
                   {"altitude_m", a.key[2]},
                   {"n", a.n},
                   {"n_served_all", a.n_served},
                   {"distance_mean_m", mean},
                   {"distance_std_m", sd},
                   {"served_all_rate", static_cast<double>(a.n_served) / a.n},
                   {"plan_time_mean_s", a.time / a.n},
                   {"gap_mean", a.n_gap > 0 ? nlohmann::json(a.sum_gap / a.n_gap) : nlohmann::json(nullptr)},
                   {"n_gap", a.n_gap}});
  }
  return out;
}

nlohmann::json make_document(const BenchConfig& c, const Channel& ch, const std::vector<double>& altitudes,
                             const nlohmann::json& runs) {
  nlohmann::json config = c;
  config["sweep"]["altitudes_m"] = altitudes;
  config["build"] = build_info_json();
  nlohmann::json split_runs = runs;
  annotate_order_split(split_runs);  // best known over the whole document (shards merged)
  nlohmann::json summary = summarize(split_runs);
  add_split_means(split_runs, summary);
  return {{"schema", kSchema},       {"provenance", provenance_json("bench_all")},
          {"config", config},         {"derived", derived_json(ch)},
          {"runs", split_runs},       {"summary", summary},
          {"gap_by_planner", gap_by_planner(split_runs)}};
}

nlohmann::json gap_by_planner(const nlohmann::json& runs) {
  std::map<std::string, std::pair<int, double>> acc;
  nlohmann::json out = nlohmann::json::object();
  for (const auto& r : runs) {
    const auto p = r.at("planner").get<std::string>();
    auto& a = acc[p];
    if (r.contains("gap") && r.at("gap").is_number()) {
      ++a.first;
      a.second += r.at("gap").get<double>();
    }
  }
  for (const auto& [p, a] : acc)
    out[p] = {{"gap_mean", a.first > 0 ? nlohmann::json(a.second / a.first) : nlohmann::json(nullptr)},
              {"n_gap", a.first}};
  return out;
}

namespace {
// One table entry: "mean +- std (served/total)"; a single served run has no spread to show.
std::string table_entry(const nlohmann::json& s) {
  const int served = s.at("n_served_all").get<int>(), n = s.at("n").get<int>();
  std::ostringstream e;
  if (served == 0) {
    e << "served all in 0/" << n << " runs";
    return e.str();
  }
  e << std::fixed << std::setprecision(1) << s.at("distance_mean_m").get<double>();
  if (served > 1) e << " +- " << s.at("distance_std_m").get<double>();
  e << " (" << served << "/" << n << ")";
  return e.str();
}
}  // namespace

std::string paper_table(const nlohmann::json& summary) {
  SummaryTable t;
  t.title = "Total flight distance [m], mean +- std over runs that served every GU (served/total)";
  t.column_width = 24;
  t.cell = [](const nlohmann::json* row) { return row ? table_entry(*row) : std::string("-"); };
  return format_summary_table(summary, t) + split_table(summary);  // split_table: empty without the order split
}

}  // namespace uavvlc
