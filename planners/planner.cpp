#include "planners/planner.hpp"

#include "util/errors.hpp"

namespace uavvlc {

std::string to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::exact: return "exact";
    case PlanStatus::approximate: return "approximate";
    case PlanStatus::timeout: return "timeout";
    case PlanStatus::failed: return "failed";
  }
  return "failed";
}

TerminationCondition::TerminationCondition(double wall_limit_s)
    : deadline_(std::chrono::steady_clock::now() +
                std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                    std::chrono::duration<double>(wall_limit_s > 0 ? wall_limit_s : 0.0))),
      has_deadline_(wall_limit_s > 0) {}

bool TerminationCondition::operator()() const {
  if (interrupt_flag().load(std::memory_order_relaxed)) return true;
  return has_deadline_ && std::chrono::steady_clock::now() >= deadline_;
}

std::atomic<bool>& TerminationCondition::interrupt_flag() {
  static std::atomic<bool> flag{false};
  return flag;
}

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
