// Every registered planner, as a new planner meets it: its name, a few small scenarios
// replayed by the judge (every GU served, or served_all = false said honestly), one seed one
// path, bench_all --list-planners; and the typed parameter binding of the interface.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "bench/lib/config.hpp"
#include "bench/lib/run_check.hpp"
#include "bench/lib/sweep.hpp"
#include "cli_util.hpp"
#include "env/channel.hpp"
#include "util/errors.hpp"
#include "env/mission.hpp"
#include "planners/registry.hpp"
#include "planners/td3/td3_planner.hpp"

using namespace uavvlc;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {

// Tiny budgets for the planners that learn or iterate, set only where declared, so that
// a planner registered tomorrow is run with its own defaults otherwise.
nlohmann::json tiny_budget(const Planner& p) {
  const nlohmann::json tiny = {{"episodes", 3},   {"step_cap", 120}, {"learning_starts", 100}, {"warmup", 100},
                               {"batch", 32},     {"hidden", "16,16"}, {"progress", false},     {"iterations", 30}};
  nlohmann::json out = nlohmann::json::object();
  for (const auto& s : p.declared_params())
    if (tiny.contains(s.name)) out[s.name] = tiny.at(s.name);
  return out;
}

bool learns(const Planner& p) {
  for (const auto& s : p.declared_params())
    if (s.name == "episodes") return true;
  return false;
}

// Small scenarios: one GU, a few, and more GUs with K_up = 2.
std::vector<Scenario> small_scenarios() {
  const Channel ch(preset("paper-calibrated"));
  EnvParams two = preset("paper-calibrated");
  two.K_up = 2;
  const Channel ch2(two);
  return {make_scenario(ch, 1, ch.optimal_altitude(), 1), make_scenario(ch, 4, ch.optimal_altitude(), 2),
          make_scenario(ch2, 7, ch2.optimal_altitude(), 3)};
}

}  // namespace

// The registry holds exactly the planners of planners/planners.def, written out here so that a
// planner lost from (or added to) the registry without its tests and docs is noticed.
TEST(PlannerRegistry, HoldsExactlyTheListedPlanners) {
  auto names = planner_names();
  std::sort(names.begin(), names.end());
  const std::vector<std::string> listed = {"aco-route", "aco-rrt", "aco-rrt-raw", "cetsp", "greedy-rrt", "greedy-rrt-raw",
                                           "scan", "td3", "td3-large", "td3-paper", "td3-plain", "td3-route"};
  EXPECT_EQ(names, listed);
  for (const auto& n : names) EXPECT_EQ(make_planner(n)->name(), n);
}

