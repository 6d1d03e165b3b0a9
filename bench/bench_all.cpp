// bench_all: sweeps planners x GU counts x altitudes x seeds, replays every path
// in the mission simulator, writes one JSON file and prints the paper-style table.
// Exit codes: 0 success, 2 bad input or infeasible physics, 1 internal failure.
#include <csignal>
#include <fstream>
#include <iostream>
#include <regex>

#include <CLI/CLI.hpp>

#include "bench/lib/config.hpp"
#include "bench/lib/instance_run.hpp"
#include "bench/lib/report.hpp"
#include "bench/lib/sweep.hpp"
#include "env/errors.hpp"
#include "planners/registry.hpp"

using namespace uavvlc;

namespace {

nlohmann::json read_json_file(const std::string& path, const std::string& flag) {
  std::ifstream f(path);
  if (!f) throw InputError(flag + " " + path + ": cannot be read");
  try {
    return nlohmann::json::parse(f);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(flag + " " + path + ": malformed JSON: " + e.what());
  }
}

// --set KEY=VALUE, e.g. env.C_th_bps_hz=10 or planners.scan.margin=0.01.
nlohmann::json set_patch(const std::string& kv) {
  const auto eq = kv.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError("--set " + kv + ": must be KEY=VALUE");
  const std::string key = kv.substr(0, eq), text = kv.substr(eq + 1);
  nlohmann::json value;
  try {
    value = nlohmann::json::parse(text);
  } catch (...) {
    value = text;  // a bare word is a string
  }
  nlohmann::json patch;
  try {
    patch[nlohmann::json::json_pointer("/" + std::regex_replace(key, std::regex("\\."), "/"))] = value;
  } catch (const std::exception&) {
    throw InputError("--set " + kv + ": bad key");
  }
  return patch;
}

// --instance: one imported CETSP instance instead of the sweep (bench/lib/instance_run.hpp).
int run_instance_file(const BenchConfig& cfg, const std::string& instance, const std::string& out, bool quiet) {
  std::string table;
  const auto doc = run_instance(cfg, instance, &table, quiet);
  write_file_atomic(out, doc.dump(1) + "\n");
  std::cout << table;
  if (!quiet) std::cerr << "bench_all: wrote " << out << "\n";
  return 0;
}

int run(int argc, char** argv) {
  CLI::App app{"bench_all: UAV-VLC trajectory planner benchmark (schema uavvlc.bench/1)"};
  std::string profile = "quick", preset_name, config_file, planners, gu_counts, altitudes, out = "bench.json";
  int seeds = 0;
  bool record_paths = false, quiet = false, list = false, closed_tour = false;
  std::string instance;
  std::vector<std::string> sets;
  app.add_option("--profile", profile, "sweep and budgets: quick (default, minutes) or paper (hours)");
  app.add_option("--preset", preset_name, "paper-calibrated (default) or paper-literal");
  app.add_option("--config", config_file, "JSON config (the `config` of an earlier output reproduces it)");
  app.add_option("--planners", planners, "comma-separated planner names");
  app.add_option("--gu-counts", gu_counts, "comma-separated GU counts (default 10,15,20,25,30)");
  app.add_option("--altitudes", altitudes, "opt | LIST | START:STOP:STEP (default opt)");
  app.add_option("--seeds", seeds, "seeds 1..N");
  app.add_option("--out", out, "output JSON file (written atomically)");
  app.add_option("--set", sets, "override KEY=VALUE, e.g. env.C_th_bps_hz=10, planners.scan.margin=0.01");
  app.add_flag("--record-paths", record_paths, "add each run's replayed path to the JSON");
  app.add_flag("--quiet", quiet, "no progress on stderr");
  app.add_option("--instance", instance,
                 "run the planners on one CETSP instance file (rows `x y z radius demand`, `//Depot is X, Y, Z`)");
  app.add_flag("--closed-tour", closed_tour, "the mission also returns to the start (closed CETSP tour)");
  app.add_flag("--list-planners", list, "print the registered planners and their parameters, then exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  if (list) {
    for (const auto& n : planner_names()) {
      auto p = make_planner(n);
      std::cout << n << "\n";
      for (const auto& s : p->declared_params())
        std::cout << "  " << s.name << " = " << s.default_value.dump() << "  " << s.help << "\n";
    }
    return 0;
  }

  // Precedence: profile < --config file < command-line flags.
  BenchConfig cfg;
  if (!config_file.empty()) {
    const auto file = read_json_file(config_file, "--config");
    if (file.contains("profile") && file["profile"].is_string() && app.count("--profile") == 0)
      profile = file["profile"].get<std::string>();
  }
  cfg.profile = profile;
  merge_config(cfg, profile_json(profile));
  if (!config_file.empty()) merge_config(cfg, read_json_file(config_file, "--config"));
  cfg.profile = profile;
  if (!preset_name.empty()) merge_config(cfg, {{"preset", preset_name}});
  if (!planners.empty()) cfg.sweep.planners = parse_name_list(planners);
  if (!gu_counts.empty()) cfg.sweep.gu_counts = parse_int_list(gu_counts, "--gu-counts");
  if (!altitudes.empty()) cfg.sweep.altitudes = parse_altitudes(altitudes);
  if (app.count("--seeds")) cfg.sweep.seeds = seeds;
  if (record_paths) cfg.record_paths = true;
  if (closed_tour) cfg.closed_tour = true;
  for (const auto& kv : sets) merge_config(cfg, set_patch(kv));
  finalize(cfg);
  check_writable(out);
  if (!instance.empty()) return run_instance_file(cfg, instance, out, quiet);

  // Physics first: every altitude must serve before any planner runs.
  const Channel ch(cfg.env);
  const auto alts = resolve_altitudes(cfg, ch);
  const auto cells = make_cells(cfg, alts);

  nlohmann::json runs = nlohmann::json::array();
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (TerminationCondition::interrupt_flag()) {
      std::cerr << "bench_all: interrupted after " << k << " of " << cells.size() << " runs; nothing written\n";
      return 130;
    }
    const RunRecord r = run_cell(cfg, ch, cells[k]);
    if (!quiet)
      std::cerr << "[" << (k + 1) << "/" << cells.size() << "] " << r.cell.planner << " I=" << r.cell.gu_count
                << " h=" << r.cell.altitude_m << " seed=" << r.cell.seed << ": " << r.replay.distance_m << " m, served "
                << r.replay.served_count << "/" << r.cell.gu_count << ", " << r.plan_time_s << " s\n";
    runs.push_back(to_json(r, cfg.record_paths));
  }
  const auto doc = make_document(cfg, ch, alts, runs);
  write_file_atomic(out, doc.dump(1) + "\n");
  std::cout << paper_table(doc.at("summary"));
  if (!quiet) std::cerr << "bench_all: wrote " << out << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGINT, [](int) { TerminationCondition::interrupt_flag() = true; });
  try {
    return run(argc, argv);
  } catch (const InputError& e) {
    std::cerr << "bench_all: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "bench_all: internal error: " << e.what() << "\n";
    return 1;
  }
}
