#include "bench/lib/catalog.hpp"

#include <algorithm>
#include <sstream>

#include "bench/lib/config.hpp"
#include "env/params.hpp"
#include "planners/registry.hpp"
#include "util/errors.hpp"

namespace uavvlc {
namespace {

// A float default (lr = 3e-4f) as its shortest decimal, like the config records it.
nlohmann::json shown_default(const ParamInfo& p) { return as_written(p.default_value); }

std::string default_text(const ParamInfo& p) {
  const auto d = shown_default(p);
  return d.is_string() ? d.get<std::string>() : d.dump();
}

nlohmann::json entries(const std::vector<ParamInfo>& infos, const std::string& prefix = "") {
  nlohmann::json out = nlohmann::json::array();
  for (auto p : infos) {
    p.name = prefix + p.name;
    p.default_value = shown_default(p);
    out.push_back(p);
  }
  return out;
}

std::vector<ParamInfo> config_infos() {
  BenchConfig c;
  return bench_param_table(c).infos();
}

std::vector<ParamInfo> sweep_infos() {
  SweepSpec s;
  return sweep_param_table(s).infos();
}

// Rows of left-aligned columns, two spaces apart, the last column unpadded.
std::string aligned(const std::vector<std::vector<std::string>>& rows, const std::string& indent) {
  std::vector<std::size_t> width;
  for (const auto& r : rows)
    for (std::size_t k = 0; k < r.size(); ++k) {
      if (width.size() <= k) width.push_back(0);
      width[k] = std::max(width[k], r[k].size());
    }
  std::ostringstream o;
  for (const auto& r : rows) {
    o << indent;
    for (std::size_t k = 0; k < r.size(); ++k)
      o << r[k] << (k + 1 < r.size() ? std::string(width[k] - r[k].size() + 2, ' ') : "\n");
  }
  return o.str();
}

std::string md_cell(std::string s) {
  std::string out;
  for (char ch : s) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

const char* const kMdHeader =
    "| key | type | unit | range or choices | default | meaning |\n| --- | --- | --- | --- | --- | --- |\n";

std::string md_rows(const std::vector<ParamInfo>& infos, const std::string& prefix = "") {
  std::ostringstream o;
  for (const auto& p : infos)
    o << "| `" << prefix << p.name << "` | " << to_string(p.type) << " | " << md_cell(p.unit.empty() ? "-" : p.unit)
      << " | " << md_cell(allowed_text(p)) << " | " << md_cell(default_text(p)) << " | " << md_cell(p.meaning)
      << " |\n";
  return o.str();
}

}  // namespace

nlohmann::json planners_listing_json() {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& n : planner_names()) out[n] = entries(make_planner(n)->declared_params());
  return out;
}

nlohmann::json param_catalog() {
  return {{"env", entries(env_param_infos())},
          {"config", entries(config_infos())},
          {"sweep", entries(sweep_infos())},
          {"planners", planners_listing_json()}};
}

std::string planners_listing() {
  std::ostringstream o;
  for (const auto& n : planner_names()) {
    o << n << "\n";
    std::vector<std::vector<std::string>> rows;
    for (const auto& p : make_planner(n)->declared_params())
      rows.push_back({p.name, to_string(p.type), allowed_text(p), "default " + default_text(p),
                      p.unit.empty() ? "-" : p.unit, p.meaning});
    o << aligned(rows, "  ");
  }
  return o.str();
}

std::string env_help_text() {
  std::vector<std::vector<std::string>> rows;
  for (const auto& p : env_param_infos())
    rows.push_back({p.name, p.unit, allowed_text(p), "default " + default_text(p), p.meaning});
  return aligned(rows, "  ");
}

std::string params_markdown() {
  std::ostringstream o;
  o << "### The environment (`env`)\n\n"
    << "`--set env.KEY=VALUE` or the `env` object of a `--config` file; the defaults are the preset "
       "paper-calibrated.\n\n"
    << kMdHeader << md_rows(env_param_infos()) << "\n### bench_all's keys\n\n"
    << "`--set KEY=VALUE` or the top level of a `--config` file (`sweep.planners`, `sweep.gu_counts` and "
       "`sweep.altitudes` are lists: `--planners`, `--gu-counts`, `--altitudes`).\n\n"
    << kMdHeader << md_rows(config_infos()) << md_rows(sweep_infos(), "sweep.") << "\n### The planners\n\n"
    << "`--set planners.NAME.KEY=VALUE` or the `planners` object of a `--config` file "
       "([planners.md](planners.md)).\n";
  for (const auto& n : planner_names()) o << "\n#### `" << n << "`\n\n" << kMdHeader << md_rows(make_planner(n)->declared_params());
  return o.str();
}

std::string marked_params_block(const std::string& doc) {
  const auto b = doc.find(kParamsBegin), e = doc.find(kParamsEnd);
  if (b == std::string::npos || e == std::string::npos || e < b) return "";
  const auto start = b + std::string(kParamsBegin).size() + 1;  // after the marker's line end
  return start <= e ? doc.substr(start, e - start) : "";
}

std::string with_params_markdown(const std::string& doc) {
  const auto b = doc.find(kParamsBegin), e = doc.find(kParamsEnd);
  if (b == std::string::npos || e == std::string::npos || e < b)
    throw InputError(std::string("--write-params-md: the file lacks the markers \"") + kParamsBegin + "\" and \"" +
                     kParamsEnd + "\"");
  const auto start = b + std::string(kParamsBegin).size();
  return doc.substr(0, start) + "\n" + params_markdown() + doc.substr(e);
}

}  // namespace uavvlc
