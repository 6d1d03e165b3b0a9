#include "bench/lib/score.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string_view>
#include <utility>
#include <vector>

#include "bench/lib/config.hpp"
#include "bench/lib/platform.hpp"
#include "bench/lib/report.hpp"
#include "bench/lib/runner.hpp"
#include "bench/lib/sweep.hpp"
#include "util/errors.hpp"
#include "util/files.hpp"
#include "env/scenario.hpp"

namespace uavvlc {
namespace {

// One validated entry of the paths file.
struct Entry {
  Cell cell;
  Path path;
  std::string status = "approximate";
  double plan_time_s = 0.0;
  nlohmann::json info = nlohmann::json::object();
};

// Waypoints may sit on the boundary, and the first one may differ from the start
// by rounding in a text format (1e-9 m), not more.
constexpr double kStartTol = 1e-9;

[[noreturn]] void fail(const std::string& where, const std::string& what) { throw InputError(where + ": " + what); }

std::string number_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

bool non_finite(const nlohmann::json& v) { return v.is_number_float() && !std::isfinite(v.get<double>()); }

// A value as the writer wrote it: NaN and +-Infinity by name (dump() would print null).
std::string describe(const nlohmann::json& v) {
  if (non_finite(v)) {
    const double d = v.get<double>();
    return std::isnan(d) ? "NaN" : d > 0 ? "Infinity" : "-Infinity";
  }
  // Not dump() of a container: that recurses once per level of a value not yet validated.
  if (v.is_array()) return "an array of " + std::to_string(v.size());
  if (v.is_object()) return "an object";
  std::string t = v.dump();
  return t.size() > 60 ? t.substr(0, 57) + "..." : t;
}

[[noreturn]] void fail_non_finite(const std::string& where, const nlohmann::json& v, const std::string& allowed) {
  fail(where, describe(v) + " is not a number; allowed: " + allowed);
}

// Free-form parts of the file (config, info) must hold only finite numbers (JSON has no NaN:
// the output would say null) and stay shallow (the writer recurses once per level).
void check_plain_json(const nlohmann::json& root, const std::string& root_where) {
  constexpr std::size_t kMaxDepth = 64;
  std::vector<std::pair<const nlohmann::json*, std::string>> todo{{&root, root_where}};
  std::vector<std::size_t> depth{0};
  while (!todo.empty()) {
    const auto [j, where] = todo.back();
    const std::size_t d = depth.back();
    todo.pop_back();
    depth.pop_back();
    if (non_finite(*j)) fail_non_finite(where, *j, "finite numbers");
    if (!j->is_structured()) continue;
    if (d >= kMaxDepth) fail(where, "nested deeper than " + std::to_string(kMaxDepth) + " levels");
    std::size_t k = 0;
    for (auto it = j->begin(); it != j->end(); ++it, ++k) {
      todo.emplace_back(&*it, j->is_object() ? where + "." + it.key() : where + "[" + std::to_string(k) + "]");
      depth.push_back(d + 1);
    }
  }
}

int integer_field(const nlohmann::json& e, const std::string& key, const std::string& where, long long lo, long long hi) {
  if (!e.contains(key)) fail(where + "." + key, "missing (an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "])");
  const auto& v = e.at(key);
  if (non_finite(v)) fail_non_finite(where + "." + key, v, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  const bool ok = v.is_number_integer() && !(v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi)) &&
                  v.get<long long>() >= lo && v.get<long long>() <= hi;
  if (!ok) fail(where + "." + key, describe(v) + " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v.get<int>();
}

// Altitude of an entry: "opt" (Eq. (11)) or metres; feasibility checked by the channel.
double altitude_field(const nlohmann::json& e, const std::string& where, const Channel& ch) {
  if (!e.contains("altitude")) fail(where + ".altitude", "missing (\"opt\" or an altitude in metres)");
  const auto& a = e.at("altitude");
  if (non_finite(a)) fail_non_finite(where + ".altitude", a, "\"opt\" or an altitude > 0 in metres");
  double h = 0.0;
  if (a.is_string() && a.get<std::string>() == "opt") h = ch.optimal_altitude();
  else if (a.is_number() && std::isfinite(a.get<double>()) && a.get<double>() > 0) h = a.get<double>();
  else fail(where + ".altitude", describe(a) + " must be \"opt\" or an altitude > 0 in metres");
  try {
    check_feasible(ch, h);
  } catch (const InputError& err) {
    fail(where + ".altitude", err.what());
  }
  return h;
}

Path waypoints_field(const nlohmann::json& e, const std::string& where, const Scenario& sc) {
  const std::string w = where + ".waypoints";
  if (!e.contains("waypoints") || !e.at("waypoints").is_array() || e.at("waypoints").empty())
    fail(w, "must be a non-empty array of [x, y] points in metres");
  Path path;
  for (std::size_t k = 0; k < e.at("waypoints").size(); ++k) {
    const auto& p = e.at("waypoints")[k];
    const std::string wk = w + "[" + std::to_string(k) + "]";
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) fail(wk, describe(p) + " must be [x, y]");
    // NaN / Infinity: written by Python's json.dump (read by parse_paths_text) or passed in process.
    for (int c = 0; c < 2; ++c)
      if (non_finite(p[c])) fail_non_finite(wk + "[" + std::to_string(c) + "]", p[c], "finite coordinates in [0, " + number_text(sc.area_m) + "]");
    const Vec2 v{p[0].get<double>(), p[1].get<double>()};
    if (v.x < 0 || v.x > sc.area_m || v.y < 0 || v.y > sc.area_m)
      fail(wk, "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ") lies outside the area [0, " +
                   std::to_string(sc.area_m) + "]^2");
    path.push_back(v);
  }
  if (dist(path.front(), sc.start) > kStartTol)
    fail(w + "[0]", "the path must start at the scenario's start (" + std::to_string(sc.start.x) + ", " +
                        std::to_string(sc.start.y) + ")");
  return path;
}

void optional_fields(const nlohmann::json& e, const std::string& where, Entry& out) {
  static const std::set<std::string> known{"planner", "gu_count", "altitude", "seed", "waypoints", "plan_time_s", "status", "info"};
  for (const auto& [k, v] : e.items())
    if (!known.count(k)) fail(where + "." + k, "is not a known key; known: planner, gu_count, altitude, seed, waypoints, plan_time_s, status, info");
  if (e.contains("plan_time_s")) {
    const auto& t = e.at("plan_time_s");
    if (non_finite(t)) fail_non_finite(where + ".plan_time_s", t, "a number of seconds >= 0");
    if (!t.is_number() || t.get<double>() < 0) fail(where + ".plan_time_s", "must be a number of seconds >= 0");
    out.plan_time_s = t.get<double>();
  }
  if (e.contains("status")) {
    if (!e.at("status").is_string()) fail(where + ".status", "must be one of exact, approximate, timeout, failed");
    out.status = to_string(parse_plan_status(e.at("status").get<std::string>(), where + ".status"));
  }
  if (e.contains("info")) {
    if (!e.at("info").is_object()) fail(where + ".info", "must be an object");
    check_plain_json(e.at("info"), where + ".info");
    out.info = e.at("info");
  }
}

Entry parse_entry(const nlohmann::json& e, const std::string& where, const BenchConfig& cfg, const Channel& ch) {
  if (!e.is_object()) fail(where, describe(e) + " must be an object (a path entry)");
  Entry out;
  if (!e.contains("planner") || !e.at("planner").is_string() || e.at("planner").get<std::string>().empty())
    fail(where + ".planner", "must be a non-empty string (the name shown in tables)");
  out.cell.planner = e.at("planner").get<std::string>();
  out.cell.gu_count = integer_field(e, "gu_count", where, 1, kMaxGuCount);
  out.cell.seed = integer_field(e, "seed", where, 1, 100000);
  out.cell.altitude_m = altitude_field(e, where, ch);
  optional_fields(e, where, out);
  Scenario sc = make_scenario(ch, out.cell.gu_count, out.cell.altitude_m, static_cast<std::uint64_t>(out.cell.seed));
  sc.closed_tour = cfg.closed_tour;
  out.path = waypoints_field(e, where, sc);
  return out;
}

// The file's config: only what defines the scenarios (no sweep, no planners).
BenchConfig paths_config(const nlohmann::json& doc) {
  BenchConfig cfg;
  if (doc.contains("config")) {
    const auto& c = doc.at("config");
    if (!c.is_object()) fail("config", "must be an object");
    check_plain_json(c, "config");
    for (const auto& [k, v] : c.items())
      if (k != "preset" && k != "env" && k != "closed_tour" && k != "lower_bound")
        fail("config." + k, "is not allowed in a paths file; allowed: preset, env, closed_tour, lower_bound");
    merge_config(cfg, c);
  }
  cfg.env = apply_overrides(preset(cfg.preset), cfg.env_overrides, "config.env");
  return cfg;
}

std::vector<Entry> parse_entries(const nlohmann::json& doc, const BenchConfig& cfg, const Channel& ch) {
  if (!doc.contains("paths") || !doc.at("paths").is_array() || doc.at("paths").empty())
    fail("paths", "must be a non-empty array of path entries");
  std::vector<Entry> out;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < doc.at("paths").size(); ++i) {
    const std::string where = "paths[" + std::to_string(i) + "]";
    out.push_back(parse_entry(doc.at("paths")[i], where, cfg, ch));
    if (!seen.insert(cell_key(out.back().cell)).second)
      fail(where, "repeats the run " + cell_key(out.back().cell) + " (planner, gu_count, altitude, seed must be unique)");
  }
  return out;
}

