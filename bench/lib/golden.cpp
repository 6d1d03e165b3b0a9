#include "bench/lib/golden.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>

#include "bench/lib/runner.hpp"

namespace uavvlc::golden {
namespace {

using nlohmann::json;

std::string show(const json& v) {
  if (v.is_number_float()) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v.get<double>());
    return buf;
  }
  const std::string s = v.dump();
  return s.size() > 80 ? s.substr(0, 77) + "..." : s;
}

bool numbers_equal(const json& a, const json& b, const Tolerance& tol) {
  if (!a.is_number_float() && !b.is_number_float()) return a == b;  // integers: exact
  const double x = a.get<double>(), y = b.get<double>();
  if (std::isnan(x) || std::isnan(y)) return std::isnan(x) && std::isnan(y);
  return std::fabs(x - y) <= tol.absolute + tol.relative * std::max(std::fabs(x), std::fabs(y));
}

// A run or summary row is named by its cell, so a diff reads "runs[cetsp I=10 h=13.00 seed=2]".
std::string element_label(const json& e, std::size_t index) {
  if (!e.is_object() || !e.contains("planner")) return std::to_string(index);
  std::string label = e["planner"].is_string() ? e["planner"].get<std::string>() : e["planner"].dump();
  if (e.contains("gu_count")) label += " I=" + e["gu_count"].dump();
  if (e.contains("altitude_m") && e["altitude_m"].is_number()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, " h=%.2f", e["altitude_m"].get<double>());
    label += buf;
  }
  if (e.contains("seed")) label += " seed=" + e["seed"].dump();
  return label;
}

void walk(const json& a, const json& b, const std::string& where, const Tolerance& tol, std::vector<Difference>& out);

void walk_objects(const json& a, const json& b, const std::string& where, const Tolerance& tol,
                  std::vector<Difference>& out) {
  const std::string prefix = where.empty() ? "" : where + ".";
  for (const auto& [key, value] : a.items()) {
    if (!b.contains(key))
      out.push_back({prefix + key, show(value), "(absent)"});
    else
      walk(value, b[key], prefix + key, tol, out);
  }
  for (const auto& [key, value] : b.items())
    if (!a.contains(key)) out.push_back({prefix + key, "(absent)", show(value)});
}

// Rows named by their cell (runs, summary) are matched by name, so a run added to a sweep shows
// as one added row rather than as every later row differing; other arrays by position.
std::optional<std::map<std::string, std::size_t>> rows_by_label(const json& arr) {
  std::map<std::string, std::size_t> rows;
  for (std::size_t i = 0; i < arr.size(); ++i) {
    if (!arr[i].is_object() || !arr[i].contains("planner")) return std::nullopt;
    if (!rows.emplace(element_label(arr[i], i), i).second) return std::nullopt;
  }
  return rows;
}

bool walk_labelled_rows(const json& a, const json& b, const std::string& where, const Tolerance& tol,
                        std::vector<Difference>& out) {
  const auto ra = rows_by_label(a), rb = rows_by_label(b);
  if (!ra || !rb || a.empty() || b.empty()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string label = element_label(a[i], i), at = where + "[" + label + "]";
    const auto it = rb->find(label);
    if (it == rb->end())
      out.push_back({at, show(a[i]), "(absent)"});
    else
      walk(a[i], b[it->second], at, tol, out);
  }
  for (std::size_t j = 0; j < b.size(); ++j)
    if (!ra->count(element_label(b[j], j))) out.push_back({where + "[" + element_label(b[j], j) + "]", "(absent)", show(b[j])});
  return true;
}

void walk_arrays(const json& a, const json& b, const std::string& where, const Tolerance& tol,
                 std::vector<Difference>& out) {
  if (walk_labelled_rows(a, b, where, tol, out)) return;
  const std::size_t n = std::max(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    const std::string at = where + "[" + element_label(i < a.size() ? a[i] : b[i], i) + "]";
    if (i >= a.size())
      out.push_back({at, "(absent)", show(b[i])});
    else if (i >= b.size())
      out.push_back({at, show(a[i]), "(absent)"});
    else
      walk(a[i], b[i], at, tol, out);
  }
}

void walk(const json& a, const json& b, const std::string& where, const Tolerance& tol, std::vector<Difference>& out) {
  if (a.is_number() && b.is_number()) {
    if (!numbers_equal(a, b, tol)) out.push_back({where, show(a), show(b)});
  } else if (a.type() != b.type()) {
    out.push_back({where, show(a), show(b)});
  } else if (a.is_object()) {
    walk_objects(a, b, where, tol, out);
  } else if (a.is_array()) {
    walk_arrays(a, b, where, tol, out);
  } else if (a != b) {
    out.push_back({where, show(a), show(b)});
  }
}

}  // namespace

std::vector<Difference> diff(const json& old_doc, const json& new_doc, const Tolerance& tol) {
  std::vector<Difference> out;
  walk(old_doc, new_doc, "", tol, out);
  return out;
}

std::string format(const std::vector<Difference>& diffs, std::size_t max_rows) {
  std::ostringstream s;
  s << diffs.size() << " field(s) differ (field: pinned -> new)\n";
  for (std::size_t i = 0; i < diffs.size() && i < max_rows; ++i)
    s << "  " << diffs[i].where << ": " << diffs[i].old_value << " -> " << diffs[i].new_value << "\n";
  if (diffs.size() > max_rows) s << "  ... and " << diffs.size() - max_rows << " more\n";
  return s.str();
}

json pinned(const json& document) {
  json out = strip_timings(document);
  if (out.contains("config") && out["config"].is_object()) out["config"].erase("build");
  if (out.is_object()) out.erase("provenance");  // commit and date change with every build
  return out;
}

json platform_of(const json& build) {
  json out = json::object();
  for (const char* key :
       {"compiler", "std_library", "ompl", "eigen", "build_type", "cxx_flags", "march", "vector_isa", "sanitized"})
    out[key] = build.contains(key) ? build[key] : json(nullptr);
  return out;
}

}  // namespace uavvlc::golden
