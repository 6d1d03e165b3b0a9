#include "bench/lib/run_check.hpp"

#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "util/errors.hpp"

namespace uavvlc {

namespace {

using json = nlohmann::json;

[[noreturn]] void bad(const std::string& where, const std::string& field, const std::string& allowed, const json& v) {
  std::string got = v.dump();
  if (got.size() > 40) got = got.substr(0, 37) + "...";
  throw InputError(where + ": a damaged run: " + field + " is " + got + "; allowed: " + allowed);
}

// 0 and 1e+06 as a reader writes them (json would print 0.0 and 1000000.0).
std::string text_of(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream o;
  o << v;
  return o.str();
}

// A number (never a string or bool) that is finite and in [lo, hi].
double number_in(const json& run, const char* k, const std::string& where, double lo, double hi, bool required = true) {
  if (!run.contains(k)) {
    if (required) throw InputError(where + ": a damaged run: " + k + " is missing");
    return 0;
  }
  const json& v = run[k];
  if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < lo || v.get<double>() > hi)
    bad(where, k, lo > 0 && lo < 1e-300 ? "a number > 0" : "a number in [" + text_of(lo) + ", " + text_of(hi) + "]", v);
  return v.get<double>();
}

long long integer_in(const json& run, const char* k, const std::string& where, long long lo, long long hi,
                     bool required = true) {
  if (!run.contains(k)) {
    if (required) throw InputError(where + ": a damaged run: " + k + " is missing");
    return 0;
  }
  const json& v = run[k];
  if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi)
    bad(where, k, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", v);
  return v.get<long long>();
}

// null or a finite number >= lo: bounds and gaps that were switched off or undefined.
void nullable_number(const json& run, const char* k, const std::string& where, double lo) {
  if (!run.contains(k) || run[k].is_null()) return;
  number_in(run, k, where, lo, std::numeric_limits<double>::infinity());
}

void check_served_order(const json& run, const std::string& where, long long gu_count, long long served) {
  if (!run.contains("served_order")) return;
  const json& o = run["served_order"];
  const std::string allowed = "an array of served_count distinct GU indices in [0, gu_count)";
  if (!o.is_array() || static_cast<long long>(o.size()) != served) bad(where, "served_order", allowed, o);
  std::set<long long> seen;
  for (const auto& g : o)
    if (!g.is_number_integer() || g.get<long long>() < 0 || g.get<long long>() >= gu_count ||
        !seen.insert(g.get<long long>()).second)
      bad(where, "served_order", allowed, o);
}

}  // namespace

void check_run(const json& run, const std::string& where) {
  if (!run.is_object()) throw InputError(where + ": must be a run object with planner, gu_count, altitude_m and seed");
  if (!run.contains("planner") || !run["planner"].is_string() || run["planner"].get<std::string>().empty())
    bad(where, "planner", "a planner name", run.value("planner", json()));
  const double inf = std::numeric_limits<double>::infinity();
  const long long gu = integer_in(run, "gu_count", where, 1, 100000);
  number_in(run, "altitude_m", where, std::numeric_limits<double>::min(), inf);
  integer_in(run, "seed", where, 1, std::numeric_limits<int>::max());
  static const std::set<std::string> statuses{"exact", "approximate", "timeout", "failed"};
  if (!run.contains("status") || !run["status"].is_string() || !statuses.count(run["status"].get<std::string>()))
    bad(where, "status", "exact, approximate, timeout or failed", run.value("status", json()));
  const long long served = integer_in(run, "served_count", where, 0, gu);
  if (!run.contains("served_all") || !run["served_all"].is_boolean() || run["served_all"].get<bool>() != (served == gu))
    bad(where, "served_all", "true exactly when served_count = gu_count (" + std::to_string(served) + " of " +
                                 std::to_string(gu) + ")", run.value("served_all", json()));
  number_in(run, "distance_m", where, 0, inf);
  number_in(run, "plan_time_s", where, 0, inf);
  integer_in(run, "slots", where, 0, std::numeric_limits<int>::max());
  for (const char* k : {"path_length_m", "max_slot_m", "service_radius_m", "reception_radius_m"})
    number_in(run, k, where, 0, inf, false);
  for (const char* k : {"waypoints", "refused_moves"}) integer_in(run, k, where, 0, std::numeric_limits<long long>::max(), false);
  for (const char* k : {"lower_bound_m", "order_optimum_m", "best_known_m"}) nullable_number(run, k, where, 0);
  // gap = d / bound - 1 and the excesses are ratios minus one: never below -1.
  for (const char* k : {"gap", "routing_excess", "order_excess"}) nullable_number(run, k, where, -1);
  check_served_order(run, where, gu, served);
  if (run.contains("info") && !run["info"].is_object() && !run["info"].is_null())
    bad(where, "info", "an object", run["info"]);
}

}  // namespace uavvlc
