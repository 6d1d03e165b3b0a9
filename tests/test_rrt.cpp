// GREEDY-RRT and ACO-RRT (planners/rrt/): they serve every GU, stay in bounds and
// respect d_max; the same seed gives the same path, whatever ran before in the
// process or beside it on other threads; ACS is never worse than nearest neighbour
// and near-optimal on small instances.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/util/RandomNumbers.h>

#include "env/channel.hpp"
#include "util/errors.hpp"
#include "env/mission.hpp"
#include "planners/registry.hpp"
#include "planners/rrt/aco.hpp"
#include "tests/cli_util.hpp"

using namespace uavvlc;

namespace {

const char* kRrtPlanners[] = {"greedy-rrt", "aco-rrt"};

Scenario scenario(int I, std::uint64_t seed) {
  const Channel ch(preset("paper-calibrated"));
  return make_scenario(ch, I, ch.optimal_altitude(), seed);
}

PlanOutput plan(const std::string& name, const Scenario& s, std::uint64_t seed,
                const nlohmann::json& params = nlohmann::json::object()) {
  auto p = make_planner(name);
  p->set_params(params);
  return p->solve(s, seed, TerminationCondition());
}

void expect_valid_plan(const Scenario& s, const PlanOutput& out, const std::string& what) {
  ASSERT_EQ(out.status, PlanStatus::exact) << what << " " << out.info.dump();
  ASSERT_FALSE(out.path.empty());
  EXPECT_EQ(out.path.front(), s.start) << what;
  for (const Vec2& w : out.path) {
    ASSERT_GE(w.x, 0.0) << what;
    ASSERT_GE(w.y, 0.0) << what;
    ASSERT_LE(w.x, s.area_m) << what;
    ASSERT_LE(w.y, s.area_m) << what;
  }
  const ReplayResult r = replay(s, out.path);
  ASSERT_TRUE(r.served_all) << what << ": " << r.served_count << "/" << s.gu_count();
  EXPECT_EQ(r.refused_moves, 0) << what;
  EXPECT_LE(r.max_slot_m, s.d_max_m * (1 + 1e-12)) << what;
  EXPECT_EQ(out.info.at("fallback_legs").get<int>(), 0) << what;
}

// Exact shortest open path from node 0 through every node (Held-Karp).
double optimal_open_path(const aco::CostMatrix& c) {
  const int n = static_cast<int>(c.size()), m = n - 1;  // nodes 1..n-1 are free
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> dp(1u << m, std::vector<double>(m, inf));
  for (int j = 0; j < m; ++j) dp[1u << j][j] = c[0][j + 1];
  for (unsigned mask = 1; mask < (1u << m); ++mask)
    for (int j = 0; j < m; ++j) {
      if (!(mask & (1u << j)) || dp[mask][j] == inf) continue;
      for (int k = 0; k < m; ++k)
        if (!(mask & (1u << k)))
          dp[mask | (1u << k)][k] = std::min(dp[mask | (1u << k)][k], dp[mask][j] + c[j + 1][k + 1]);
    }
  return *std::min_element(dp.back().begin(), dp.back().end());
}

aco::CostMatrix centre_costs(const Scenario& s) {
  std::vector<Vec2> nodes{s.start};
  nodes.insert(nodes.end(), s.gus.begin(), s.gus.end());
  aco::CostMatrix c(nodes.size(), std::vector<double>(nodes.size()));
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (std::size_t j = 0; j < nodes.size(); ++j) c[i][j] = dist(nodes[i], nodes[j]);
  return c;
}

}  // namespace

TEST(RrtPlanners, ServeEveryGuInBoundsWithinDmaxOverManyScenarios) {
  int runs = 0, served_on_the_way = 0;
  for (const char* name : kRrtPlanners)
    for (int I = 10; I <= 30; I += 5)
      for (std::uint64_t seed = 1; seed <= 12; ++seed) {
        const Scenario s = scenario(I, seed);
        const auto out = plan(name, s, 1000 + seed);
        expect_valid_plan(s, out, std::string(name) + " I=" + std::to_string(I) + " seed=" + std::to_string(seed));
        served_on_the_way += I - out.info.at("legs").get<int>();
        ++runs;
      }
  EXPECT_EQ(runs, 120);
  EXPECT_GT(served_on_the_way, 0);  // the on-the-way rule is exercised
}

