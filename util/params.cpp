#include "util/params.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "util/errors.hpp"

namespace uavvlc {
namespace {

// An integer's ends as integers ("[0, 1000]"), a number's as JSON writes them ("[0.0, 2.0]").
std::string end_text(const ParamInfo& p, double v) {
  if (p.type == ParamType::integer) return std::to_string(static_cast<long long>(v));
  return nlohmann::json(v).dump();
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

void check_number(const ParamInfo& p, const nlohmann::json& v, const std::string& key) {
  const bool is_int = p.type == ParamType::integer;
  if (!v.is_number() || (is_int && !v.is_number_integer()))
    throw InputError(key + " has the wrong type (" + v.type_name() + "): must be " + range_text(p));
  const double x = v.get<double>();
  const auto& b = p.bounds;
  const bool ok = std::isfinite(x) && (b.lo_open ? x > b.lo : x >= b.lo) && (b.hi_open ? x < b.hi : x <= b.hi);
  // JSON writes NaN and infinities as null: name them as they are.
  const std::string shown = std::isfinite(x) ? v.dump() : std::isnan(x) ? "nan" : x > 0 ? "inf" : "-inf";
  if (!ok)
    throw InputError(key + " = " + shown + " is out of range: must be " + range_text(p) +
                     (p.unit.empty() ? "" : " (" + p.unit + ")"));
}

}  // namespace

std::string to_string(ParamType t) {
  switch (t) {
    case ParamType::number: return "number";
    case ParamType::integer: return "integer";
    case ParamType::boolean: return "boolean";
    case ParamType::string: return "string";
  }
  return "number";
}

std::string allowed_text(const ParamInfo& p) {
  switch (p.type) {
    case ParamType::boolean: return "true or false";
    case ParamType::string: return p.choices.empty() ? "any string" : join(p.choices);
    default:
      return std::string(p.bounds.lo_open ? "(" : "[") + end_text(p, p.bounds.lo) + ", " + end_text(p, p.bounds.hi) +
             (p.bounds.hi_open ? ")" : "]");
  }
}

std::string range_text(const ParamInfo& p) {
  switch (p.type) {
    case ParamType::integer: return "an integer in " + allowed_text(p);
    case ParamType::number: return "a number in " + allowed_text(p);
    case ParamType::boolean: return "true or false";
    case ParamType::string: return p.choices.empty() ? "a string" : "one of: " + allowed_text(p);
  }
  return "";
}

void check_value(const ParamInfo& p, const nlohmann::json& v, const std::string& key) {
  switch (p.type) {
    case ParamType::boolean:
      if (!v.is_boolean()) throw InputError(key + " has the wrong type: must be true or false");
      return;
    case ParamType::string: {
      bool ok = v.is_string();
      if (ok && !p.choices.empty())
        ok = std::find(p.choices.begin(), p.choices.end(), v.get<std::string>()) != p.choices.end();
      if (!ok) throw InputError(key + (p.choices.empty() ? " has the wrong type: must be a string" : " must be " + range_text(p)));
      return;
    }
    default: check_number(p, v, key);
  }
}

void to_json(nlohmann::json& j, const ParamInfo& p) {
  j = {{"name", p.name}, {"type", to_string(p.type)}, {"unit", p.unit}, {"default", p.default_value},
       {"meaning", p.meaning}};
  if (p.type == ParamType::number || p.type == ParamType::integer) {
    j["range"] = p.type == ParamType::integer
                     ? nlohmann::json{static_cast<long long>(p.bounds.lo), static_cast<long long>(p.bounds.hi)}
                     : nlohmann::json{p.bounds.lo, p.bounds.hi};
    if (p.bounds.lo_open) j["lo_open"] = true;
    if (p.bounds.hi_open) j["hi_open"] = true;
  } else if (p.type == ParamType::string && !p.choices.empty()) {
    j["choices"] = p.choices;
  }
}

std::optional<std::string> suggest_key(const std::string& asked, const std::vector<std::string>& known) {
  for (const auto& k : known)  // a prefix left out: "scan.margin" for "planners.scan.margin"
    if (k.size() > asked.size() && k.compare(k.size() - asked.size(), asked.size(), asked) == 0 &&
        k[k.size() - asked.size() - 1] == '.')
      return k;
  std::optional<std::string> best;
  int starting = 0;  // a key cut short: "C_th" for "C_th_bps_hz", when only one key starts so
  for (const auto& k : known)
    if (!asked.empty() && k.size() > asked.size() && k.compare(0, asked.size(), asked) == 0) best = k, ++starting;
  if (starting == 1) return best;
  best.reset();
  std::size_t best_d = std::max<std::size_t>(2, asked.size() / 4) + 1;
  for (const auto& k : known) {
    const std::size_t d = edit_distance(asked, k);
    if (d < best_d) best = k, best_d = d;
  }
  return best;
}

void ParamTable::add(std::string name, double& field, ParamBounds b, std::string meaning, std::string unit) {
  add({std::move(name), ParamType::number, b, {}, field, std::move(unit), std::move(meaning)},
      [&field](const nlohmann::json& v) { field = v.get<double>(); }, [&field] { return nlohmann::json(field); });
}

void ParamTable::add(std::string name, int& field, ParamBounds b, std::string meaning, std::string unit) {
  add({std::move(name), ParamType::integer, b, {}, field, std::move(unit), std::move(meaning)},
      [&field](const nlohmann::json& v) { field = static_cast<int>(v.get<std::int64_t>()); },
      [&field] { return nlohmann::json(field); });
}

void ParamTable::add(std::string name, long& field, ParamBounds b, std::string meaning, std::string unit) {
  add({std::move(name), ParamType::integer, b, {}, field, std::move(unit), std::move(meaning)},
      [&field](const nlohmann::json& v) { field = static_cast<long>(v.get<std::int64_t>()); },
      [&field] { return nlohmann::json(field); });
}

void ParamTable::add(std::string name, bool& field, std::string meaning) {
  add({std::move(name), ParamType::boolean, {}, {}, field, "", std::move(meaning)},
      [&field](const nlohmann::json& v) { field = v.get<bool>(); }, [&field] { return nlohmann::json(field); });
}

void ParamTable::add(std::string name, std::string& field, std::vector<std::string> choices, std::string meaning) {
  add({std::move(name), ParamType::string, {}, std::move(choices), field, "", std::move(meaning)},
      [&field](const nlohmann::json& v) { field = v.get<std::string>(); }, [&field] { return nlohmann::json(field); });
}

void ParamTable::add(ParamInfo info, Setter set, Getter get) {
  infos_.push_back(std::move(info));
  setters_.push_back(std::move(set));
  getters_.push_back(std::move(get));
}

const ParamInfo* ParamTable::find(const std::string& name) const {
  for (const auto& p : infos_)
    if (p.name == name) return &p;
  return nullptr;
}

std::vector<std::string> ParamTable::names() const {
  std::vector<std::string> out;
  for (const auto& p : infos_) out.push_back(p.name);
  return out;
}

void ParamTable::check(const nlohmann::json& patch, const std::string& where, const std::string& unknown_phrase) const {
  if (!patch.is_object()) throw InputError(where + " must be a JSON object of parameters");
  for (const auto& [key, value] : patch.items()) {
    const ParamInfo* p = find(key);
    if (!p) {
      const auto known = names();
      const auto near = suggest_key(key, known);
      throw InputError(where + "." + key + " is not " + unknown_phrase + "; known: " +
                       (known.empty() ? "(none)" : join(known)) + (near ? "; did you mean " + where + "." + *near + "?" : ""));
    }
    check_value(*p, value, where + "." + key);
  }
}

void ParamTable::assign(const nlohmann::json& patch, const std::string& where, const std::string& unknown_phrase) const {
  check(patch, where, unknown_phrase);
  for (std::size_t i = 0; i < infos_.size(); ++i)
    if (patch.contains(infos_[i].name)) setters_[i](patch.at(infos_[i].name));
}

void ParamTable::reset(const nlohmann::json& patch, const std::string& where, const std::string& unknown_phrase) const {
  check(patch, where, unknown_phrase);
  for (std::size_t i = 0; i < infos_.size(); ++i)
    setters_[i](patch.contains(infos_[i].name) ? patch.at(infos_[i].name) : infos_[i].default_value);
}

nlohmann::json ParamTable::values() const {
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t i = 0; i < infos_.size(); ++i) out[infos_[i].name] = getters_[i]();
  return out;
}

nlohmann::json ParamTable::defaults() const {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& p : infos_) out[p.name] = p.default_value;
  return out;
}

}  // namespace uavvlc
