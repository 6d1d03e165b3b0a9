#include "bench/lib/config.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <set>
#include <sstream>

#include "util/errors.hpp"
#include "env/scenario.hpp"
#include "util/text.hpp"
#include "planners/registry.hpp"

namespace uavvlc {
namespace {

std::vector<std::string> split(const std::string& text, char sep) { return split_list(text, sep); }

// A repeated entry would run the same cells twice and count them twice in the summary.
template <class T>
void check_no_repeats(const std::vector<T>& v, const std::string& field) {
  std::set<std::string> seen;
  for (const auto& x : v)
    if (!seen.insert(nlohmann::json(x).dump()).second)
      throw InputError(field + ": " + nlohmann::json(x).dump() + " is listed twice: each entry must appear once");
}

void check_altitude_entry(const nlohmann::json& a) {
  if (a.is_string() && a.get<std::string>() == "opt") return;
  if (a.is_number() && std::isfinite(a.get<double>()) && a.get<double>() > 0) return;
  throw InputError("sweep.altitudes: entry " + a.dump() + " must be \"opt\" or an altitude > 0 in metres");
}

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The dotted key of the first leaf under `key` ({"a": {"b": 1}} under "x": "x.a.b").
std::string leaf_key(std::string key, const nlohmann::json& v) {
  const nlohmann::json* at = &v;
  while (at->is_object() && at->size() == 1) {
    key += "." + at->begin().key();
    at = &at->begin().value();
  }
  return key;
}

// "; did you mean planners.scan.margin?" for a key given without its prefix or mistyped.
std::string suggestion(const std::string& key, const nlohmann::json& v) {
  const auto near = suggest_key(leaf_key(key, v), known_config_keys());
  return near ? "; did you mean " + *near + "?" : "";
}

}  // namespace

// The declaration of bench_all's single-valued top-level keys (the lists of the sweep, `env`
// and `planners` have their own checks); BenchConfig's member initializers are the defaults.
ParamTable bench_param_table(BenchConfig& c) {
  ParamTable t;
  t.add("profile", c.profile, profile_names(), "sweep and budgets: quick (minutes) or paper (hours)");
  t.add("preset", c.preset, preset_names(), "environment preset (docs/paper.md); `env` overrides go on top");
  t.add("record_paths", c.record_paths, "add each run's replayed path (slot ends) and scenario to the JSON");
  t.add("lower_bound", c.lower_bound, "compute the certified lower bound and gap of every run");
  t.add("bound_nodes", c.bound_nodes, {0, 1e8}, "the bound's order branch and bound: fixed-order evaluations per scenario");
  t.add("bound_budget_s", c.bound_budget_s, {0, 1e6},
        "the bound's wall-clock cap per scenario (0: none; a cap makes it speed-dependent)", "s");
  t.add("closed_tour", c.closed_tour, "the mission also returns to the start (CETSP closed mode)");
  t.add("order_split", c.order_split, "order / routing split of every run (judge/order_split.hpp)");
  return t;
}

ParamTable sweep_param_table(SweepSpec& s) {
  ParamTable t;
  t.add("seeds", s.seeds, {1, 100000}, "seeds 1..N of every (planner, GU count, altitude)");
  return t;
}

const ParamInfo& sweep_param(const std::string& name) {
  static SweepSpec defaults;
  static const ParamTable table = sweep_param_table(defaults);
  if (const ParamInfo* p = table.find(name)) return *p;
  throw std::logic_error("sweep." + name + " is not declared");
}

std::vector<std::string> known_config_keys() {
  BenchConfig c;
  std::vector<std::string> out = bench_param_table(c).names();
  for (const auto& k : sweep_param_table(c.sweep).names()) out.push_back("sweep." + k);
  for (const char* k : {"sweep.planners", "sweep.gu_counts", "sweep.altitudes"}) out.push_back(k);
  for (const auto& p : env_param_infos()) out.push_back("env." + p.name);
  for (const auto& n : planner_names())
    for (const auto& p : make_planner(n)->declared_params()) out.push_back("planners." + n + "." + p.name);
  return out;
}

double parse_number(const std::string& s, const std::string& field) {
  const auto v = parse_finite(s);
  if (!v) throw InputError(field + ": \"" + s + "\" is not a finite number");
  return *v;
}

int parse_int_in(const std::string& s, const std::string& field, long long lo, long long hi) {
  double v = 0;
  try {
    v = parse_number(s, field);
  } catch (const InputError&) {
    v = NAN;
  }
  if (!(v >= static_cast<double>(lo) && v <= static_cast<double>(hi)) || v != std::floor(v))
    throw InputError(field + " " + s + ": must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                     "]");
  return static_cast<int>(v);
}

std::vector<std::string> profile_names() { return {"paper", "quick"}; }

// The training budget for every registered planner that declares `episodes` (the learned
// planners and the hybrids built on them), read from the registry.
nlohmann::json td3_budget(int episodes) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& n : planner_names()) {
    const auto specs = make_planner(n)->declared_params();
    if (std::any_of(specs.begin(), specs.end(), [](const ParamSpec& p) { return p.name == "episodes"; }))
      j[n] = {{"episodes", episodes}};
  }
  return j;
}