TEST(RrtPlanners, OtherAltitudesAndKupAlsoServeEveryGu) {
  EnvParams p = preset("paper-calibrated");
  for (double h : {10.0, 20.0, 25.0, 25.9})  // r = 11.8, 12.6, 5.0, 1.6 m
    for (int K : {1, 3}) {
      p.K_up = K;
      const Channel ch(p);
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const Scenario s = make_scenario(ch, 25, h, seed);
        for (const char* name : kRrtPlanners)
          expect_valid_plan(s, plan(name, s, seed), std::string(name) + " h=" + std::to_string(h));
      }
    }
}

TEST(RrtPlanners, EveryLegTargetsAnUnservedGuAndEndsInsideItsShrunkDisk) {
  for (const char* name : kRrtPlanners)
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const Scenario s = scenario(30, seed);
      const auto out = plan(name, s, seed);
      const auto targets = out.info.at("targets").get<std::vector<int>>();
      const auto ends = out.info.at("leg_ends").get<std::vector<int>>();
      const double goal_r = out.info.at("goal_radius_m").get<double>();
      EXPECT_NEAR(goal_r, s.service_radius_m - 0.01, 1e-12);
      ASSERT_EQ(targets.size(), ends.size());
      std::vector<int> sorted = targets;
      std::sort(sorted.begin(), sorted.end());
      EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "a GU was targeted twice";
      int begin = 0;
      for (std::size_t k = 0; k < targets.size(); ++k) {
        const int t = targets[k];
        const Path before(out.path.begin(), out.path.begin() + begin + 1);
        const Path after(out.path.begin(), out.path.begin() + ends[k] + 1);
        EXPECT_LT(replay(s, before).served_slot[t], 0) << name << ": leg " << k << " targets a served GU";
        EXPECT_GE(replay(s, after).served_slot[t], 0) << name << ": leg " << k << " does not serve its target";
        EXPECT_LE(dist(out.path[ends[k]], s.gus[t]), goal_r + 1e-9);
        begin = ends[k];
      }
      EXPECT_EQ(begin + 1, static_cast<int>(out.path.size()));
    }
}

TEST(RrtPlanners, SameSeedSamePathAndInfo) {
  for (const char* name : kRrtPlanners) {
    const Scenario s = scenario(30, 7);
    const auto a = plan(name, s, 42), b = plan(name, s, 42), c = plan(name, s, 43);
    EXPECT_EQ(a.path, b.path) << name;
    EXPECT_EQ(a.info, b.info) << name;
    EXPECT_NE(a.path, c.path) << name << ": the seed should matter";
  }
}

TEST(RrtPlanners, ResultIndependentOfOtherOmplUseInTheProcessAndOnThreads) {
  const Scenario s = scenario(20, 5);
  std::vector<PlanOutput> first;
  for (const char* name : kRrtPlanners) first.push_back(plan(name, s, 9));

  // Unrelated OMPL activity: draws from OMPL's process-wide seed sequence, a default
  // RRT (GNAT, OMPL's own sampler) and other cells of our planners.
  ompl::RNG rng;
  for (int k = 0; k < 1000; ++k) rng.uniform01();
  {
    auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    ompl::geometric::SimpleSetup ss(space);
    ss.setStateValidityChecker([](const ompl::base::State*) { return true; });
    ompl::base::ScopedState<> a(space), b(space);
    a[0] = a[1] = 0.1;
    b[0] = b[1] = 0.9;
    ss.setStartAndGoalStates(a, b, 0.05);
    ss.setPlanner(std::make_shared<ompl::geometric::RRT>(ss.getSpaceInformation()));
    ss.solve(ompl::base::PlannerTerminationCondition([n = 0]() mutable { return ++n > 200; }));
  }
  for (std::uint64_t seed = 1; seed <= 3; ++seed)
    for (const char* name : kRrtPlanners) plan(name, scenario(15, seed), seed);

  for (std::size_t k = 0; k < 2; ++k) {
    const auto again = plan(kRrtPlanners[k], s, 9);
    EXPECT_EQ(again.path, first[k].path) << kRrtPlanners[k];
    EXPECT_EQ(again.info, first[k].info) << kRrtPlanners[k];
  }

  // The same cells on two threads at once, beside other planning on this thread.
  std::vector<PlanOutput> on_thread(4);
  std::thread t1([&] {
    on_thread[0] = plan(kRrtPlanners[0], s, 9);
    on_thread[1] = plan(kRrtPlanners[1], s, 9);
  });
  std::thread t2([&] {
    on_thread[3] = plan(kRrtPlanners[1], s, 9);
    on_thread[2] = plan(kRrtPlanners[0], s, 9);
  });
  for (std::uint64_t seed = 4; seed <= 6; ++seed) plan("aco-rrt", scenario(30, seed), seed);
  t1.join();
  t2.join();
  for (int k = 0; k < 4; ++k) EXPECT_EQ(on_thread[k].path, first[k % 2].path) << k;
}

