// SCAN serves every GU over many random scenarios, stays in bounds and respects d_max.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "env/channel.hpp"
#include "util/errors.hpp"
#include "env/mission.hpp"
#include "planners/registry.hpp"

using namespace uavvlc;

TEST(Scan, ServesEveryGuOverManyRandomScenarios) {
  auto scan = make_planner("scan");
  const TerminationCondition stop;
  int runs = 0;
  for (const char* pre : {"paper-calibrated"})
    for (double h : {10.0, 13.0, 16.0, 22.0, 25.5})
      for (int I = 10; I <= 30; I += 5)
        for (int seed = 1; seed <= 20; ++seed) {
          const Channel ch(preset(pre));
          const Scenario s = make_scenario(ch, I, h, seed);
          const auto out = scan->solve(s, seed, stop);
          ASSERT_EQ(out.status, PlanStatus::exact);
          const auto r = replay(s, out.path);
          ASSERT_TRUE(r.served_all) << "h=" << h << " I=" << I << " seed=" << seed;
          ASSERT_EQ(r.refused_moves, 0);
          ASSERT_LE(r.max_slot_m, s.d_max_m * (1 + 1e-12));
          ++runs;
        }
  EXPECT_EQ(runs, 500);
}

TEST(Scan, WorstCaseGusBetweenLanesAndAtTheEdges) {
  // GUs exactly half-way between lanes and on the area's corners and edges.
  const Channel ch(preset("paper-calibrated"));
  Scenario s = make_scenario(ch, 1, 13.0, 1);
  auto scan = make_planner("scan");
  const auto plan = scan->solve(s, 1, TerminationCondition());
  const double w = plan.info.at("lane_spacing_m").get<double>();
  s.gus.clear();
  for (int k = 0; k <= 4; ++k)
    for (double x : {0.0, 0.7, 33.3, 50.0, 99.1, 100.0}) s.gus.push_back({x, std::min(100.0, k * w)});
  s.gus.push_back({100, 100});
  const auto r = replay(s, scan->solve(s, 1, TerminationCondition()).path);
  EXPECT_TRUE(r.served_all) << r.served_count << "/" << s.gu_count();
}

TEST(Scan, SmallServiceRadiusStillProvable) {
  // r below d_max: SCAN spaces its waypoints by r instead of d_max.
  EnvParams p = preset("paper-calibrated");
  p.d_max_m = 20.0;
  const Channel ch(p);
  for (int seed = 1; seed <= 10; ++seed) {
    Scenario s = make_scenario(ch, 15, 13.0, seed);
    s.service_radius_m = 6.0;
    const auto out = make_planner("scan")->solve(s, seed, TerminationCondition());
    EXPECT_TRUE(replay(s, out.path).served_all);
  }
}

TEST(Registry, UnknownPlannerNamesTheKnownOnes) {
  try {
    make_planner("nope");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("scan"), std::string::npos);
  }
}

TEST(Registry, DeclaredParamsAreValidated) {
  auto scan = make_planner("scan");
  using ::testing::HasSubstr;
  using ::testing::ThrowsMessage;
  EXPECT_THAT([&] { scan->set_params({{"margin", 2.0}}); },
              ThrowsMessage<InputError>(HasSubstr("planners.scan.margin = 2.0 is out of range: must be a number in [0.0, 0.5]")));
  EXPECT_THAT([&] { scan->set_params({{"marg", 0.1}}); },
              ThrowsMessage<InputError>(HasSubstr("planners.scan.marg is not a parameter of scan; known: margin")));
  EXPECT_THAT([&] { scan->set_params({{"margin", "x"}}); },
              ThrowsMessage<InputError>(HasSubstr("planners.scan.margin has the wrong type (string)")));
  scan->set_params({{"margin", 0.01}});
  EXPECT_EQ(scan->params().at("margin").get<double>(), 0.01);
}
