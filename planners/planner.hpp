#pragma once
// The common planner interface (in the spirit of OMPL's ompl::base::Planner): a planner is a
// small class with declared parameters and one `solve` that takes the scenario, a seed and a
// termination condition, and returns a path with a status. A planner never scores itself:
// bench/ replays the path in env/ (env/mission.hpp). docs/planners.md, "Adding a planner".
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "geom/geometry.hpp"
#include "util/params.hpp"
#include "env/scenario.hpp"

namespace uavvlc {

/// The planner's claim about its path, one meaning for every planner, about coverage only:
///   exact        the path completes the mission (every GU served; back at the start in
///                closed-tour mode), as replaying it in the mission simulator shows;
///   approximate  a path that does not complete the mission;
///   timeout      the termination condition cut planning short (the path is the best so far);
///   failed       no path.
/// Optimality, fallbacks and certificates go to PlanOutput::info, never into the status. The
/// bench scores every path by its own replay whatever the status says.
enum class PlanStatus { exact, approximate, timeout, failed };
inline constexpr const char* kPlanStatusNames[] = {"exact", "approximate", "timeout", "failed"};
std::string to_string(PlanStatus s);
/// The status named `name`; InputError naming `field` and the four names otherwise.
PlanStatus parse_plan_status(const std::string& name, const std::string& field);
/// The status of `path` by the rule above: timeout if `stopped`, failed if empty, else exact
/// or approximate as its replay completes the mission or not.
PlanStatus status_from_replay(const Scenario& sc, const Path& path, bool stopped);

/// Stops a planner early: the process-wide interrupt flag (set on Ctrl-C) and, if given, a
/// caller's own condition (as OMPL's PlannerTerminationCondition wraps a function). Planners
/// normally stop on their own iteration budgets, which keeps results deterministic; this is
/// the safety net.
class TerminationCondition {
 public:
  TerminationCondition() = default;
  explicit TerminationCondition(std::function<bool()> also) : also_(std::move(also)) {}
  bool operator()() const {  // true: stop now
    return interrupt_flag().load(std::memory_order_relaxed) || (also_ && also_());
  }
  static std::atomic<bool>& interrupt_flag();

 private:
  std::function<bool()> also_;
};

/// A declared parameter as bench_all lists, validates and records it (util/params.hpp):
/// Planner::declare_param fills it in; planners do not write one themselves.
using ParamSpec = ParamInfo;

/// Where a long-running planner keeps its progress, so that a stopped process can go on
/// (bench_all --checkpoint): a file path (the planner may also use PATH.* beside it) and how
/// often to write it. A planner that uses it writes its state there after at most `every_s`
/// seconds of planning, again every `every_s`, and when stopped; a later solve of the same
/// scenario, seed and parameters continues from it with the result of a run never stopped.
/// The caller removes the files once it has stored the result. Empty path: none (default).
struct ProgressFile {
  std::string path;
  double every_s = 0.0;
  // false: a fresh start; the file is written, never read (an earlier run's file is not this one's).
  bool resume = true;
  // What else the file must have been written for (e.g. a hash of the sweep's config): a
  // planner refuses a file whose context differs.
  std::string context;
};

/// What solve returns: the waypoints from the start position, the status, and extras that go
/// into the run's `info` in the JSON.
struct PlanOutput {
  PlanStatus status = PlanStatus::failed;
  Path path;
  nlohmann::json info = nlohmann::json::object();
};

/// The planner interface. Derive, declare parameters in the constructor, implement solve.
class Planner {
 public:
  Planner() = default;
  Planner(const Planner&) = delete;  // parameters are bound to this object's fields
  Planner& operator=(const Planner&) = delete;
  virtual ~Planner() = default;

  /// The registered name (planners/planners.def); the registry sets it, do not override.
  virtual std::string name() const { return name_; }
  /// Every parameter bound with declare_param, in declaration order.
  /// A copy: callers loop over make_planner(n)->declared_params(), whose planner is gone by then.
  std::vector<ParamSpec> declared_params() const { return table_.infos(); }
  /// Plans a path from s.start. Stop on own budgets; check stop() in long loops.
  virtual PlanOutput solve(const Scenario& s, std::uint64_t seed, const TerminationCondition& stop) = 0;

  /// Validates `overrides` against declared_params() (unknown key, wrong type, out of range ->
  /// InputError naming "planners.<name>.<key>"), then sets every bound field: the override where
  /// given, the default otherwise. Nothing changes when it throws.
  void set_params(const nlohmann::json& overrides);
  /// Every declared parameter with its value in force (defaults resolved).
  nlohmann::json params() const;
  /// Refuses (InputError naming "planners.<name>.<key>") parameter values in force that this
  /// planner could not run with on `gu_count` GUs, e.g. memory it would allocate up front.
  /// Called before a sweep starts with its largest GU count; by default nothing is refused.
  virtual void check_resources(int gu_count) const { (void)gu_count; }
  /// Where to keep progress during the next solve (see ProgressFile); planners that finish
  /// quickly ignore it.
  void set_progress_file(ProgressFile f) { progress_file_ = std::move(f); }
  const ProgressFile& progress_file() const { return progress_file_; }

 protected:
  /// Inclusive range of a number parameter.
  struct Range {
    double min, max;
  };
  // Declares a parameter bound to `field`: the field's type is the parameter's type, its current
  // value the default. Call in the constructor, once per parameter; `unit` is listed beside it.
  void declare_param(std::string name, double& field, Range range, std::string help, std::string unit = "");
  void declare_param(std::string name, int& field, Range range, std::string help, std::string unit = "");
  void declare_param(std::string name, bool& field, std::string help);
  void declare_param(std::string name, std::string& field, std::vector<std::string> choices, std::string help);
  // An enum field declared as a string choice: {{"name", Enum::value}, ...}.
  template <class E>
    requires std::is_enum_v<E>
  void declare_param(std::string name, E& field, std::vector<std::pair<std::string, E>> choices, std::string help) {
    table_.add(std::move(name), field, std::move(choices), std::move(help));
  }

  // Declares every parameter of `inner` as this planner's own (same names, types, ranges and
  // help); set_params writes their values in force into `values`, ready for
  // inner.set_params(values). For a planner built around another (planners/hybrid/).
  void declare_params_of(const Planner& inner, nlohmann::json& values);

 private:
  friend std::unique_ptr<Planner> make_planner(const std::string& name);

  ParamTable table_;  // every declared parameter, bound to this object's fields
  nlohmann::json overrides_ = nlohmann::json::object();
  std::string name_;
  ProgressFile progress_file_;
};

}  // namespace uavvlc