TEST(RrtPlanners, SimplifyOffKeepsRawRrtEdgesAndStillServes) {
  for (const char* name : kRrtPlanners)
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const Scenario s = scenario(20, seed);
      const auto raw = plan(name, s, seed, {{"simplify", false}});
      expect_valid_plan(s, raw, std::string(name) + " simplify=false");
      const auto simp = plan(name, s, seed);
      EXPECT_GT(raw.path.size(), simp.path.size()) << name;
      for (std::size_t k = 1; k < raw.path.size(); ++k)  // each RRT edge <= range = d_max
        EXPECT_LE(dist(raw.path[k - 1], raw.path[k]), s.d_max_m * (1 + 1e-9)) << name;
      // The first leg is the same RRT tree (same leg seed); simplification only shortens it.
      const int raw_end = raw.info["leg_ends"][0], simp_end = simp.info["leg_ends"][0];
      EXPECT_LE(path_length(Path(simp.path.begin(), simp.path.begin() + simp_end + 1)),
                path_length(Path(raw.path.begin(), raw.path.begin() + raw_end + 1)) + 1e-9)
          << name;
    }
}

TEST(RrtPlanners, RawVariantsAreTheSmoothedPlannersWithSimplifyOff) {
  for (const std::string name : kRrtPlanners) {
    auto raw = make_planner(name + "-raw");
    EXPECT_EQ(raw->name(), name + "-raw");
    EXPECT_EQ(raw->params()["simplify"], false);
    const Scenario s = scenario(10, 2);
    const auto a = plan(name + "-raw", s, 2), b = plan(name, s, 2, {{"simplify", false}});
    expect_valid_plan(s, a, name + "-raw");
    EXPECT_EQ(a.path, b.path) << name;
    EXPECT_EQ(plan(name + "-raw", s, 2, {{"simplify", true}}).path, plan(name, s, 2).path) << name;
  }
}

TEST(RrtPlanners, OtherRangesAndReducedEdgeCostServe) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Scenario s = scenario(25, seed);
    expect_valid_plan(s, plan("aco-rrt", s, seed, {{"edge_cost", "reduced"}}), "reduced");
    expect_valid_plan(s, plan("greedy-rrt", s, seed, {{"range_factor", 5.0}, {"simplify", false}}), "range 5");
    expect_valid_plan(s, plan("aco-rrt", s, seed, {{"goal_bias", 0.0}}), "goal bias 0");
  }
}

TEST(RrtPlanners, TinyIterationBudgetFallsBackAndSaysSo) {
  const Scenario s = scenario(10, 3);
  const auto out = plan("greedy-rrt", s, 1, {{"rrt_max_iterations", 1}});
  EXPECT_GT(out.info.at("fallback_legs").get<int>(), 0);  // the fallback is said in info
  EXPECT_TRUE(replay(s, out.path).served_all);  // the straight fallback still reaches each disk
  EXPECT_EQ(out.status, PlanStatus::exact);      // so the status, a claim about coverage, is exact
}

TEST(RrtPlanners, ParametersAreDeclaredAndValidated) {
  auto p = make_planner("aco-rrt");
  using ::testing::HasSubstr;
  using ::testing::ThrowsMessage;
  EXPECT_THAT([&] { p->set_params({{"edge_cost", "manhattan"}}); },
              ThrowsMessage<InputError>(HasSubstr("planners.aco-rrt.edge_cost must be one of: center, reduced")));
  EXPECT_THAT([&] { p->set_params({{"simplify", 1}}); },
              ThrowsMessage<InputError>(HasSubstr("planners.aco-rrt.simplify has the wrong type: must be true or false")));
  EXPECT_THAT([&] { p->set_params({{"ants", 0}}); },
              ThrowsMessage<InputError>(HasSubstr("planners.aco-rrt.ants = 0 is out of range: must be an integer in [1, 10000]")));
  EXPECT_THAT([&] { p->set_params({{"q0", 1.5}}); },
              ThrowsMessage<InputError>(HasSubstr("planners.aco-rrt.q0 = 1.5 is out of range")));
  const auto all = p->params();
  for (const char* k : {"iterations", "ants", "alpha", "beta", "rho", "xi", "q0", "edge_cost", "rrt_max_iterations",
                        "range_factor", "goal_bias", "disk_margin_m", "simplify"})
    EXPECT_TRUE(all.contains(k)) << k;
  EXPECT_EQ(all["simplify"], true);
  EXPECT_EQ(all["edge_cost"], "center");
  EXPECT_EQ(all["ants"], 10);
  EXPECT_EQ(all["q0"], 0.9);
}

