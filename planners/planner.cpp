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

void Planner::declare_param(std::string name, double& field, Range range, std::string help, std::string unit) {
  table_.add(std::move(name), field, {range.min, range.max}, std::move(help), std::move(unit));
}

void Planner::declare_param(std::string name, int& field, Range range, std::string help, std::string unit) {
  table_.add(std::move(name), field, {range.min, range.max}, std::move(help), std::move(unit));
}

void Planner::declare_param(std::string name, bool& field, std::string help) {
  table_.add(std::move(name), field, std::move(help));
}

void Planner::declare_param(std::string name, std::string& field, std::vector<std::string> choices,
                            std::string help) {
  table_.add(std::move(name), field, std::move(choices), std::move(help));
}

void Planner::declare_params_of(const Planner& inner, nlohmann::json& values) {
  values = nlohmann::json::object();
  for (const auto& info : inner.declared_params())
    table_.add(
        info, [&values, key = info.name](const nlohmann::json& v) { values[key] = v; },
        [&values, key = info.name] { return values.contains(key) ? values.at(key) : nlohmann::json(); });
}

void Planner::set_params(const nlohmann::json& overrides) {
  // Checked in full before any field is written: nothing changes when it throws.
  table_.reset(overrides, "planners." + name(), "a parameter of " + name());
  overrides_ = overrides;
}

// The defaults with the overrides as given on top (not the fields read back), so that the
// recorded config keeps each value exactly as it was written.
nlohmann::json Planner::params() const {
  nlohmann::json out = table_.defaults();
  for (const auto& [k, v] : overrides_.items()) out[k] = v;
  return out;
}

}  // namespace uavvlc
