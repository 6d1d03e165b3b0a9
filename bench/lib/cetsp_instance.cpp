#include "bench/lib/cetsp_instance.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <vector>

#include "util/errors.hpp"
#include "util/text.hpp"
#include "util/files.hpp"

namespace uavvlc {
namespace {

// A finite number spelled in full (util/text.hpp's rule), into v.
bool parse_double(const std::string& s, double& v) {
  const auto x = parse_finite(s);
  if (x) v = *x;
  return x.has_value();
}

constexpr const char* kFields[] = {"x", "y", "z", "radius", "demand"};

struct Row {
  double v[5];
  int line;
};

struct Depot {
  double v[3] = {0, 0, 0};
  int line = 0;  // 0: none yet
};

// Reads the file line by line, knowing the file name for the messages.
class Parser {
 public:
  explicit Parser(const std::string& name) : name_(name) {}

  std::string where(int l) const { return "instance " + name_ + ": line " + std::to_string(l) + ": "; }

  // One line of the file: blank, comment (maybe the depot) or row.
  void line(std::string raw, int l) {
    // A UTF-8 byte-order mark (EF BB BF) may start the file: editors on some systems write one.
    if (l == 1 && raw.rfind("\xEF\xBB\xBF", 0) == 0) raw.erase(0, 3);
    const std::string t = trim(raw);
    if (t.empty()) return;
    if (t.rfind("//", 0) == 0) return comment(t, l);
    if (static_cast<unsigned char>(t[0]) >= 0x80)
      throw InputError(where(l) + "starts with a non-ASCII byte: expected a row `x y z radius demand` or a `//` comment"
                                  " (a UTF-16 file or an unknown byte-order mark?)");
    row(t, l);
  }

  std::vector<Row> rows;
  Depot depot;

 private:
  void comment(const std::string& t, int l) {
    static const std::regex depot_re(R"(^//\s*depot\s+is\s+(.*)$)", std::regex::icase);
    std::smatch m;
    if (!std::regex_match(t, m, depot_re)) return;
    if (depot.line) throw InputError(where(l) + "a second depot (first on line " + std::to_string(depot.line) + ")");
    std::string rest = m[1].str();
    std::replace(rest.begin(), rest.end(), ',', ' ');
    const auto parts = split_words(rest);
    if (parts.size() != 3)
      throw InputError(where(l) + "depot must be `//Depot is X, Y, Z`, got " + std::to_string(parts.size()) + " numbers");
    for (int k = 0; k < 3; ++k)
      if (!parse_double(parts[k], depot.v[k]))
        throw InputError(where(l) + "depot " + std::string(kFields[k]) + " = \"" + parts[k] + "\" is not a finite number");
    depot.line = l;
  }

  void row(const std::string& t, int l) {
    const auto parts = split_words(t);
    if (parts.size() != 5)
      throw InputError(where(l) + "expected 5 fields `x y z radius demand`, got " + std::to_string(parts.size()));
    Row r;
    r.line = l;
    for (int k = 0; k < 5; ++k)
      if (!parse_double(parts[k], r.v[k]))
        throw InputError(where(l) + "field " + kFields[k] + " = \"" + parts[k] + "\" is not a finite number");
    if (!(r.v[3] > 0)) throw InputError(where(l) + "radius = " + parts[3] + " is out of range: must be > 0");
    if (r.v[4] < 0) throw InputError(where(l) + "demand = " + parts[4] + " is out of range: must be >= 0");
    if (!rows.empty()) {
      if (r.v[3] != rows[0].v[3])
        throw InputError(where(l) + "radius = " + parts[3] + " differs from the radius on line " +
                         std::to_string(rows[0].line) + ": one service radius per instance is supported");
      if (r.v[2] != rows[0].v[2])
        throw InputError(where(l) + "z = " + parts[2] + " differs from z on line " + std::to_string(rows[0].line) +
                         ": only planar instances (one z) are supported");
    }
    rows.push_back(r);
    if (static_cast<int>(rows.size()) > kMaxGuCount)
      throw InputError(where(l) + "more than " + std::to_string(kMaxGuCount) + " rows");
  }

  std::string name_;
};

// The whole file's checks: rows, depot, one z, and the env's area bounds.
void check_complete(const Parser& p, const std::string& name, double d_max_m, double extent) {
  if (p.rows.empty()) throw InputError("instance " + name + ": no rows `x y z radius demand`");
  if (!p.depot.line) throw InputError("instance " + name + ": no depot: expected a comment line `//Depot is X, Y, Z`");
  if (p.depot.v[2] != p.rows[0].v[2])
    throw InputError(p.where(p.depot.line) + "depot z = " + std::to_string(p.depot.v[2]) + " differs from the rows' z = " +
                     std::to_string(p.rows[0].v[2]) + ": only planar instances are supported");
  // The same bounds as the env's area: D_m <= 1e6 m and at most 1e6 slots of d_max across it.
  if (!(extent <= 1e6))
    throw InputError("instance " + name + ": coordinates span " + std::to_string(extent) +
                     " m: must be at most 1e6 m (the env's D_m range)");
  if (extent / d_max_m > 1e6)
    throw InputError("instance " + name + ": span / d_max_m = " + std::to_string(extent / d_max_m) +
                     " is out of range: must be <= 1e6 slots across the area");
  if (!(p.rows[0].v[3] <= 1e6))
    throw InputError("instance " + name + ": radius = " + std::to_string(p.rows[0].v[3]) +
                     " is out of range: must be in (0, 1e6]");
}

// The scenario: coordinates shifted to the bounding box's corner.
CetspInstance build(const Parser& p, const std::string& name, double d_max_m) {
  const double* dep = p.depot.v;
  double lo_x = dep[0], lo_y = dep[1], hi_x = dep[0], hi_y = dep[1];
  for (const auto& r : p.rows) {
    lo_x = std::min(lo_x, r.v[0]);
    lo_y = std::min(lo_y, r.v[1]);
    hi_x = std::max(hi_x, r.v[0]);
    hi_y = std::max(hi_y, r.v[1]);
  }
  check_complete(p, name, d_max_m, std::max(hi_x - lo_x, hi_y - lo_y));
  CetspInstance inst;
  inst.name = name;
  inst.z = p.rows[0].v[2];
  inst.offset = {lo_x, lo_y};
  Scenario& s = inst.scenario;
  s.area_m = std::max({hi_x - lo_x, hi_y - lo_y, 1e-9});
  s.altitude_m = inst.z;
  s.start = {dep[0] - lo_x, dep[1] - lo_y};
  for (const auto& r : p.rows) s.gus.push_back({r.v[0] - lo_x, r.v[1] - lo_y});
  s.service_radius_m = s.reception_radius_m = p.rows[0].v[3];
  s.d_max_m = d_max_m;
  s.K_up = static_cast<int>(p.rows.size());
  s.closed_tour = false;
  s.seed = 0;
  return inst;
}

}  // namespace

CetspInstance parse_cetsp_instance(std::istream& in, const std::string& name, double d_max_m) {
  if (!(d_max_m > 0) || !std::isfinite(d_max_m))
    throw InputError("instance " + name + ": d_max_m must be a number > 0");
  Parser p(name);
  std::string raw;
  for (int l = 1; std::getline(in, raw); ++l) p.line(raw, l);
  return build(p, name, d_max_m);
}

CetspInstance load_cetsp_instance(const std::string& path, double d_max_m) {
  std::istringstream f(read_text_capped(path, "--instance"));  // util/files.hpp: bounded, no NUL bytes
  return parse_cetsp_instance(f, path, d_max_m);
}

}  // namespace uavvlc