TEST(PlannerRegistry, HyphenatedNamesComeFromTheirDefIdentifiers) {
  const auto names = planner_names();
  for (const char* n : {"greedy-rrt", "aco-rrt", "td3-plain"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  for (const auto& n : names) EXPECT_EQ(n.find('_'), std::string::npos) << n;
}

TEST(PlannerRegistry, EveryTd3VariantIsRegistered) {
  const auto names = planner_names();
  for (const auto& n : td3_planner_names()) EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
}

TEST(PlannerRegistry, UnknownPlannerErrorNamesTheKnownOnes) {
  EXPECT_THAT([] { make_planner("bogus"); }, ThrowsMessage<InputError>(HasSubstr("must be one of aco-route, aco-rrt")));
}

// The one meaning of a status (planners/planner.hpp): exact if and only if the judge's replay
// completes the mission, in open-path and closed-tour mode alike.
TEST(PlannerRegistry, EveryPlannerServesEveryGuOrSaysItDidNot) {
  BenchConfig cfg;
  cfg.lower_bound = false;
  std::vector<Scenario> scenarios = small_scenarios();
  for (Scenario sc : small_scenarios()) {
    sc.closed_tour = true;
    scenarios.push_back(sc);
  }
  for (const auto& n : planner_names()) {
    cfg.planners[n] = tiny_budget(*make_planner(n));
    const bool learner = learns(*make_planner(n));
    for (const Scenario& sc : scenarios) {
      SCOPED_TRACE(n + " I=" + std::to_string(sc.gu_count()) + (sc.closed_tour ? " closed" : " open"));
      const RunRecord r = run_scenario(cfg, sc, {n, sc.gu_count(), sc.altitude_m, 1});
      const nlohmann::json j = to_json(r, false);
      ASSERT_FALSE(r.replay.flown.empty());
      EXPECT_EQ(r.replay.flown.front(), sc.start);
      EXPECT_EQ(j.at("served_all").get<bool>(), j.at("served_count").get<int>() == sc.gu_count());
      EXPECT_EQ(j.at("status") == "exact", r.replay.complete) << j.at("status");
      EXPECT_NE(j.at("status"), "timeout");  // nothing stopped it
      EXPECT_NE(j.at("status"), "failed");   // it gave a path
      // The run as a document stores it passes the read-back checks (served_order: served_count
      // distinct GUs, served_all consistent, distances finite and >= 0), and the judge's count of
      // served GUs agrees with its own service events.
      EXPECT_NO_THROW(check_run(j, n));
      EXPECT_EQ(static_cast<int>(r.replay.served_order.size()), r.replay.served_count);
      // Heuristics and the reference serve every GU of these easy layouts; learning planners
      // on a 3-episode budget need not, but then say so.
      if (!learner) {
        EXPECT_TRUE(j.at("served_all").get<bool>());
      }
      EXPECT_LE(r.replay.max_slot_m, sc.d_max_m + 1e-9);
    }
  }
}

TEST(PlannerRegistry, EveryPlannerGivesTheSamePathForTheSameSeed) {
  const Scenario sc = small_scenarios()[1];
  for (const auto& n : planner_names()) {
    auto a = make_planner(n), b = make_planner(n);
    a->set_params(tiny_budget(*a));
    b->set_params(tiny_budget(*b));
    EXPECT_EQ(a->solve(sc, 11, TerminationCondition()).path, b->solve(sc, 11, TerminationCondition()).path) << n;
  }
}

TEST(PlannerRegistry, ListPlannersPrintsEveryPlannerAndParameter) {
  const auto r = uavvlc::testing::run_bench_all("--list-planners");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const auto& n : planner_names()) {
    EXPECT_THAT(r.output, HasSubstr(n));
    for (const auto& s : make_planner(n)->declared_params()) EXPECT_THAT(r.output, HasSubstr(s.name)) << n;
  }
}

namespace {
enum class Shape { round, square };

// A planner declaring one parameter of every kind, bound to its fields.
class Probe final : public Planner {
 public:
  Probe() {
    declare_param("width", width, {0.0, 2.0}, "a number");
    declare_param("count", count, {1, 5}, "an integer");
    declare_param("flag", flag, "a boolean");
    declare_param("mode", mode, {"a", "b"}, "a string choice");
    declare_param("shape", shape, {{"round", Shape::round}, {"square", Shape::square}}, "an enum choice");
  }
  std::string name() const override { return "probe"; }
  PlanOutput solve(const Scenario&, std::uint64_t, const TerminationCondition&) override { return {}; }

  double width = 0.5;
  int count = 0;  // an integer default of 0 is still an integer parameter
  bool flag = false;
  std::string mode = "a";
  Shape shape = Shape::square;
};
}  // namespace

TEST(PlannerParams, DeclaredTypesComeFromTheBoundFields) {
  const Probe p;
  const auto all = p.params();
  EXPECT_TRUE(all.at("width").is_number_float());
  EXPECT_TRUE(all.at("count").is_number_integer());
  EXPECT_TRUE(all.at("flag").is_boolean());
  EXPECT_EQ(all.at("mode"), "a");
  EXPECT_EQ(all.at("shape"), "square");
}

TEST(PlannerParams, SetParamsWritesTheFieldsAndResetsTheRest) {
  Probe p;
  p.set_params({{"width", 1.5}, {"count", 3}, {"flag", true}, {"mode", "b"}, {"shape", "round"}});
  EXPECT_EQ(p.width, 1.5);
  EXPECT_EQ(p.count, 3);
  EXPECT_TRUE(p.flag);
  EXPECT_EQ(p.mode, "b");
  EXPECT_EQ(p.shape, Shape::round);
  EXPECT_EQ(p.params().at("count"), 3);
  p.set_params({{"count", 2}});  // a new set: everything else back to its default
  EXPECT_EQ(p.width, 0.5);
  EXPECT_FALSE(p.flag);
  EXPECT_EQ(p.shape, Shape::square);
}

TEST(PlannerParams, BadValuesNameTheParameterAndTheAllowedValues) {
  Probe p;
  EXPECT_THAT([&] { p.set_params({{"width", 3.0}}); },
              ThrowsMessage<InputError>(HasSubstr("planners.probe.width = 3.0 is out of range: must be a number in [0.0, 2.0]")));
  EXPECT_THAT([&] { p.set_params({{"count", 1.5}}); },
              ThrowsMessage<InputError>(HasSubstr("planners.probe.count has the wrong type (number): must be an integer")));
  EXPECT_THAT([&] { p.set_params({{"flag", 1}}); },
              ThrowsMessage<InputError>(HasSubstr("planners.probe.flag has the wrong type: must be true or false")));
  EXPECT_THAT([&] { p.set_params({{"mode", "c"}}); }, ThrowsMessage<InputError>(HasSubstr("planners.probe.mode must be one of: a, b")));
  EXPECT_THAT([&] { p.set_params({{"shape", "oval"}}); },
              ThrowsMessage<InputError>(HasSubstr("planners.probe.shape must be one of: round, square")));
  EXPECT_THAT([&] { p.set_params({{"widht", 1.0}}); },
              ThrowsMessage<InputError>(HasSubstr("planners.probe.widht is not a parameter of probe; known: width, count")));
  EXPECT_EQ(p.width, 0.5);  // nothing changed by a rejected set
}

namespace {
// A planner built around a Probe: the Probe's parameters plus one of its own.
class Wrapper final : public Planner {
 public:
  Wrapper() {
    declare_params_of(Probe{}, inner);
    declare_param("own", own, {0.0, 1.0}, "the wrapper's own");
  }
  std::string name() const override { return "wrapper"; }
  PlanOutput solve(const Scenario&, std::uint64_t, const TerminationCondition&) override { return {}; }

  nlohmann::json inner;
  double own = 0.25;
};
}  // namespace

TEST(PlannerParams, AWrapperDeclaresTheInnerPlannersParametersAndCollectsTheirValues) {
  Wrapper w;
  std::vector<std::string> names;
  for (const auto& s : w.declared_params()) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"width", "count", "flag", "mode", "shape", "own"}));
  w.set_params({{"count", 4}, {"own", 0.5}});
  EXPECT_EQ(w.inner, nlohmann::json({{"width", 0.5}, {"count", 4}, {"flag", false}, {"mode", "a"}, {"shape", "square"}}));
  EXPECT_EQ(w.own, 0.5);
  Probe p;
  p.set_params(w.inner);  // the values collected are a valid parameter set of the inner planner
  EXPECT_EQ(p.count, 4);
  EXPECT_THAT([&] { w.set_params({{"count", 9}}); },
              ThrowsMessage<InputError>(HasSubstr("planners.wrapper.count = 9 is out of range")));
}
