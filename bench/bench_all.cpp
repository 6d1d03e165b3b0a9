// bench_all: sweeps planners x GU counts x altitudes x seeds, replays every path
// in the mission simulator, writes one JSON file and prints the paper-style table.
// Exit codes: 0 success, 2 bad input or infeasible physics, 130 interrupted (Ctrl-C or
// SIGTERM: the finished runs are written, "complete": false, usable with --resume),
// 1 internal failure.
//   bench_all [flags]             a sweep (or the cells of one --shard)
//   bench_all merge OUT IN...     shard documents -> the unsharded document
//   bench_all score PATHS --out F external paths judged by the same replay (bench/lib/score.hpp)
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <regex>
#include <sstream>

#include <CLI/CLI.hpp>

#include "bench/lib/catalog.hpp"
#include "bench/lib/cli_checks.hpp"
#include "bench/lib/config.hpp"
#include "bench/lib/merge.hpp"
#include "bench/lib/ompl_log.hpp"
#include "bench/lib/instance_run.hpp"
#include "bench/lib/report.hpp"
#include "bench/lib/runner.hpp"
#include "bench/lib/score.hpp"
#include "bench/lib/sweep.hpp"
#include "util/errors.hpp"
#include "util/files.hpp"
#include "util/output_lock.hpp"
#include "planners/registry.hpp"

using namespace uavvlc;