// The sweep the entries span, for the document's config (tables group by it).
nlohmann::json spanned_sweep(const std::vector<Entry>& entries) {
  std::vector<std::string> planners;
  std::set<int> gus;
  std::set<double> alts;
  int seeds = 0;
  for (const auto& e : entries) {
    if (std::find(planners.begin(), planners.end(), e.cell.planner) == planners.end()) planners.push_back(e.cell.planner);
    gus.insert(e.cell.gu_count);
    alts.insert(e.cell.altitude_m);
    seeds = std::max(seeds, e.cell.seed);
  }
  return {{"planners", planners}, {"gu_counts", gus}, {"altitudes", alts}, {"altitudes_m", alts}, {"seeds", seeds}};
}

// The whole file validated: its scenario config and every entry.
std::pair<BenchConfig, std::vector<Entry>> validate(const nlohmann::json& doc) {
  if (!doc.is_object() || !doc.contains("schema") || doc.at("schema") != kPathsSchema)
    fail("schema", std::string("must be \"") + kPathsSchema + "\"");
  for (const auto& [k, v] : doc.items())
    if (k != "schema" && k != "config" && k != "paths" && k != "provenance")
      fail(k, "is not a known key; known: schema, config, paths, provenance");
  if (doc.contains("provenance") && !doc.at("provenance").is_object()) fail("provenance", "must be an object");
  BenchConfig cfg = paths_config(doc);
  const Channel ch(cfg.env);
  auto entries = parse_entries(doc, cfg, ch);
  return {std::move(cfg), std::move(entries)};
}