nlohmann::json profile_json(const std::string& name) {
  // Profiles fix the sweep and budgets. "quick": minutes on 2 cores.
  // "paper": the paper's full sweep and budgets (Sec. IV), hours.
  if (name == "quick")
    return {{"sweep", {{"planners", {"scan", "greedy-rrt", "greedy-rrt-raw", "aco-rrt", "aco-rrt-raw", "cetsp", "td3", "td3-paper"}},
                       {"gu_counts", {10, 15, 20, 25, 30}}, {"altitudes", {"opt"}}, {"seeds", 3}}},
            // td3: the planners' declared default budget, 300 episodes (docs/td3.md: measured cost and success rate).
            {"planners", td3_budget(make_planner("td3")->params().at("episodes").get<int>())}};
  if (name == "paper")
    return {{"sweep", {{"planners", {"scan", "greedy-rrt", "greedy-rrt-raw", "aco-rrt", "aco-rrt-raw", "cetsp", "td3",
                                       "td3-plain", "td3-large", "td3-paper"}},
                       {"gu_counts", {10, 15, 20, 25, 30}}, {"altitudes", {"opt"}}, {"seeds", 10}}},
            // N_max = 8000 training episodes per scenario (Sec. IV), hours per run.
            {"planners", td3_budget(8000)}};
  throw InputError("profile = \"" + name + "\" is unknown: must be one of paper, quick");
}

std::vector<nlohmann::json> parse_altitudes(const std::string& text) {
  std::vector<nlohmann::json> out;
  for (const auto& item : split(text, ',')) {
    if (item == "opt") {
      out.push_back("opt");
      continue;
    }
    const auto parts = split(item, ':');
    if (parts.size() == 1) {
      out.push_back(parse_number(item, "--altitudes"));
    } else if (parts.size() == 3) {
      const double a = parse_number(parts[0], "--altitudes START"), b = parse_number(parts[1], "--altitudes STOP"),
                   st = parse_number(parts[2], "--altitudes STEP");
      if (!(st > 0) || b < a)
        throw InputError("--altitudes " + item + ": must be START:STOP:STEP with STEP > 0 and STOP >= START");
      // Counted in double first: 0:1e66:1.5 must not overflow the int (found by fuzz_lists).
      const double count = std::floor((b - a) / st + 1e-9);
      if (!(count <= 10000)) throw InputError("--altitudes " + item + ": more than 10000 altitudes");
      const int n = static_cast<int>(count);
      for (int k = 0; k <= n; ++k) out.push_back(std::round((a + k * st) * 1e9) / 1e9);
    } else {
      throw InputError("--altitudes: \"" + item + "\" must be opt, a number or START:STOP:STEP");
    }
  }
  if (out.empty()) throw InputError("--altitudes: empty list");
  for (const auto& a : out) check_altitude_entry(a);
  return out;
}

