// The order / routing split of a run (judge/order_split.hpp), the judge's served
// order it starts from (env/mission.hpp), and the order-then-optimal-route hybrids
// (planners/hybrid/route_order.hpp).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "judge/order_split.hpp"
#include "bench/lib/report.hpp"
#include "bench/lib/runner.hpp"
#include "bench/lib/sweep.hpp"
#include "env/channel.hpp"
#include "util/errors.hpp"
#include "env/mission.hpp"
#include "planners/hybrid/route_order.hpp"
#include "tests/cli_util.hpp"

using namespace uavvlc;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {

Scenario line_scenario(int K_up) {
  Scenario s;
  s.area_m = 100;
  s.start = {0, 0};
  s.gus = {{30, 0}, {10, 0}, {20, 1}, {20, -2}};
  s.service_radius_m = 3.0;
  s.reception_radius_m = 6.0;
  s.d_max_m = 2.0;
  s.K_up = K_up;
  return s;
}

BenchConfig quick_config() {
  BenchConfig c;
  c.lower_bound = false;
  c.planners["td3"] = {{"episodes", 4}};
  c.planners["td3-route"] = {{"episodes", 4}};
  c.sweep.planners = {"td3", "td3-route"};
  c.sweep.altitudes = {"opt"};
  finalize(c);  // validates the overrides
  return c;
}

// Random scenarios of the default preset at h*.
std::vector<Scenario> random_scenarios() {
  const Channel ch(preset("paper-calibrated"));
  std::vector<Scenario> out;
  for (int I : {6, 12})
    for (std::uint64_t seed : {1, 2}) out.push_back(make_scenario(ch, I, ch.optimal_altitude(), seed));
  return out;
}

RunRecord run(const BenchConfig& c, const Scenario& sc, const std::string& planner, int seed) {
  return run_scenario(c, sc, {planner, sc.gu_count(), sc.altitude_m, seed});
}

}  // namespace

TEST(ServedOrder, ReadFromAReplayEqualsTheOrderOfTheServiceEvents) {
  for (int K : {1, 4}) {
    const Scenario s = line_scenario(K);
    const Path path{s.start, {40, 0}};
    const ReplayResult r = replay(s, path);
    // The service events, stepped by hand: each slot's newly served GUs.
    Mission m(s);
    std::vector<int> events;
    auto collect = [&](std::vector<char>& seen) {
      for (int i : m.service_order())
        if (!seen[i]) seen[i] = 1, events.push_back(i);
    };
    std::vector<char> seen(s.gus.size(), 0);
    while (!m.complete()) {
      m.move(m.waiting() ? Vec2{0, 0} : Vec2{2, 0});
      collect(seen);
    }
    EXPECT_EQ(r.served_order, events) << "K_up = " << K;
    EXPECT_EQ(r.served_order.front(), 1);  // (10, 0) first
    EXPECT_EQ(r.served_order.back(), 0);   // (30, 0) last
    for (std::size_t k = 1; k < r.served_order.size(); ++k)
      EXPECT_LE(r.served_slot[r.served_order[k - 1]], r.served_slot[r.served_order[k]]);
  }
}

TEST(ServedOrder, UnderTheKupLimitFollowsTheGainsWithinASlot) {
  Scenario s = line_scenario(1);
  s.gus = {{2, 2}, {1, 0}, {0, 2}};  // all covered at the start; K_up = 1 serves one per slot
  s.service_radius_m = 5.0;
  const ReplayResult r = replay(s, {s.start});
  EXPECT_EQ(r.served_order, (std::vector<int>{1, 2, 0}));  // distances 1, 2, 2.83
}

TEST(OrderOptimum, NeverExceedsTheFlownDistanceOfAnyPlanner) {
  const BenchConfig c = quick_config();
  for (const auto& sc : random_scenarios())
    for (const char* p : {"scan", "greedy-rrt", "aco-rrt", "cetsp", "td3", "aco-route"}) {
      const RunRecord r = run(c, sc, p, 1);
      if (!r.replay.complete) {
        EXPECT_FALSE(r.order_optimum_m.has_value()) << p;
        continue;
      }
      ASSERT_TRUE(r.order_optimum_m.has_value()) << p;
      EXPECT_LE(*r.order_optimum_m, r.replay.distance_m * (1 + 1e-9)) << p << " I=" << sc.gu_count();
      EXPECT_GT(*r.order_optimum_m, 0.0) << p;
    }
}

TEST(OrderOptimum, EqualsTheDistanceOfCetspWithinATolerance) {
  const BenchConfig c = quick_config();
  for (const auto& sc : random_scenarios()) {
    const RunRecord r = run(c, sc, "cetsp", 1);
    ASSERT_TRUE(r.order_optimum_m.has_value());
    EXPECT_NEAR(*r.order_optimum_m, r.replay.distance_m, 1e-4 * r.replay.distance_m) << "I=" << sc.gu_count();
  }
}

TEST(OrderOptimum, RejectsAnIndexOutOfRangeOrRepeated) {
  const Scenario s = line_scenario(1);
  EXPECT_THAT([&] { order_optimum(s, {0, 4}); }, ThrowsMessage<InputError>(HasSubstr("served_order: GU index 4")));
  EXPECT_THAT([&] { order_optimum(s, {1, 1}); }, ThrowsMessage<InputError>(HasSubstr("is repeated")));
}

TEST(OrderOptimum, OfTheLineScenarioIsTheDistanceToTheLastDiskEdge) {
  const Scenario s = line_scenario(1);
  EXPECT_NEAR(order_optimum(s, {1, 2, 3, 0}), 27.0, 1e-6);
}

