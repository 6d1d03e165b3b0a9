#pragma once
// The common planner interface (in the spirit of OMPL's ompl::base::Planner):
// a planner is a small class with declared parameters and one `solve` that takes
// the scenario, a seed and a termination condition, and returns a path with a
// status. A planner never scores itself: bench/ replays the path in env/.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "env/geometry.hpp"
#include "env/scenario.hpp"

namespace uavvlc {

enum class PlanStatus { exact, approximate, timeout, failed };
std::string to_string(PlanStatus s);

// Stops a planner early: a wall-clock limit (0 = none) and the process-wide
// interrupt flag (set on Ctrl-C). Planners normally stop on their own iteration
// budgets, which keeps results deterministic; this is the safety net.
class TerminationCondition {
 public:
  explicit TerminationCondition(double wall_limit_s = 0.0);
  bool operator()() const;  // true: stop now
  static std::atomic<bool>& interrupt_flag();

 private:
  std::chrono::steady_clock::time_point deadline_;
  bool has_deadline_;
};

// A declared parameter: name, default, allowed range (numbers) or choices (strings).
struct ParamSpec {
  std::string name;
  nlohmann::json default_value;  // its type is the parameter's type (integer, number, boolean, string)
  double min = 0.0, max = 0.0;   // inclusive range for numbers
  std::vector<std::string> choices;  // allowed values for strings
  std::string help;
};

struct PlanOutput {
  PlanStatus status = PlanStatus::failed;
  Path path;               // waypoints from the start position
  nlohmann::json info = nlohmann::json::object();  // planner-specific extras for the JSON run
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  virtual std::vector<ParamSpec> declared_params() const { return {}; }
  virtual PlanOutput solve(const Scenario& s, std::uint64_t seed, const TerminationCondition& stop) = 0;

  // Validates `overrides` against declared_params() (unknown key, wrong type, out of
  // range -> InputError naming "planners.<name>.<key>") and stores the resolved set.
  void set_params(const nlohmann::json& overrides);
  // Every declared parameter with its value in force (defaults resolved).
  nlohmann::json params() const;

 protected:
  template <class T>
  T param(const std::string& key) const {
    return params().at(key).get<T>();
  }

 private:
  nlohmann::json overrides_ = nlohmann::json::object();
};

}  // namespace uavvlc