std::vector<int> parse_int_list(const std::string& text, const std::string& field) {
  std::vector<int> out;
  for (const auto& item : split(text, ',')) {
    const double v = parse_number(item, field);
    if (v != std::floor(v) || std::abs(v) > 1e9) throw InputError(field + ": \"" + item + "\" is not an integer");
    out.push_back(static_cast<int>(v));
  }
  if (out.empty()) throw InputError(field + ": empty list");
  return out;
}

std::vector<std::string> parse_name_list(const std::string& text) {
  std::vector<std::string> out = split(text, ',');
  for (const auto& n : out)
    if (n.empty()) throw InputError("--planners: empty planner name in \"" + text + "\"");
  if (out.empty()) throw InputError("--planners: empty list");
  return out;
}

namespace {

// The `sweep` object of a config: planners, GU counts, altitudes, seeds.
void merge_sweep(SweepSpec& sweep, const nlohmann::json& v) {
  if (!v.is_object()) throw InputError("config.sweep must be an object");
  for (const auto& [sk, sv] : v.items()) {
    if (sk == "planners") {
      if (!sv.is_array() || sv.empty()) throw InputError("config.sweep.planners must be a non-empty array");
      sweep.planners.clear();
      for (const auto& n : sv) {
        if (!n.is_string()) throw InputError("config.sweep.planners: entries must be planner names");
        sweep.planners.push_back(n.get<std::string>());
      }
    } else if (sk == "gu_counts") {
      if (!sv.is_array() || sv.empty()) throw InputError("config.sweep.gu_counts must be a non-empty array");
      sweep.gu_counts.clear();
      for (const auto& n : sv) {
        // Range-checked as 64-bit first: 4294967306 must not wrap to 10.
        if (!n.is_number_integer() || n.get<std::int64_t>() < 1 || n.get<std::int64_t>() > kMaxGuCount ||
            (n.is_number_unsigned() && n.get<std::uint64_t>() > static_cast<std::uint64_t>(kMaxGuCount)))
          throw InputError("config.sweep.gu_counts: entries must be integers in [1, " +
                           std::to_string(kMaxGuCount) + "]");
        sweep.gu_counts.push_back(n.get<int>());
      }
    } else if (sk == "altitudes") {
      if (!sv.is_array() || sv.empty()) throw InputError("config.sweep.altitudes must be a non-empty array");
      for (const auto& a : sv) check_altitude_entry(a);
      sweep.altitudes = sv.get<std::vector<nlohmann::json>>();
    } else if (sweep_param_table(sweep).find(sk)) {
      sweep_param_table(sweep).assign({{sk, sv}}, "config.sweep", "a known key");
    } else if (sk == "altitudes_m") {
      // informational (the resolved altitudes), ignored on input
    } else {
      throw InputError("config.sweep." + sk + " is not a known key; known: planners, gu_counts, altitudes, " +
                       join_names(sweep_param_table(sweep).names()) + suggestion("sweep." + sk, sv));
    }
  }
}
}  // namespace