// Python's json.dump writes NaN, Infinity and -Infinity, which are not JSON. Each such token
// outside a string becomes a marker string (a NUL then the token), read back as the number
// by unmark_non_finite, so that validation names the entry and field instead of a byte offset.
constexpr char kMark = '\0';
bool ends_token(const std::string& t, std::size_t i) {
  return i >= t.size() || t[i] == ',' || t[i] == ']' || t[i] == '}' || std::isspace(static_cast<unsigned char>(t[i]));
}

// Only where a value may stand: after ':' in an object, after '[' or ',' in an array, or alone.
std::string mark_non_finite(const std::string& text, bool& marked) {
  std::string out, open;  // open: the enclosing '{' and '[' outside strings
  out.reserve(text.size());
  bool in_string = false;
  char prev = 0;  // the last character outside strings that is not white space
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < text.size()) out += text[++i];
      else if (c == '"') in_string = false;
      continue;
    }
    const bool value_here = prev == ':' || (open.empty() && prev == 0) ||
                            (!open.empty() && open.back() == '[' && (prev == '[' || prev == ','));
    bool replaced = false;
    for (const std::string_view tok : {"NaN", "Infinity", "-Infinity"})
      if (value_here && text.compare(i, tok.size(), tok) == 0 && ends_token(text, i + tok.size())) {
        out += "\"\\u0000" + std::string(tok) + "\"";
        i += tok.size() - 1;
        marked = replaced = true;
        prev = '"';
        break;
      }
    if (replaced) continue;
    out += c;
    if (std::isspace(static_cast<unsigned char>(c))) continue;
    if (c == '"') in_string = true;
    if (c == '{' || c == '[') open += c;
    if ((c == '}' || c == ']') && !open.empty()) open.pop_back();
    prev = c;
  }
  return out;
}

