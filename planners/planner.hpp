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
#include "env/scenario.hpp"

namespace uavvlc {

/// The planner's own claim about its path (the replay decides what the path achieves):
/// exact = guaranteed to serve every GU (e.g. scan, by construction); approximate = a
/// heuristic or fallback path, the usual status of a heuristic; timeout = cut short by the
/// termination condition; failed = no path.
enum class PlanStatus { exact, approximate, timeout, failed };
std::string to_string(PlanStatus s);

/// Stops a planner early: a wall-clock limit (0 = none) and the process-wide interrupt flag
/// (set on Ctrl-C). Planners normally stop on their own iteration budgets, which keeps results
/// deterministic; this is the safety net.
class TerminationCondition {
 public:
  explicit TerminationCondition(double wall_limit_s = 0.0);
  bool operator()() const;  // true: stop now
  static std::atomic<bool>& interrupt_flag();

 private:
  std::chrono::steady_clock::time_point deadline_;
  bool has_deadline_;
};

/// A declared parameter as bench_all lists, validates and records it: its name, its default
/// (whose JSON type is the parameter's type), the inclusive range of a number, the choices of a
/// string. Planner::declare_param fills it in; planners do not write one themselves.
struct ParamSpec {
  std::string name;
  nlohmann::json default_value;
  double min = 0.0, max = 0.0;
  std::vector<std::string> choices;
  std::string help;
};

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
  std::vector<ParamSpec> declared_params() const;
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
  // value the default. Call in the constructor, once per parameter.
  void declare_param(std::string name, double& field, Range range, std::string help);
  void declare_param(std::string name, int& field, Range range, std::string help);
  void declare_param(std::string name, bool& field, std::string help);
  void declare_param(std::string name, std::string& field, std::vector<std::string> choices, std::string help);
  // An enum field declared as a string choice: {{"name", Enum::value}, ...}.
  template <class E>
    requires std::is_enum_v<E>
  void declare_param(std::string name, E& field, std::vector<std::pair<std::string, E>> choices, std::string help) {
    ParamSpec spec{std::move(name), nlohmann::json(), 0.0, 0.0, {}, std::move(help)};
    for (const auto& [text, value] : choices) {
      spec.choices.push_back(text);
      if (value == field) spec.default_value = text;
    }
    bind(std::move(spec), [&field, choices](const nlohmann::json& v) {
      for (const auto& [text, value] : choices)
        if (v.get<std::string>() == text) field = value;
    });
  }

  // Declares every parameter of `inner` as this planner's own (same names, types, ranges and
  // help); set_params writes their values in force into `values`, ready for
  // inner.set_params(values). For a planner built around another (planners/hybrid/).
  void declare_params_of(const Planner& inner, nlohmann::json& values);

 private:
  friend std::unique_ptr<Planner> make_planner(const std::string& name);
  struct Binding {
    ParamSpec spec;
    std::function<void(const nlohmann::json&)> assign;  // writes a validated value into the field
  };
  void bind(ParamSpec spec, std::function<void(const nlohmann::json&)> assign);
  void check(const ParamSpec& spec, const nlohmann::json& value) const;

  std::vector<Binding> bindings_;
  nlohmann::json overrides_ = nlohmann::json::object();
  std::string name_;
  ProgressFile progress_file_;
};

// The allocators of the registered planners, one per line of planners/planners.def.
#define UAVVLC_PLANNER(id) std::unique_ptr<Planner> make_##id();
#include "planners/planners.def"
#undef UAVVLC_PLANNER

}  // namespace uavvlc

// Defines the allocator of planner `id` (listed as UAVVLC_PLANNER(id) in planners.def):
//   UAVVLC_PLANNER_ALLOCATOR(my_planner) { return std::make_unique<MyPlanner>(); }
// Write it at global scope or directly in namespace uavvlc. Inside an anonymous (or any other)
// namespace it does not compile ("... not in a namespace surrounding 'uavvlc'"); without its
// planners.def line neither ("... should have been declared inside 'uavvlc'").
#define UAVVLC_PLANNER_ALLOCATOR(id) std::unique_ptr<::uavvlc::Planner> uavvlc::make_##id()
