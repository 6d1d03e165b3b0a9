#include "bench/lib/ompl_log.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

#include "bench/lib/report.hpp"
#include "planners/registry.hpp"
#include "util/errors.hpp"

namespace uavvlc {
namespace {

// The ENUM values of `status`: PlanStatus in its order (planners/planner.hpp).
const std::vector<std::string> kStatus(std::begin(kPlanStatusNames), std::end(kPlanStatusNames));

std::string num(double v) {
  if (!std::isfinite(v)) return "";  // the script stores an empty field as NULL
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::string field(const nlohmann::json& v) {
  if (v.is_boolean()) return v.get<bool>() ? "1" : "0";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return num(v.get<double>());
  return "";  // null or absent
}

// OMPL's property types: the last token of "name TYPE".
std::string ompl_type(const nlohmann::json& v) {
  if (v.is_boolean()) return "BOOLEAN";
  if (v.is_number_integer()) return "INTEGER";
  if (v.is_number()) return "REAL";
  return "VARCHAR(128)";
}

std::string ompl_type(ParamType t) {
  switch (t) {
    case ParamType::boolean: return "BOOLEAN";
    case ParamType::integer: return "INTEGER";
    case ParamType::number: return "REAL";
    case ParamType::string: return "VARCHAR(128)";
  }
  return "VARCHAR(128)";
}

// Each parameter's OMPL type from the planner's declaration where this build knows the planner
// (a number parameter given as 1 is still REAL); a document from another build may name others.
std::map<std::string, std::string> declared_types(const std::string& planner) {
  std::map<std::string, std::string> out;
  const auto names = planner_names();
  if (std::find(names.begin(), names.end(), planner) == names.end()) return out;
  for (const auto& p : make_planner(planner)->declared_params()) out[p.name] = ompl_type(p.type);
  return out;
}

// One property column: its OMPL name and how a run provides it.
struct Column {
  std::string decl;  // "solution length REAL"
  std::function<std::string(const nlohmann::json&)> value;
};

std::vector<Column> columns(bool with_gap, bool with_lower_bound) {
  auto key = [](const char* k) {
    return [k](const nlohmann::json& r) { return r.contains(k) ? field(r[k]) : std::string(); };
  };
  std::vector<Column> c = {
      {"time REAL", key("plan_time_s")},
      {"solved BOOLEAN", key("served_all")},
      {"solution length REAL", key("distance_m")},
      {"status ENUM",
       [](const nlohmann::json& r) {
         const std::string s = r.value("status", "");
         for (std::size_t i = 0; i < kStatus.size(); ++i)
           if (kStatus[i] == s) return std::to_string(i);
         return std::string();
       }},
      {"seed INTEGER", key("seed")},
      {"served count INTEGER", key("served_count")},
      {"slots INTEGER", key("slots")},
      {"path length REAL", key("path_length_m")},
      {"refused moves INTEGER", key("refused_moves")},
      {"max slot length REAL", key("max_slot_m")},
  };
  if (with_gap) c.push_back({"gap REAL", key("gap")});
  if (with_lower_bound) c.push_back({"lower bound REAL", key("lower_bound_m")});
  return c;
}

std::string hostname() {
  char b[256] = {0};
  if (gethostname(b, sizeof b - 1) != 0 || b[0] == 0) return "unknown";
  std::string h = b;
  for (auto& ch : h)
    if (ch == ' ') ch = '_';
  return h;
}

std::string now_text() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char b[64];
  std::strftime(b, sizeof b, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return b;
}

std::string altitude_text(double h) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", h);
  return b;
}

// The runs of one experiment (gu_count, altitude), grouped by planner.
using Runs = std::vector<const nlohmann::json*>;
struct Experiment {
  int gu_count;
  double altitude_m;
  Runs all;  // in document order
  std::map<std::string, Runs> by_planner;
};

// The document's experiments in the order their first run appears.
std::vector<Experiment> experiments(const nlohmann::json& runs) {
  std::vector<Experiment> out;
  std::map<std::pair<int, double>, std::size_t> index;
  for (const auto& r : runs) {
    const std::pair<int, double> e{r.at("gu_count").get<int>(), r.at("altitude_m").get<double>()};
    const auto [it, fresh] = index.emplace(e, out.size());
    if (fresh) out.push_back({e.first, e.second, {}, {}});
    out[it->second].all.push_back(&r);
    out[it->second].by_planner[r.at("planner").get<std::string>()].push_back(&r);
  }
  return out;
}

// The log's header: the experiment's properties, the setup (the full bench config, enough
// to rerun it with --config), the run counts and the status enum.
void write_header(std::ostream& o, const Experiment& e, const nlohmann::json& config, const std::string& host,
                  const std::string& date) {
  double total = 0;
  for (const auto* r : e.all)
    if (r->contains("plan_time_s") && (*r)["plan_time_s"].is_number()) total += (*r)["plan_time_s"].get<double>();
  std::size_t per_planner = 0;
  for (const auto& [p, rs] : e.by_planner) per_planner = std::max(per_planner, rs.size());
  o << "uavvlc version " << kSchema << "\n";
  o << "Experiment uavvlc_I" << e.gu_count << "_h" << altitude_text(e.altitude_m) << "\n";
  o << "3 experiment properties\n";
  o << "gu_count INTEGER = " << e.gu_count << "\n";
  o << "altitude_m REAL = " << num(e.altitude_m) << "\n";
  o << "seeds INTEGER = " << config.at("sweep").value("seeds", 0) << "\n";
  o << "Running on " << host << "\n";
  o << "Starting at " << date << "\n";
  o << "<<<|\n" << config.dump(1) << "\n|>>>\n";
  o << "<<<|\n" << (config.contains("build") ? config["build"].dump() : std::string("{}")) << "\n|>>>\n";
  o << "0 is the random seed\n";  // seeds are per run (the `seed` property)
  o << "0 seconds per run\n";     // planners stop on iteration budgets, not on a time limit
  o << "0 MB per run\n";
  o << per_planner << " runs per planner\n";
  o << num(total) << " seconds spent to collect the data\n";
  o << "1 enum types\n";
  o << "status";
  for (const auto& st : kStatus) o << "|" << st;
  o << "\n";
}

// One planner's block: its parameters as common properties, then one line per run.
void write_planner(std::ostream& o, const std::string& p, const Runs& prs, const nlohmann::json& config) {
  o << p << "\n";
  const auto params = config.contains("planners") && config["planners"].contains(p) ? config["planners"][p]
                                                                                     : nlohmann::json::object();
  o << params.size() << " common properties\n";
  const auto types = declared_types(p);
  for (const auto& [k, v] : params.items())
    o << k << " " << (types.count(k) ? types.at(k) : ompl_type(v)) << " = " << (v.is_string() ? v.get<std::string>() : v.dump()) << "\n";
  bool gap = false, lb = false;
  for (const auto* r : prs) {
    gap = gap || r->contains("gap");
    lb = lb || r->contains("lower_bound_m");
  }
  const auto cols = columns(gap, lb);
  o << cols.size() << " properties for each run\n";
  for (const auto& c : cols) o << c.decl << "\n";
  o << prs.size() << " runs\n";
  for (const auto* r : prs) {
    for (const auto& c : cols) o << c.value(*r) << "; ";
    o << "\n";
  }
  o << ".\n";
}

// The experiment's planners: the sweep's order first, then any other (a merged document).
std::vector<std::string> planner_order(const Experiment& e, const nlohmann::json& config) {
  std::vector<std::string> planners;
  for (const auto& p : config.at("sweep").at("planners").get<std::vector<std::string>>())
    if (e.by_planner.count(p)) planners.push_back(p);
  for (const auto& [p, v] : e.by_planner)
    if (std::find(planners.begin(), planners.end(), p) == planners.end()) planners.push_back(p);
  return planners;
}

}  // namespace

std::vector<OmplExperiment> ompl_logs(const nlohmann::json& doc, const std::string& prefix) {
  const auto& config = doc.at("config");
  const std::string host = hostname(), date = now_text();
  std::set<std::string> used;
  std::vector<OmplExperiment> out;
  for (const auto& e : experiments(doc.at("runs"))) {
    std::ostringstream o;
    write_header(o, e, config, host, date);
    const auto planners = planner_order(e, config);
    o << planners.size() << " planners\n";
    for (const auto& p : planners) write_planner(o, p, e.by_planner.at(p), config);
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string&&.
    std::string file = prefix;
    file += ".I";
    file += std::to_string(e.gu_count);
    file += ".h";
    file += altitude_text(e.altitude_m);
    if (used.count(file)) {
      file += '.';
      file += std::to_string(out.size());
    }
    used.insert(file);
    out.push_back({file + ".log", o.str()});
  }
  return out;
}

std::vector<std::string> write_ompl_logs(const nlohmann::json& doc, const std::string& prefix) {
  std::vector<std::string> files;
  for (const auto& e : ompl_logs(doc, prefix)) {
    write_file_atomic(e.file, e.text, "--ompl-log");
    files.push_back(e.file);
  }
  return files;
}

}  // namespace uavvlc
