#pragma once
// The bench configuration: everything a sweep uses. It is written verbatim as the
// JSON `config` of the output and can be fed back with --config to reproduce
// every number of that output (timings aside).
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "env/params.hpp"
#include "judge/lower_bound.hpp"
#include "util/params.hpp"

namespace uavvlc {

struct SweepSpec {
  std::vector<std::string> planners;
  std::vector<int> gu_counts;
  // Each entry is "opt" (the closed-form h* of Eq. (11)) or an altitude in metres.
  std::vector<nlohmann::json> altitudes;
  int seeds = 3;  // seeds 1..seeds
};

struct BenchConfig {
  std::string profile = "quick";
  std::string preset = "paper-calibrated";
  EnvParams env;                                          // preset with overrides applied
  nlohmann::json env_overrides = nlohmann::json::object();  // as given, on top of the preset
  nlohmann::json planners = nlohmann::json::object();     // name -> parameter overrides
  SweepSpec sweep;
  bool record_paths = false;  // add each run's replayed path (slot ends) to the JSON
  bool lower_bound = true;    // compute the certified lower bound and gap of every run
  // The bound's order branch and bound: fixed-order evaluations per scenario, and its wall-clock
  // cap (0: none; a cap makes it speed-dependent). The judge's own defaults, not repeated here.
  long bound_nodes = judge::LowerBoundOptions{}.bnb_nodes;
  double bound_budget_s = judge::LowerBoundOptions{}.bnb_time_s;
  bool closed_tour = false;   // the mission also returns to the start (CETSP closed mode)
  bool order_split = true;    // order / routing split of every run (judge/order_split.hpp)
};

// The declaration of the config's single-valued top-level keys (profile, preset, record_paths,
// lower_bound, bound_nodes, bound_budget_s, closed_tour, order_split), bound to c's fields.
ParamTable bench_param_table(BenchConfig& c);
// The declaration of the sweep's single-valued keys (seeds), bound to s's fields.
ParamTable sweep_param_table(SweepSpec& s);
// One declared sweep key with its default (e.g. "seeds": the --seeds range comes from it).
const ParamInfo& sweep_param(const std::string& name);
// Every key a config can set, dotted ("lower_bound", "sweep.seeds", "env.K_up",
// "planners.scan.margin"): what an unknown key is compared with to suggest the one meant.
std::vector<std::string> known_config_keys();

// The profiles' names, for the `profile` key's choices.
std::vector<std::string> profile_names();
// The profile as a config JSON object (sweep, planner budgets).
nlohmann::json profile_json(const std::string& name);
// {"td3": {"episodes": n}, "td3-plain": ..., ...}: one training budget for every
// registered planner with an `episodes` parameter (the profiles and --td3-episodes).
nlohmann::json td3_budget(int episodes);

// Merges `patch` into the config. Keys: profile, preset, env, planners, sweep,
// record_paths (and build / resolved, which are informational and ignored).
// Throws InputError naming the field for anything malformed.
void merge_config(BenchConfig& c, const nlohmann::json& patch);

// Resolves the preset and overrides into c.env; validates the sweep, including every
// planner's resources at the largest GU count (check_planner_resources).
void finalize(BenchConfig& c);

// Each planner of the sweep, with its parameters, checks it can run on `gu_count` GUs
// (Planner::check_resources, e.g. td3's replay buffer against physical memory).
void check_planner_resources(const BenchConfig& c, int gu_count);

// Parses an altitude list: "opt", "13", "10,13,16", "10:25:1" (START:STOP:STEP,
// STOP included when reached), or a mix separated by commas.
std::vector<nlohmann::json> parse_altitudes(const std::string& text);
// A finite number; InputError "<field>: "<text>" is not a finite number".
double parse_number(const std::string& text, const std::string& field);
// An integer in [lo, hi]; InputError "<field> <text>: must be an integer in [lo, hi]"
// (a command-line flag answered in the suite's words, not the parser library's).
int parse_int_in(const std::string& text, const std::string& field, long long lo, long long hi);
std::vector<int> parse_int_list(const std::string& text, const std::string& field);
std::vector<std::string> parse_name_list(const std::string& text);

// A copy where every number that is exactly a float (a planner's single-precision
// default such as lr = 3e-4f, widened to 0.0003000000142492354) is shown as the float's
// shortest decimal (0.0003), which reads back as the same float. Genuine doubles stay.
nlohmann::json as_written(const nlohmann::json& j);

void to_json(nlohmann::json& j, const BenchConfig& c);

}  // namespace uavvlc