namespace {

// CLI11 parsing with the suite's exit codes: --help exits 0, any parse error 2.
std::optional<int> parse_cli(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  refuse_empty_values(app);
  return std::nullopt;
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

// --instance: imported CETSP instances instead of the sweep (bench/lib/instance_run.hpp),
// one experiment and one output document per file (several files: OUT.<file stem>.json).
int run_instance_files(const BenchConfig& cfg, const std::vector<std::string>& files, const std::string& best_known,
                       const std::string& out, bool quiet) {
  const auto known = parse_best_known(best_known, files.size());
  const auto paths = instance_out_paths(out, files);  // all checked before the first run
  for (const auto& p : paths)
    for (const auto& in : files) refuse_same_file(p, "--out", in, "--instance");
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::string table;
    const auto doc = run_instance(cfg, files[i], &table, quiet, known[i]);
    write_file_atomic(paths[i], doc.dump(1) + "\n");
    if (!doc.at("complete").get<bool>()) {
      std::cerr << "bench_all: interrupted: wrote the " << doc.at("runs").size() << " finished runs to " << paths[i]
                << " (\"complete\": false; the run that was cut short is not recorded)\n";
      return kExitInterrupted;
    }
    std::cout << table;
    if (!quiet) std::cerr << "bench_all: wrote " << paths[i] << "\n";
  }
  return 0;
}

// Every flag of a sweep, as typed. Numbers arrive as text so that bad values are
// answered in the suite's words (field and allowed range), not the CLI parser's.
struct SweepFlags {
  std::string profile = "quick", preset_name, config_file, planners, gu_counts, altitudes, out = "bench.json";
  std::string shard_text, resume_file, ompl_prefix, best_known, seeds, threads = "1", td3_episodes, checkpoint = "60";
  std::string progress_dir;
  std::vector<std::string> instances;
  std::string write_params_md;
  bool record_paths = false, quiet = false, list = false, json = false, print_params_md = false, closed_tour = false;
  std::vector<std::string> sets;
};

// The footer of --help: the subcommands, the environment's parameters (from their declaration)
// and the exit codes.
std::string footer() {
  return "Subcommands:\n"
         "  bench_all merge OUT IN...        combine the --shard documents of one sweep (bench_all merge --help)\n"
         "  bench_all score PATHS [--out F]  judge externally produced paths by the same replay (bench_all score --help)\n"
         "Environment parameters (--set env.KEY=VALUE; planner parameters: --list-planners):\n" +
         env_help_text() +
         "Exit codes: 0 success; 2 bad input or infeasible physics (the message names the field;\n"
         "  nothing is written); 130 interrupted by Ctrl-C (the finished runs are written with\n"
         "  \"complete\": false, finish with --resume); 1 internal failure.";
}

// The range of a td3 planner's `episodes`, which --td3-episodes sets for every variant. A copy:
// declared_params() returns its list by value, so a reference into it would dangle.
ParamInfo td3_episodes_param() {
  for (const auto& p : make_planner("td3")->declared_params())
    if (p.name == "episodes") return p;
  throw std::logic_error("td3 declares no episodes");
}

std::string int_range_text(const ParamInfo& p) { return allowed_text(p) + " (default " + p.default_value.dump() + ")"; }

void add_sweep_flags(CLI::App& app, SweepFlags& f) {
  app.get_formatter()->column_width(34);  // every option's text on its own line
  app.footer(footer());
  app.add_option("--profile", f.profile, "sweep and budgets: quick (default, minutes) or paper (hours)")->type_name("NAME");
  app.add_option("--preset", f.preset_name, "paper-calibrated (default) or paper-literal")->type_name("NAME");
  app.add_option("--config", f.config_file, "JSON config, or an earlier output (its `config` is used)")->type_name("FILE");
  app.add_option("--planners", f.planners, "comma-separated planner names (see --list-planners)")->type_name("LIST");
  app.add_option("--gu-counts", f.gu_counts, "comma-separated GU counts (default 10,15,20,25,30)")->type_name("LIST");
  app.add_option("--altitudes", f.altitudes, "opt | LIST | START:STOP:STEP (default opt)")->type_name("LIST");
  app.add_option("--seeds", f.seeds, "seeds 1..N, N in " + int_range_text(sweep_param("seeds")))->type_name("N");
  app.add_option("--out", f.out, "output JSON file, written atomically (default bench.json)")->type_name("FILE");
  app.add_option("--set", f.sets, "override KEY=VALUE, e.g. env.C_th_bps_hz=10")->type_name("KEY=VALUE");
  app.add_option("--td3-episodes", f.td3_episodes,
                 "training episodes of every td3 variant, in " + int_range_text(td3_episodes_param()))
      ->type_name("N");
  app.add_flag("--record-paths", f.record_paths, "add each run's replayed path to the JSON");
  app.add_flag("--quiet", f.quiet, "no progress on stderr");
  app.add_option("--instance", f.instances, "CETSP instance files instead of a sweep (one output each)")->type_name("FILE...");
  app.add_option("--best-known", f.best_known, "with --instance: best-known lengths, one per file")->type_name("LIST");
  app.add_flag("--closed-tour", f.closed_tour, "the mission also returns to the start");
  app.add_flag("--list-planners", f.list, "print the planners and their parameters, then exit");
  app.add_flag("--json", f.json, "with --list-planners: as JSON (name, type, range or choices, default, unit, meaning)");
  app.add_flag("--print-params-md", f.print_params_md, "print the parameter tables of docs/parameters.md, then exit");
  app.add_option("--write-params-md", f.write_params_md,
                 "rewrite the generated tables of this docs/parameters.md in place, then exit")
      ->type_name("FILE");
  app.add_option("--threads", f.threads, "cells run at once, in [1, 1024]; same results (default 1)")->type_name("N");
  app.add_option("--shard", f.shard_text, "K/N: only the cells k with k % N == K-1 (see merge)")->type_name("K/N");
  app.add_option("--resume", f.resume_file, "skip the cells already in this output of the same config")->type_name("FILE");
  app.add_option("--ompl-log", f.ompl_prefix, "also write OMPL benchmark logs PREFIX.I<I>.h<h>.log")->type_name("PREFIX");
  app.add_option("--checkpoint", f.checkpoint, "write finished runs to --out every S s (default 60; 0: off)")->type_name("S");
  app.add_option("--progress-dir", f.progress_dir,
                 "with --checkpoint: where long trainings keep their progress every S s, so a --resume goes on "
                 "inside a cell (default: bench_all.progress beside --out)")
      ->type_name("DIR");
}

std::string read_text_file(const std::string& path, const std::string& flag) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(flag + " " + path + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The listings that exit before any sweep: --list-planners [--json], --print-params-md,
// --write-params-md FILE. Returns false when none was asked for.
bool print_listing(const SweepFlags& f) {
  if (f.json && !f.list) throw InputError("--json: only with --list-planners");
  if (f.list) std::cout << (f.json ? planners_listing_json().dump(1) + "\n" : planners_listing());
  if (f.print_params_md) std::cout << params_markdown();
  if (!f.write_params_md.empty()) {
    const std::string doc = read_text_file(f.write_params_md, "--write-params-md");
    write_file_atomic(f.write_params_md, with_params_markdown(doc), "--write-params-md");
  }
  return f.list || f.print_params_md || !f.write_params_md.empty();
}

// --config FILE: a config object, or a whole bench_all output (its `config` is used).
nlohmann::json read_config_file(const std::string& path, bool quiet) {
  nlohmann::json file = read_json_file(path, "--config");  // bench/lib/runner.hpp
  if (file.is_object() && file.value("schema", "") == kSchema && file.contains("config")) {
    if (!quiet) std::cerr << "bench_all: --config " << path << " is a bench_all output: using its `config`\n";
    return file["config"];
  }
  return file;
}

// Precedence: profile < --config file < command-line flags.
BenchConfig build_config(const CLI::App& app, SweepFlags& f) {
  BenchConfig cfg;
  nlohmann::json file;  // read once: its profile picks the base, its keys go on top
  if (!f.config_file.empty()) {
    file = read_config_file(f.config_file, f.quiet);
    if (file.is_object() && file.contains("profile") && file["profile"].is_string() && app.count("--profile") == 0)
      f.profile = file["profile"].get<std::string>();
  }
  cfg.profile = f.profile;
  merge_config(cfg, profile_json(f.profile));
  if (!f.config_file.empty()) merge_config(cfg, file);
  cfg.profile = f.profile;
  if (!f.preset_name.empty()) merge_config(cfg, {{"preset", f.preset_name}});
  if (!f.planners.empty()) cfg.sweep.planners = parse_name_list(f.planners);
  if (!f.gu_counts.empty()) cfg.sweep.gu_counts = parse_int_list(f.gu_counts, "--gu-counts");
  if (!f.altitudes.empty()) cfg.sweep.altitudes = parse_altitudes(f.altitudes);
  if (app.count("--seeds")) {
    const auto& b = sweep_param("seeds").bounds;
    cfg.sweep.seeds = parse_int_in(f.seeds, "--seeds", static_cast<long long>(b.lo), static_cast<long long>(b.hi));
  }
  if (f.record_paths) cfg.record_paths = true;
  if (app.count("--td3-episodes"))  // sugar for planners.<td3 variant>.episodes
    merge_config(cfg, {{"planners", td3_budget(parse_int_in(f.td3_episodes, "--td3-episodes",
                                                             static_cast<long long>(td3_episodes_param().bounds.lo),
                                                             static_cast<long long>(td3_episodes_param().bounds.hi)))}});
  if (f.closed_tour) cfg.closed_tour = true;
  for (const auto& kv : f.sets) merge_config(cfg, set_patch(kv));
  finalize(cfg);
  return cfg;
}

RunnerOptions runner_options(const SweepFlags& f) {
  RunnerOptions opt;
  opt.threads = parse_int_in(f.threads, "--threads", 1, 1024);
  opt.checkpoint_s = parse_number(f.checkpoint, "--checkpoint");
  if (opt.checkpoint_s < 0) throw InputError("--checkpoint " + f.checkpoint + ": must be a number of seconds >= 0");
  opt.quiet = f.quiet;
  if (!f.progress_dir.empty()) {
    if (!(opt.checkpoint_s > 0)) throw InputError("--progress-dir: only with --checkpoint S, S > 0");
    // Made by the first training that saves; until then it must be creatable (nothing is written now).
    std::error_code ec;
    const bool exists = std::filesystem::is_directory(f.progress_dir, ec);
    check_writable(exists ? (std::filesystem::path(f.progress_dir) / "progress").string() : f.progress_dir,
                   "--progress-dir");
  }
  if (opt.checkpoint_s > 0) {
    const std::filesystem::path out(f.out);
    opt.progress_dir = !f.progress_dir.empty() ? f.progress_dir
                                               : ((out.has_parent_path() ? out.parent_path() : ".") / "bench_all.progress").string();
  }
  return opt;
}

// The sweep itself: cells -> (resume) -> runner with checkpoints -> document, table.
int run_sweep(const BenchConfig& cfg, const SweepFlags& f, const RunnerOptions& opt, const ShardSpec& shard) {
  const Channel ch(cfg.env);  // physics first: every altitude must serve before any planner runs
  const auto alts = resolve_altitudes(cfg, ch);
  const auto cells = make_cells(cfg, alts);
  Results results(cells.size());
  const auto config = sweep_document(cfg, ch, alts, cells, shard, results).at("config");  // this sweep's
  if (!f.resume_file.empty()) load_resume(f.resume_file, config, cells, shard, results);
  RunnerOptions ropt = opt;
  ropt.progress_tag = progress_tag_of(config);
  ropt.resume = !f.resume_file.empty();  // a fresh sweep never continues an earlier run's training
  const bool complete = run_cells(cfg, ch, cells, shard, ropt, results, [&](const Results& snapshot) {
    write_file_atomic(f.out, sweep_document(cfg, ch, alts, cells, shard, snapshot).dump(1) + "\n");
    remove_progress_files(ropt, cells, snapshot);
  });
  const auto doc = sweep_document(cfg, ch, alts, cells, shard, results);
  write_file_atomic(f.out, doc.dump(1) + "\n");
  remove_progress_files(ropt, cells, results);
  if (!complete) {
    const auto& n = doc.at("cells");
    std::cerr << "bench_all: interrupted: wrote " << n.at("finished") << " of " << n.at("selected") << " runs to "
              << f.out << " (\"complete\": false); finish with --resume " << f.out << "\n";
    return kExitInterrupted;
  }
  if (!f.ompl_prefix.empty())
    for (const auto& file : write_ompl_logs(doc, f.ompl_prefix))
      if (!f.quiet) std::cerr << "bench_all: wrote " << file << "\n";
  std::cout << paper_table(doc.at("summary"));
  if (!f.quiet) std::cerr << "bench_all: wrote " << f.out << "\n";
  return 0;
}

int run(int argc, char** argv) {
  CLI::App app{"bench_all: UAV-VLC trajectory planner benchmark (schema uavvlc.bench/1)"};
  SweepFlags f;
  add_sweep_flags(app, f);
  if (const auto rc = parse_cli(app, argc, argv)) return *rc;
  if (print_listing(f)) return 0;
  const BenchConfig cfg = build_config(app, f);
  const RunnerOptions opt = runner_options(f);
  const ShardSpec shard = f.shard_text.empty() ? ShardSpec{} : parse_shard(f.shard_text);
  check_writable(f.out);
  refuse_same_file(f.out, "--out", f.config_file, "--config");  // --resume F --out F is how a sweep is finished
  if (!f.ompl_prefix.empty()) check_writable(f.ompl_prefix + ".log", "--ompl-log");
  if (!f.instances.empty())
    refuse_options_outside(app, {"--resume", "--shard", "--gu-counts", "--altitudes", "--ompl-log", "--progress-dir",
                                 "--threads", "--checkpoint"},
                           "--instance (the instance file fixes the GUs and the altitude; one process, one thread, "
                           "no checkpoints or resume)");
  const OutputLock lock(f.out, "--out");  // util/output_lock.hpp: one writer per output
  if (!f.instances.empty()) return run_instance_files(cfg, f.instances, f.best_known, f.out, f.quiet);
  if (!f.best_known.empty()) throw InputError("--best-known: only with --instance");
  return run_sweep(cfg, f, opt, shard);
}

// bench_all merge [--ompl-log PREFIX] OUT IN...
int run_merge(int argc, char** argv) {
  CLI::App app{"bench_all merge: combines the shard documents of one sweep into the unsharded document"};
  app.get_formatter()->column_width(34);
  app.footer("Exit codes: 0 success; 2 bad input (a missing, repeated or incomplete shard, or shards of different "
             "builds without --allow-mixed-builds; the message names it); 1 internal failure.");
  std::string out, ompl_prefix;
  std::vector<std::string> inputs;
  bool quiet = false, allow_mixed = false;
  app.add_option("OUT", out, "merged document (written atomically)")->required();
  app.add_option("IN", inputs, "shard documents (--shard 1/N .. N/N), any order")->required();
  app.add_option("--ompl-log", ompl_prefix, "also write OMPL benchmark logs PREFIX.I<I>.h<h>.log");
  app.add_flag("--allow-mixed-builds", allow_mixed,
               "merge shards made by different commits or builds (each shard's provenance is kept)");
  app.add_flag("--quiet", quiet, "no table on stdout");
  if (const auto rc = parse_cli(app, argc, argv)) return *rc;
  check_writable(out);
  for (const auto& in : inputs) refuse_same_file(out, "merge OUT", in, "IN");
  const OutputLock lock(out, "merge OUT");
  if (!ompl_prefix.empty()) check_writable(ompl_prefix + ".log", "--ompl-log");
  std::vector<nlohmann::json> docs;
  for (const auto& f : inputs) docs.push_back(read_json_file(f, "merge IN"));
  const auto doc = merge_documents(docs, inputs, allow_mixed);
  if (TerminationCondition::interrupt_flag().load()) {
    std::cerr << "bench_all merge: interrupted: nothing written to " << out << "\n";
    return kExitInterrupted;
  }
  write_file_atomic(out, doc.dump(1) + "\n");
  if (!ompl_prefix.empty()) write_ompl_logs(doc, ompl_prefix);
  if (!quiet) std::cout << paper_table(doc.at("summary"));
  return 0;
}

// bench_all score PATHS.json [--out OUT] [--record-paths] [--quiet]
int run_score(int argc, char** argv) {
  CLI::App app{"bench_all score: replays externally produced paths (schema uavvlc.paths/1) with the judge"};
  std::string in, out = "score.json";
  bool record_paths = false, quiet = false;
  app.add_option("PATHS", in, "paths file (schema uavvlc.paths/1, bench/lib/score.hpp)")->required();
  app.add_option("--out", out, "output bench document (written atomically)");
  app.add_flag("--record-paths", record_paths, "add each run's replayed path to the JSON");
  app.add_flag("--quiet", quiet, "no table on stdout");
  if (const auto rc = parse_cli(app, argc, argv)) return *rc;
  check_writable(out);
  refuse_same_file(out, "--out", in, "PATHS");
  const OutputLock lock(out, "--out");
  const auto doc = score_paths(read_paths_file(in), record_paths);
  if (TerminationCondition::interrupt_flag().load()) {  // a partial score would read as a whole one
    std::cerr << "bench_all score: interrupted: nothing written to " << out << "\n";
    return kExitInterrupted;
  }
  write_file_atomic(out, doc.dump(1) + "\n");
  if (!quiet) std::cout << paper_table(doc.at("summary"));
  return 0;
}

// The tables and listings on stdout are results too: a write that failed (a full disk or
// /dev/full behind `>`, a closed pipe) is an error, never exit 0.
int check_stdout(int rc) {
  errno = 0;  // set by the failing write inside the flush
  std::cout.flush();
  if (std::fflush(stdout) == 0 && std::cout.good() && !std::ferror(stdout)) return rc;
  const std::string why = errno != 0 ? std::strerror(errno) : "write error";
  std::cerr << "bench_all: error: stdout: writing the results failed: " << why << "\n";
  return rc == 0 ? 2 : rc;
}

}  // namespace

int main(int argc, char** argv) {
  // Ctrl-C, or SIGTERM (scancel, a batch system's time limit): finish cleanly (planners
  // see stop()); a second signal kills as usual.
  for (int sig : {SIGINT, SIGTERM})
    std::signal(sig, [](int s) {
      TerminationCondition::interrupt_flag() = true;
      std::signal(s, SIG_DFL);
    });
  try {
    int rc = 0;
    if (argc > 1 && std::strcmp(argv[1], "merge") == 0) rc = run_merge(argc - 1, argv + 1);
    else if (argc > 1 && std::strcmp(argv[1], "score") == 0) rc = run_score(argc - 1, argv + 1);
    else rc = run(argc, argv);
    return check_stdout(rc);
  } catch (const InputError& e) {
    std::cerr << "bench_all: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "bench_all: internal error: " << e.what() << "\n";
    return 1;
  }
}
