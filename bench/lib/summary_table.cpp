#include "bench/lib/summary_table.hpp"

#include <algorithm>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <vector>

namespace uavvlc {

std::string format_summary_table(const nlohmann::json& summary, const SummaryTable& table) {
  std::vector<std::string> planners;
  std::vector<double> alts;
  std::set<int> gus;
  std::map<std::string, const nlohmann::json*> rows;
  for (const auto& s : summary) {
    if (!table.takes(s)) continue;
    const auto p = s.at("planner").get<std::string>();
    const double h = s.at("altitude_m").get<double>();
    if (std::find(planners.begin(), planners.end(), p) == planners.end()) planners.push_back(p);
    if (std::find(alts.begin(), alts.end(), h) == alts.end()) alts.push_back(h);
    gus.insert(s.at("gu_count").get<int>());
    rows[nlohmann::json({p, s.at("gu_count"), h}).dump()] = &s;
  }
  std::ostringstream o;
  for (double h : alts) {
    o << table.title << ", h = " << std::fixed << std::setprecision(2) << h << " m\n";
    o << std::setw(5) << "I";
    for (const auto& p : planners) o << " | " << std::setw(table.column_width) << p;
    o << "\n";
    for (int I : gus) {
      o << std::setw(5) << I;
      for (const auto& p : planners) {
        const auto it = rows.find(nlohmann::json({p, I, h}).dump());
        o << " | " << std::setw(table.column_width) << table.cell(it == rows.end() ? nullptr : it->second);
      }
      o << "\n";
    }
    o << "\n";
  }
  return o.str();
}

}  // namespace uavvlc
