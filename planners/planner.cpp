#include "planners/planner.hpp"

#include <cmath>

#include "env/mission.hpp"
#include "util/errors.hpp"
#include "util/interrupt.hpp"

namespace uavvlc {

std::string to_string(PlanStatus s) { return kPlanStatusNames[static_cast<int>(s)]; }

PlanStatus parse_plan_status(const std::string& name, const std::string& field) {
  for (int k = 0; k < 4; ++k)
    if (name == kPlanStatusNames[k]) return static_cast<PlanStatus>(k);
  throw InputError(field + " = \"" + name + "\": must be one of exact, approximate, timeout, failed");
}

PlanStatus status_from_replay(const Scenario& sc, const Path& path, bool stopped) {
  if (stopped) return PlanStatus::timeout;
  if (path.empty()) return PlanStatus::failed;
  return replay(sc, path).complete ? PlanStatus::exact : PlanStatus::approximate;
}

std::atomic<bool>& TerminationCondition::interrupt_flag() { return uavvlc::interrupt_flag(); }

void Planner::declare_param(std::string name, double& field, Range range, std::string help) {
  bind({std::move(name), field, range.min, range.max, {}, std::move(help)},
       [&field](const nlohmann::json& v) { field = v.get<double>(); });
}

void Planner::declare_param(std::string name, int& field, Range range, std::string help) {
  bind({std::move(name), field, range.min, range.max, {}, std::move(help)},
       [&field](const nlohmann::json& v) { field = v.get<int>(); });
}

void Planner::declare_param(std::string name, bool& field, std::string help) {
  bind({std::move(name), field, 0.0, 0.0, {}, std::move(help)},
       [&field](const nlohmann::json& v) { field = v.get<bool>(); });
}

void Planner::declare_param(std::string name, std::string& field, std::vector<std::string> choices,
                            std::string help) {
  bind({std::move(name), field, 0.0, 0.0, std::move(choices), std::move(help)},
       [&field](const nlohmann::json& v) { field = v.get<std::string>(); });
}

void Planner::bind(ParamSpec spec, std::function<void(const nlohmann::json&)> assign) {
  bindings_.push_back({std::move(spec), std::move(assign)});
}

void Planner::declare_params_of(const Planner& inner, nlohmann::json& values) {
  values = nlohmann::json::object();
  for (const auto& b : inner.bindings_)
    bind(b.spec, [&values, key = b.spec.name](const nlohmann::json& v) { values[key] = v; });
}

std::vector<ParamSpec> Planner::declared_params() const {
  std::vector<ParamSpec> out;
  for (const auto& b : bindings_) out.push_back(b.spec);
  return out;
}

// Throws InputError unless `value` has the spec's type and lies in its range or choices.
void Planner::check(const ParamSpec& spec, const nlohmann::json& value) const {
  const auto& d = spec.default_value;
  const std::string field = "planners." + name() + "." + spec.name;
  if (d.is_boolean()) {
    if (!value.is_boolean()) throw InputError(field + " has the wrong type: must be true or false");
  } else if (d.is_string()) {
    bool ok = value.is_string();
    if (ok && !spec.choices.empty()) {
      ok = false;
      for (const auto& c : spec.choices) ok = ok || value.get<std::string>() == c;
    }
    if (!ok) {
      std::string cs;
      for (const auto& c : spec.choices) cs += (cs.empty() ? "" : ", ") + c;
      throw InputError(field + " must be one of: " + cs);
    }
  } else {
    const bool is_int = d.is_number_integer();
    const auto range = std::string(is_int ? "an integer" : "a number") + " in [" + nlohmann::json(spec.min).dump() +
                       ", " + nlohmann::json(spec.max).dump() + "]";
    if (!value.is_number() || (is_int && !value.is_number_integer()))
      throw InputError(field + " has the wrong type (" + value.type_name() + "): must be " + range);
    const double v = value.get<double>();
    if (!std::isfinite(v) || v < spec.min || v > spec.max)
      throw InputError(field + " = " + value.dump() + " is out of range: must be " + range);
  }
}

void Planner::set_params(const nlohmann::json& overrides) {
  const std::string where = "planners." + name();
  if (!overrides.is_object()) throw InputError(where + " must be a JSON object of parameters");
  const auto specs = declared_params();
  for (const auto& [key, value] : overrides.items()) {
    const ParamSpec* spec = nullptr;
    for (const auto& s : specs)
      if (s.name == key) spec = &s;
    if (!spec) {
      std::string known;
      for (const auto& s : specs) known += (known.empty() ? "" : ", ") + s.name;
      throw InputError(where + "." + key + " is not a parameter of " + name() +
                       "; known: " + (known.empty() ? "(none)" : known));
    }
    check(*spec, value);
  }
  overrides_ = overrides;
  for (const auto& b : bindings_)
    b.assign(overrides_.contains(b.spec.name) ? overrides_.at(b.spec.name) : b.spec.default_value);
}

nlohmann::json Planner::params() const {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& s : declared_params()) out[s.name] = s.default_value;
  for (const auto& [k, v] : overrides_.items()) out[k] = v;
  return out;
}

}  // namespace uavvlc