void unmark_non_finite(nlohmann::json& root) {
  std::vector<nlohmann::json*> todo{&root};
  while (!todo.empty()) {
    nlohmann::json* j = todo.back();
    todo.pop_back();
    if (j->is_structured()) {
      for (auto& v : *j) todo.push_back(&v);
    } else if (j->is_string()) {
      const auto& t = j->get_ref<const std::string&>();
      if (t.size() > 1 && t[0] == kMark) {
        if (t == std::string(1, kMark) + "NaN") *j = std::nan("");
        else if (t == std::string(1, kMark) + "Infinity") *j = HUGE_VAL;
        else if (t == std::string(1, kMark) + "-Infinity") *j = -HUGE_VAL;
      }
    }
  }
}

}  // namespace

nlohmann::json parse_paths_text(const std::string& text, const std::string& name) {
  bool marked = false;
  const std::string json_text = mark_non_finite(text, marked);
  try {
    auto doc = nlohmann::json::parse(json_text);
    if (marked) unmark_non_finite(doc);
    return doc;
  } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range for 1e999
    throw InputError(name + ": malformed JSON: " + e.what());
  }
}

nlohmann::json read_paths_file(const std::string& path) {
  const std::string name = "score PATHS " + path;
  return parse_paths_text(read_text_capped(path, "score PATHS"), name);  // util/files.hpp: bounded
}

std::size_t check_paths(const nlohmann::json& doc) { return validate(doc).second.size(); }

nlohmann::json score_paths(const nlohmann::json& doc, bool record_paths) {
  auto [cfg, entries] = validate(doc);  // everything validated before any replay
  const Channel ch(cfg.env);
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& e : entries) {
    if (TerminationCondition::interrupt_flag().load()) break;  // Ctrl-C: the caller writes nothing
    Scenario sc = make_scenario(ch, e.cell.gu_count, e.cell.altitude_m, static_cast<std::uint64_t>(e.cell.seed));
    sc.closed_tour = cfg.closed_tour;
    PlanOutput out;
    out.path = e.path;
    out.info = e.info;
    RunRecord r = judge_path(cfg, sc, e.cell, std::move(out), e.plan_time_s);
    r.status = e.status;
    runs.push_back(to_json(r, record_paths));
  }
  cfg.record_paths = record_paths;
  nlohmann::json config = cfg;  // sweep.planners is empty here: external names are not registered planners
  config["sweep"] = spanned_sweep(entries);
  config["planners"] = nlohmann::json::object();
  config["scored_paths"] = true;
  config["build"] = build_info_json();
  nlohmann::json provenance = provenance_json("bench_all score");
  // Who made the paths (a Python trainer, another suite): the paths file's own provenance.
  provenance["paths_provenance"] = doc.value("provenance", nlohmann::json());
  return {{"schema", kSchema},        {"provenance", provenance},   {"config", config},
          {"derived", derived_json(ch)}, {"runs", runs},           {"summary", summarize(runs)},
          {"gap_by_planner", gap_by_planner(runs)}};
}

}  // namespace uavvlc
