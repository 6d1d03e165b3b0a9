#include "bench/lib/instance_run.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "bench/lib/config.hpp"
#include "judge/order_split.hpp"
#include "bench/lib/report.hpp"
#include "bench/lib/sweep.hpp"
#include "bench/lib/platform.hpp"
#include "bench/lib/cetsp_instance.hpp"
#include "util/errors.hpp"
#include "util/text.hpp"
#include "planners/planner.hpp"

namespace uavvlc {

namespace {

// The table's header and one line per run.
void table_header(std::ostream& o, bool with_best) {
  o << std::setw(12) << "planner" << " | " << std::setw(5) << "seed" << " | " << std::setw(12) << "length" << " | "
    << std::setw(12) << "lower bound" << " | " << std::setw(9) << "gap" << " | "
    << (with_best ? "   excess | " : "") << "served\n";
}

std::string percent(const nlohmann::json& v) {
  return v.is_number() ? std::to_string(v.get<double>() * 100).substr(0, 7) + "%" : "-";
}

// The instance-mode budget of cetsp, unless the config chose one.
BenchConfig with_instance_budget(BenchConfig cfg) {
  const auto& ps = cfg.sweep.planners;
  if (std::find(ps.begin(), ps.end(), "cetsp") == ps.end()) return cfg;
  auto& c = cfg.planners["cetsp"];
  if (!c.is_object()) c = nlohmann::json::object();
  if (!c.contains("budget")) c["budget"] = kInstanceCetspBudget;
  return cfg;
}

}  // namespace

std::vector<std::optional<double>> parse_best_known(const std::string& text, std::size_t files) {
  std::vector<std::optional<double>> known(files);
  if (text.empty()) return known;
  const std::vector<std::string> parts = split_list(text, ',');
  if (parts.size() != files)
    throw InputError("--best-known " + text + ": " + std::to_string(parts.size()) + " values for " +
                     std::to_string(files) + " --instance files: give one length per file, in the same order");
  for (std::size_t i = 0; i < files; ++i) {
    const auto v = parse_finite(parts[i]);
    if (!v || !(*v > 0))
      throw InputError("--best-known: value " + std::to_string(i + 1) + " = \"" + parts[i] +
                       "\" is out of range: must be a finite length > 0");
    known[i] = *v;
  }
  return known;
}

std::vector<std::string> instance_out_paths(const std::string& out, const std::vector<std::string>& files) {
  if (files.size() <= 1) return {out};
  const std::filesystem::path o(out);
  std::vector<std::string> paths;
  for (const auto& f : files) {
    std::filesystem::path p = o;
    p.replace_filename(o.stem().string() + "." + std::filesystem::path(f).stem().string() + o.extension().string());
    if (std::find(paths.begin(), paths.end(), p.string()) != paths.end())
      throw InputError("--instance " + f + ": a second file named " + std::filesystem::path(f).stem().string() +
                       ": the outputs OUT.<file stem>.json would collide");
    check_writable(p.string());
    paths.push_back(p.string());
  }
  return paths;
}

nlohmann::json run_instance(const BenchConfig& user_cfg, const std::string& file, std::string* table, bool quiet,
                            std::optional<double> best_known) {
  const BenchConfig cfg = with_instance_budget(user_cfg);
  CetspInstance inst = load_cetsp_instance(file, cfg.env.d_max_m);
  inst.scenario.closed_tour = cfg.closed_tour;
  const Scenario& sc = inst.scenario;
  check_planner_resources(cfg, sc.gu_count());  // before any planner runs on this instance
  nlohmann::json runs = nlohmann::json::array();
  std::ostringstream o;
  o << "Instance " << file << ": " << sc.gu_count() << " disks of radius " << sc.service_radius_m
    << (sc.closed_tour ? ", closed tour" : ", open path") << "\n";
  if (best_known) o << "best-known " << (sc.closed_tour ? "closed tour" : "path") << ": " << *best_known << "\n";
  table_header(o, best_known.has_value());
  auto& interrupted = TerminationCondition::interrupt_flag();
  for (const auto& p : cfg.sweep.planners)
    for (int seed = 1; seed <= cfg.sweep.seeds && !interrupted.load(); ++seed) {
      const Cell cell{p, sc.gu_count(), sc.altitude_m, seed};
      const RunRecord r = run_scenario(cfg, sc, cell);
      if (interrupted.load()) break;  // cut short by Ctrl-C: not a result
      if (!quiet)
        std::cerr << "[instance] " << p << " seed=" << seed << ": " << r.replay.distance_m << " m, served "
                  << r.replay.served_count << "/" << sc.gu_count() << ", " << r.plan_time_s << " s\n";
      nlohmann::json j = to_json(r, cfg.record_paths);
      if (best_known)
        j["best_known_excess"] = r.replay.complete ? nlohmann::json(r.replay.distance_m / *best_known - 1.0) : nullptr;
      const nlohmann::json gap = j.at("gap");
      o << std::setw(12) << p << " | " << std::setw(5) << seed << " | " << std::setw(12) << std::fixed
        << std::setprecision(4) << r.replay.distance_m << " | " << std::setw(12) << r.lower_bound_m.value_or(0.0) << " | "
        << std::setw(9) << percent(gap) << " | ";
      if (best_known) o << std::setw(9) << percent(j.at("best_known_excess")) << " | ";
      o << r.replay.served_count << "/" << sc.gu_count() << (r.replay.complete ? "" : " (incomplete)")
        << "\n";
      runs.push_back(std::move(j));
    }
  if (table) *table = o.str();
  nlohmann::json config = cfg;
  config["instance"] = file;
  config["build"] = build_info_json();
  annotate_order_split(runs);
  nlohmann::json summary = summarize(runs);
  add_split_means(runs, summary);
  return {{"schema", kSchema},
          {"provenance", provenance_json("bench_all --instance")},
          {"config", config},
          {"instance",
           {{"file", file},
            {"disks", sc.gu_count()},
            {"radius", sc.service_radius_m},
            {"z", inst.z},
            {"offset", inst.offset},
            {"area_m", sc.area_m},
            {"depot", sc.start + inst.offset},
            {"closed_tour", sc.closed_tour},
            {"K_up", sc.K_up},
            {"best_known_m", best_known ? nlohmann::json(*best_known) : nlohmann::json(nullptr)}}},
          {"runs", runs},
          {"complete", runs.size() == cfg.sweep.planners.size() * static_cast<std::size_t>(cfg.sweep.seeds)},
          {"summary", summary},
          {"gap_by_planner", gap_by_planner(runs)}};
}

}  // namespace uavvlc