void merge_config(BenchConfig& c, const nlohmann::json& patch) {
  if (!patch.is_object()) throw InputError("config must be a JSON object");
  const ParamTable table = bench_param_table(c);
  nlohmann::json values = nlohmann::json::object();  // the keys of the table, checked together below
  for (const auto& [key, v] : patch.items()) {
    if (key == "env") {
      if (!v.is_object()) throw InputError("config.env must be an object of parameter overrides");
      apply_overrides(EnvParams{}, v, "env");  // validates each key now
      for (const auto& [k, x] : v.items()) c.env_overrides[k] = x;
    } else if (key == "planners") {
      if (!v.is_object()) throw InputError("config.planners must be an object: planner name -> parameters");
      for (const auto& [name, params] : v.items()) {
        make_planner(name)->set_params(params);  // validates
        for (const auto& [k, x] : params.items()) c.planners[name][k] = x;
      }
    } else if (key == "sweep") {
      merge_sweep(c.sweep, v);
    } else if (key == "build" || key == "resolved" || key == "instance") {
      // informational, written by bench_all; ignored on input
    } else if (table.find(key)) {
      values[key] = v;
    } else {
      throw InputError("config." + key + " is not a known key; known: " + join_names(table.names()) +
                       ", env, planners, sweep" + suggestion(key, v));
    }
  }
  table.assign(values, "config", "a known key");
}

void finalize(BenchConfig& c) {
  c.env = apply_overrides(preset(c.preset), c.env_overrides, "env");
  sweep_param_table(c.sweep).check({{"seeds", c.sweep.seeds}}, "sweep");
  for (int I : c.sweep.gu_counts)
    if (I < 1 || I > kMaxGuCount)
      throw InputError("gu_counts: " + std::to_string(I) + " is out of range: must be an integer in [1, " +
                       std::to_string(kMaxGuCount) + "]");
  if (c.sweep.planners.empty()) throw InputError("planners: empty list");
  check_no_repeats(c.sweep.planners, "sweep.planners (--planners)");
  check_no_repeats(c.sweep.gu_counts, "sweep.gu_counts (--gu-counts)");
  check_no_repeats(c.sweep.altitudes, "sweep.altitudes (--altitudes)");
  for (const auto& n : c.sweep.planners) {
    auto p = make_planner(n);  // unknown names -> InputError
    p->set_params(c.planners.contains(n) ? c.planners[n] : nlohmann::json::object());
  }
  if (c.sweep.altitudes.empty()) throw InputError("altitudes: empty list");
  if (!c.sweep.gu_counts.empty())
    check_planner_resources(c, *std::max_element(c.sweep.gu_counts.begin(), c.sweep.gu_counts.end()));
}

void check_planner_resources(const BenchConfig& c, int gu_count) {
  for (const auto& n : c.sweep.planners) {
    auto p = make_planner(n);
    p->set_params(c.planners.contains(n) ? c.planners.at(n) : nlohmann::json::object());
    p->check_resources(gu_count);
  }
}

nlohmann::json as_written(const nlohmann::json& j) {
  if (j.is_structured()) {
    nlohmann::json out = j;
    for (auto& v : out) v = as_written(v);
    return out;
  }
  if (!j.is_number_float()) return j;
  const double d = j.get<double>();
  const float f = static_cast<float>(d);
  if (!std::isfinite(d) || static_cast<double>(f) != d) return j;  // a genuine double: untouched
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, f);  // shortest text that reads back as f
  const double shown = std::strtod(std::string(buf, res.ptr).c_str(), nullptr);
  return static_cast<float>(shown) == f ? nlohmann::json(shown) : j;
}

void to_json(nlohmann::json& j, const BenchConfig& c) {
  nlohmann::json planners = nlohmann::json::object();
  for (const auto& n : c.sweep.planners) {
    auto p = make_planner(n);
    p->set_params(c.planners.contains(n) ? c.planners.at(n) : nlohmann::json::object());
    planners[n] = as_written(p->params());  // every parameter with its value in force
  }
  BenchConfig copy = c;  // the table binds to fields it could write; this one only reads them
  j = bench_param_table(copy).values();
  j["env"] = c.env;
  j["planners"] = planners;
  j["sweep"] = sweep_param_table(copy.sweep).values();
  j["sweep"]["planners"] = c.sweep.planners;
  j["sweep"]["gu_counts"] = c.sweep.gu_counts;
  j["sweep"]["altitudes"] = c.sweep.altitudes;
}

}  // namespace uavvlc