TEST(Hybrids, NeverFlyLongerThanThePlannerTheyStartFrom) {
  const BenchConfig c = quick_config();
  for (const auto& sc : random_scenarios())
    for (const auto& [hyb, base] : {std::pair{"aco-route", "aco-rrt"}, std::pair{"td3-route", "td3"}}) {
      const RunRecord b = run(c, sc, base, 2), h = run(c, sc, hyb, 2);
      ASSERT_TRUE(h.replay.complete) << hyb;
      if (!b.replay.complete) continue;  // the hybrid appended the GUs the base missed
      // Each aim point lies margin * r inside its disk: at most 2 margin r longer per disk.
      const double slack = 2 * 1e-6 * sc.service_radius_m * sc.gu_count() + 1e-9 * b.replay.distance_m;
      EXPECT_LE(h.replay.distance_m, b.replay.distance_m + slack) << hyb << " I=" << sc.gu_count();
      EXPECT_NEAR(h.replay.distance_m, *b.order_optimum_m, 1e-4 * b.replay.distance_m) << hyb;
    }
}

TEST(Hybrids, CompleteAnIncompleteBaseOrderNearestNeighbourFirst) {
  const Scenario s = line_scenario(4);
  int appended = -1;
  const auto order = hybrid::completed_served_order(s, {s.start, {12, 0}}, &appended);
  EXPECT_EQ(order, (std::vector<int>{1, 2, 3, 0}));
  EXPECT_EQ(appended, 3);
}

TEST(OrderSplit, BestKnownOfMergedShardsEqualsTheUnshardedRun) {
  using namespace uavvlc::testing;
  const auto d = temp_dir("order_split_merge");
  const std::string sweep = "--planners scan,greedy-rrt,cetsp --gu-counts 7 --seeds 2 --quiet --set lower_bound=false";
  ASSERT_EQ(run_bench_all(sweep + " --out " + (d / "all.json").string()).code, 0);
  // Three shards of six cells: no shard holds every planner of a scenario.
  std::string shards;
  for (const char* k : {"1", "2", "3"}) {
    const auto f = d / (std::string("s") + k + ".json");
    ASSERT_EQ(run_bench_all(sweep + " --shard " + k + "/3 --out " + f.string()).code, 0);
    shards += " " + f.string();
  }
  const auto m = run_bench_all("merge --quiet " + (d / "m.json").string() + shards);
  ASSERT_EQ(m.code, 0) << m.output;
  const auto all = read_json(d / "all.json"), merged = read_json(d / "m.json");
  EXPECT_EQ(strip_timings(merged["runs"]), strip_timings(all["runs"]));
  EXPECT_EQ(strip_timings(merged["summary"]), strip_timings(all["summary"]));
  for (const auto& r : all["runs"]) {
    ASSERT_TRUE(r["order_excess"].is_number()) << r.dump();
    EXPECT_GE(r["order_excess"].get<double>(), 0.0);
    EXPECT_GE(r["routing_excess"].get<double>(), -1e-9);
    EXPECT_LE(r["best_known_m"].get<double>(), r["distance_m"].get<double>());
  }
  // A shard alone knows less: scan's best known there is its own flight, not cetsp's.
  const auto s1 = read_json(d / "s1.json");
  ASSERT_EQ(s1["runs"][0]["planner"], "scan");
  EXPECT_GT(s1["runs"][0]["best_known_m"].get<double>(), all["runs"][0]["best_known_m"].get<double>());
  std::filesystem::remove_all(d);
}

TEST(OrderSplit, SwitchedOffLeavesTheFieldsNull) {
  BenchConfig c = quick_config();
  merge_config(c, {{"order_split", false}});
  const RunRecord r = run(c, random_scenarios()[0], "scan", 1);
  const auto j = to_json(r, false);
  EXPECT_TRUE(j["order_optimum_m"].is_null());
  EXPECT_TRUE(j["routing_excess"].is_null());
  EXPECT_FALSE(j["served_order"].empty());  // the judge's record stays
  EXPECT_THAT([&] { merge_config(c, {{"order_split", 1}}); },
              ThrowsMessage<InputError>(HasSubstr("config.order_split has the wrong type: must be true or false")));
}

TEST(OrderSplit, DocumentSummaryAndTableCarryTheMeanSplit) {
  nlohmann::json runs = nlohmann::json::array();
  auto add = [&](const char* p, int seed, double d, double o) {
    runs.push_back({{"planner", p}, {"gu_count", 5}, {"altitude_m", 13.0}, {"seed", seed}, {"plan_time_s", 0.0},
                    {"served_all", true}, {"distance_m", d}, {"order_optimum_m", o},
                    {"routing_excess", routing_excess_json(d, o)}});
  };
  add("a", 1, 120.0, 110.0);
  add("b", 1, 100.0, 100.0);
  add("a", 2, 50.0, 40.0);  // its own order optimum is the best known of seed 2
  annotate_order_split(runs);
  EXPECT_DOUBLE_EQ(runs[0]["best_known_m"].get<double>(), 100.0);
  EXPECT_NEAR(runs[0]["order_excess"].get<double>(), 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(runs[2]["order_excess"].get<double>(), 0.0);
  nlohmann::json summary = summarize(runs);
  add_split_means(runs, summary);
  ASSERT_EQ(summary[0]["planner"], "a");
  EXPECT_NEAR(summary[0]["order_excess_mean"].get<double>(), 0.05, 1e-12);
  EXPECT_NEAR(summary[0]["routing_over_best_mean"].get<double>(), (0.1 + 0.25) / 2, 1e-12);
  EXPECT_EQ(summary[0]["n_split"], 2);
  EXPECT_THAT(paper_table(summary), HasSubstr("5.0 + 17.5"));
}
