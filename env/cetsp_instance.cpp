#include "env/cetsp_instance.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <vector>

#include "env/errors.hpp"

namespace uavvlc {
namespace {

bool parse_double(const std::string& s, double& v) {
  std::size_t used = 0;
  try {
    v = std::stod(s, &used);
  } catch (...) {
    return false;
  }
  return used == s.size() && std::isfinite(v);
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

}  // namespace

CetspInstance parse_cetsp_instance(std::istream& in, const std::string& name, double d_max_m) {
  if (!(d_max_m > 0) || !std::isfinite(d_max_m))
    throw InputError("instance " + name + ": d_max_m must be a number > 0");
  static const char* kFields[] = {"x", "y", "z", "radius", "demand"};
  static const std::regex depot_re(R"(^//\s*depot\s+is\s+(.*)$)", std::regex::icase);
  struct Row {
    double v[5];
    int line;
  };
  std::vector<Row> rows;
  bool have_depot = false;
  double depot[3] = {0, 0, 0};
  int depot_line = 0;
  std::string raw;
  int line = 0;
  auto where = [&](int l) { return "instance " + name + ": line " + std::to_string(l) + ": "; };
  while (std::getline(in, raw)) {
    ++line;
    const std::string t = trim(raw);
    if (t.empty()) continue;
    if (t.rfind("//", 0) == 0) {
      std::smatch m;
      if (std::regex_match(t, m, depot_re)) {
        if (have_depot) throw InputError(where(line) + "a second depot (first on line " + std::to_string(depot_line) + ")");
        std::string rest = m[1].str();
        std::replace(rest.begin(), rest.end(), ',', ' ');
        std::istringstream ss(rest);
        std::vector<std::string> parts;
        for (std::string p; ss >> p;) parts.push_back(p);
        if (parts.size() != 3) throw InputError(where(line) + "depot must be `//Depot is X, Y, Z`, got " +
                                                std::to_string(parts.size()) + " numbers");
        for (int k = 0; k < 3; ++k)
          if (!parse_double(parts[k], depot[k]))
            throw InputError(where(line) + "depot " + std::string(kFields[k]) + " = \"" + parts[k] +
                             "\" is not a finite number");
        have_depot = true;
        depot_line = line;
      }
      continue;
    }
    std::istringstream ss(t);
    std::vector<std::string> parts;
    for (std::string p; ss >> p;) parts.push_back(p);
    if (parts.size() != 5)
      throw InputError(where(line) + "expected 5 fields `x y z radius demand`, got " + std::to_string(parts.size()));
    Row r;
    r.line = line;
    for (int k = 0; k < 5; ++k)
      if (!parse_double(parts[k], r.v[k]))
        throw InputError(where(line) + "field " + kFields[k] + " = \"" + parts[k] + "\" is not a finite number");
    if (!(r.v[3] > 0)) throw InputError(where(line) + "radius = " + parts[3] + " is out of range: must be > 0");
    if (r.v[4] < 0) throw InputError(where(line) + "demand = " + parts[4] + " is out of range: must be >= 0");
    if (!rows.empty()) {
      if (r.v[3] != rows[0].v[3])
        throw InputError(where(line) + "radius = " + parts[3] + " differs from the radius on line " +
                         std::to_string(rows[0].line) + ": one service radius per instance is supported");
      if (r.v[2] != rows[0].v[2])
        throw InputError(where(line) + "z = " + parts[2] + " differs from z on line " + std::to_string(rows[0].line) +
                         ": only planar instances (one z) are supported");
    }
    rows.push_back(r);
    if (static_cast<int>(rows.size()) > kMaxGuCount)
      throw InputError(where(line) + "more than " + std::to_string(kMaxGuCount) + " rows");
  }
  if (rows.empty()) throw InputError("instance " + name + ": no rows `x y z radius demand`");
  if (!have_depot) throw InputError("instance " + name + ": no depot: expected a comment line `//Depot is X, Y, Z`");
  if (depot[2] != rows[0].v[2])
    throw InputError(where(depot_line) + "depot z = " + std::to_string(depot[2]) + " differs from the rows' z = " +
                     std::to_string(rows[0].v[2]) + ": only planar instances are supported");

  CetspInstance inst;
  inst.name = name;
  inst.z = rows[0].v[2];
  double lo_x = depot[0], lo_y = depot[1], hi_x = depot[0], hi_y = depot[1];
  for (const auto& r : rows) {
    lo_x = std::min(lo_x, r.v[0]);
    lo_y = std::min(lo_y, r.v[1]);
    hi_x = std::max(hi_x, r.v[0]);
    hi_y = std::max(hi_y, r.v[1]);
  }
  // The same bounds as the env's area: D_m <= 1e6 m and at most 1e6 slots of d_max across it.
  const double extent = std::max(hi_x - lo_x, hi_y - lo_y);
  if (!(extent <= 1e6))
    throw InputError("instance " + name + ": coordinates span " + std::to_string(extent) +
                     " m: must be at most 1e6 m (the env's D_m range)");
  if (extent / d_max_m > 1e6)
    throw InputError("instance " + name + ": span / d_max_m = " + std::to_string(extent / d_max_m) +
                     " is out of range: must be <= 1e6 slots across the area");
  if (!(rows[0].v[3] <= 1e6))
    throw InputError("instance " + name + ": radius = " + std::to_string(rows[0].v[3]) +
                     " is out of range: must be in (0, 1e6]");
  inst.offset = {lo_x, lo_y};
  Scenario& s = inst.scenario;
  s.area_m = std::max({hi_x - lo_x, hi_y - lo_y, 1e-9});
  s.altitude_m = inst.z;
  s.start = {depot[0] - lo_x, depot[1] - lo_y};
  for (const auto& r : rows) s.gus.push_back({r.v[0] - lo_x, r.v[1] - lo_y});
  s.service_radius_m = s.reception_radius_m = rows[0].v[3];
  s.d_max_m = d_max_m;
  s.K_up = static_cast<int>(rows.size());
  s.closed_tour = false;
  s.seed = 0;
  return inst;
}

CetspInstance load_cetsp_instance(const std::string& path, double d_max_m) {
  std::ifstream f(path);
  if (!f) throw InputError("--instance " + path + ": cannot be read");
  return parse_cetsp_instance(f, path, d_max_m);
}

}  // namespace uavvlc