TEST(Acs, NeverWorseThanNearestNeighbourAndAValidOrder) {
  for (int I = 10; I <= 30; I += 5)
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const auto c = centre_costs(scenario(I, seed));
      const auto r = aco::solve_acs(c, aco::AcsParams{}, seed);
      const double nn = aco::path_cost(c, aco::nearest_neighbour_path(c));
      EXPECT_DOUBLE_EQ(r.nn_length, nn);
      EXPECT_LE(r.length, nn) << "I=" << I << " seed=" << seed;
      EXPECT_DOUBLE_EQ(aco::path_cost(c, r.order), r.length);
      ASSERT_EQ(r.order.size(), c.size());
      EXPECT_EQ(r.order[0], 0);
      auto sorted = r.order;
      std::sort(sorted.begin(), sorted.end());
      for (int k = 0; k <= I; ++k) EXPECT_EQ(sorted[k], k);
      EXPECT_NEAR(r.tau0, 1.0 / ((I + 1) * nn), 1e-15);
    }
}

TEST(Acs, WithinTwoPercentOfTheOptimalOrderOnSmallInstances) {
  double worst = 0.0;
  int strictly_better_than_nn = 0, optimal = 0;
  for (int I : {6, 8, 10})
    for (std::uint64_t seed = 1; seed <= 15; ++seed) {
      const auto c = centre_costs(scenario(I, seed));
      const double opt = optimal_open_path(c);
      const auto r = aco::solve_acs(c, aco::AcsParams{}, seed);
      EXPECT_GE(r.length, opt - 1e-9);
      EXPECT_LE(r.length, 1.02 * opt) << "I=" << I << " seed=" << seed;
      worst = std::max(worst, r.length / opt - 1.0);
      strictly_better_than_nn += r.length < r.nn_length - 1e-9;
      optimal += r.length <= opt + 1e-9;
    }
  EXPECT_GT(strictly_better_than_nn, 0);
  RecordProperty("worst_gap_percent", std::to_string(100 * worst));
  RecordProperty("optimal_of_45", optimal);
}

TEST(Acs, SameSeedSameOrder) {
  const auto c = centre_costs(scenario(30, 2));
  const auto a = aco::solve_acs(c, aco::AcsParams{}, 5), b = aco::solve_acs(c, aco::AcsParams{}, 5);
  EXPECT_EQ(a.order, b.order);
  EXPECT_EQ(a.length, b.length);
}

TEST(RrtPlanners, BenchAllRunsThemBesideScanReproducibly) {
  using namespace uavvlc::testing;
  const auto dir = temp_dir("rrt_cli");
  const auto a = dir / "a.json", b = dir / "b.json", c = dir / "c.json";
  const std::string common = " --gu-counts 10,30 --seeds 2 --quiet --out ";
  ASSERT_EQ(run_bench_all("--planners scan,greedy-rrt,aco-rrt" + common + a.string()).code, 0);
  ASSERT_EQ(run_bench_all("--planners scan,greedy-rrt,aco-rrt" + common + b.string()).code, 0);
  // A different set of earlier cells in the process must not change a cell.
  ASSERT_EQ(run_bench_all("--planners aco-rrt" + common + c.string()).code, 0);
  auto strip = [](nlohmann::json runs, const std::string& only = "") {
    nlohmann::json out = nlohmann::json::array();
    for (auto& r : runs) {
      EXPECT_TRUE(r.contains("plan_time_s"));
      r.erase("plan_time_s");
      // Document-level by definition (the best flight of the document's runs on the scenario).
      r.erase("best_known_m");
      r.erase("order_excess");
      if (only.empty() || r["planner"] == only) out.push_back(r);
    }
    return out;
  };
  const auto da = read_json(a), db = read_json(b), dc = read_json(c);
  EXPECT_EQ(strip(da["runs"]), strip(db["runs"]));
  EXPECT_EQ(strip(da["runs"], "aco-rrt"), strip(dc["runs"], "aco-rrt"));
  ASSERT_EQ(da["runs"].size(), 12u);
  for (const auto& r : da["runs"]) EXPECT_TRUE(r["served_all"].get<bool>()) << r.dump();
  EXPECT_EQ(da["config"]["planners"]["aco-rrt"]["simplify"], true);
  EXPECT_EQ(da["config"]["planners"]["greedy-rrt"]["rrt_max_iterations"], 5000);
  std::filesystem::remove_all(dir);
}
