// The simulator's rules one by one, and replay agreeing with stepping.
#include <gtest/gtest.h>

#include <cmath>

#include "env/channel.hpp"
#include "env/mission.hpp"
#include "util/rng.hpp"

using namespace uavvlc;

static Scenario tiny(std::vector<Vec2> gus, double r = 5.0, int K = 1) {
  Scenario s;
  s.area_m = 100;
  s.altitude_m = 13;
  s.start = {0, 0};
  s.gus = std::move(gus);
  s.service_radius_m = r;
  s.reception_radius_m = 2 * r;
  s.d_max_m = 2.0;
  s.K_up = K;
  return s;
}

TEST(Mission, MoveIsClippedToDmax) {
  Mission m(tiny({{50, 50}}));
  const auto o = m.move({30, 40});  // 50 m requested
  EXPECT_DOUBLE_EQ(o.moved_m, 2.0);
  EXPECT_NEAR(m.position().x, 1.2, 1e-12);
  EXPECT_NEAR(m.position().y, 1.6, 1e-12);
  EXPECT_EQ(m.slots(), 1);
  const auto h = m.step(M_PI / 2, 0.5);  // heading, speed fraction
  EXPECT_DOUBLE_EQ(h.moved_m, 1.0);
  EXPECT_NEAR(m.position().y, 2.6, 1e-12);
  m.step(0.0, 7.0);  // speed fraction clamped to 1
  EXPECT_NEAR(m.distance(), 5.0, 1e-12);
}

TEST(Mission, BoundaryRuleRefusesAndStays) {
  Mission m(tiny({{50, 50}}));
  const auto o = m.move({-1, 0});
  EXPECT_TRUE(o.refused);
  EXPECT_EQ(o.moved_m, 0.0);
  EXPECT_EQ(m.position(), (Vec2{0, 0}));
  EXPECT_EQ(m.slots(), 1);  // the slot still counts
  EXPECT_EQ(m.refused_moves(), 1);
  EXPECT_EQ(m.distance(), 0.0);
  // Along the edge is allowed.
  EXPECT_FALSE(m.move({2, 0}).refused);
}

TEST(Mission, ServedAtStartInSlotZero) {
  Mission m(tiny({{3, 0}, {60, 60}}));
  EXPECT_TRUE(m.served(0));
  EXPECT_FALSE(m.served(1));
  EXPECT_EQ(m.served_slot(0), 0);
  EXPECT_EQ(m.slots(), 0);
}

TEST(Mission, CoverageBoundaryIsInclusive) {
  Mission m(tiny({{20, 5}}));  // r = 5
  for (int k = 0; k < 10; ++k) m.move({2, 0});
  EXPECT_TRUE(m.covered(0));  // exactly at distance 5
  EXPECT_TRUE(m.served(0));
}

TEST(Mission, KupServesClosestFirstTiesToLowerIndex) {
  // At the start: GUs 0 and 1 coincide at distance 3, GU 2 is at distance 1; K_up = 1.
  Mission m(tiny({{0, 3}, {0, 3}, {0, 1}, {90, 90}}));
  EXPECT_TRUE(m.served(2));  // highest gain first
  EXPECT_FALSE(m.served(0));
  EXPECT_FALSE(m.served(1));
  EXPECT_TRUE(m.waiting());
  m.move({0, 0});
  EXPECT_TRUE(m.served(0));  // tie: lower index first
  EXPECT_FALSE(m.served(1));
  m.move({0, 0});
  EXPECT_TRUE(m.served(1));
  EXPECT_FALSE(m.waiting());
  EXPECT_EQ(m.served_slot(2), 0);
  EXPECT_EQ(m.served_slot(0), 1);
  EXPECT_EQ(m.served_slot(1), 2);
}

TEST(Mission, KupTwoServesTwoPerSlot) {
  Mission m(tiny({{0, 1}, {0, 2}, {0, 3}, {90, 90}}, 5.0, 2));
  EXPECT_EQ(m.served_count(), 2);
  EXPECT_TRUE(m.served(0));
  EXPECT_TRUE(m.served(1));
  m.move({0, 0});
  EXPECT_EQ(m.served_count(), 3);
}

TEST(Mission, CompletionStopsTheClock) {
  Mission m(tiny({{10, 0}}));
  m.move({2, 0});
  m.move({2, 0});
  EXPECT_FALSE(m.complete());
  const auto o = m.move({2, 0});  // at x = 6: within 5 of GU -> served
  EXPECT_TRUE(o.complete);
  EXPECT_TRUE(m.complete());
  const double d = m.distance();
  const auto after = m.move({2, 0});
  EXPECT_TRUE(after.complete);
  EXPECT_EQ(after.moved_m, 0.0);
  EXPECT_EQ(m.distance(), d);
  EXPECT_EQ(m.slots(), 3);
}

TEST(Mission, ClosedTourNeedsTheReturn) {
  Scenario s = tiny({{10, 0}});
  s.closed_tour = true;
  Mission m(s);
  for (int k = 0; k < 3; ++k) m.move({2, 0});
  EXPECT_EQ(m.served_count(), 1);
  EXPECT_FALSE(m.complete());
  for (int k = 0; k < 3; ++k) m.move({-2, 0});
  EXPECT_TRUE(m.complete());
  EXPECT_NEAR(m.distance(), 12.0, 1e-12);
}

TEST(Replay, CutsSegmentsIntoEqualSlots) {
  const Scenario s = tiny({{99, 99}});
  const auto r = replay(s, {{0, 0}, {10, 0}, {10, 5}});
  EXPECT_EQ(r.slots, 5 + 3);  // 10 m -> 5 slots of 2 m, 5 m -> 3 slots of 5/3 m
  EXPECT_NEAR(r.distance_m, 15.0, 1e-9);
  EXPECT_LE(r.max_slot_m, 2.0 + 1e-12);
  EXPECT_FALSE(r.served_all);
  EXPECT_NEAR(r.flown.back().x, 10.0, 1e-12);
  EXPECT_NEAR(r.flown.back().y, 5.0, 1e-12);
}

TEST(Replay, WaypointsAreSlotEndsAndDistanceStopsAtCompletion) {
  // The GU's disk is only touched at the waypoint (14, 0) -> served there.
  const Scenario s = tiny({{14, 5}});
  const auto r = replay(s, {{0, 0}, {14, 0}, {14, 50}});
  EXPECT_TRUE(r.served_all);
  EXPECT_NEAR(r.distance_m, 14.0, 1e-9);
  EXPECT_EQ(r.slots, 7);
  EXPECT_EQ(r.served_slot[0], 7);
}

TEST(Replay, HoversWhileKupMakesGusWait) {
  const Scenario s = tiny({{10, 0}, {10, 0}, {10, 0}});
  const auto r = replay(s, {{0, 0}, {10, 0}});
  EXPECT_TRUE(r.served_all);
  EXPECT_NEAR(r.distance_m, 6.0, 1e-9);  // served from x = 6 onwards
  EXPECT_EQ(r.slots, 3 + 2);             // 3 moves, then 2 zero-length hover slots
}

TEST(Replay, PathLeavingTheAreaIsRefused) {
  const Scenario s = tiny({{50, 50}});
  const auto r = replay(s, {{0, 0}, {-5, 0}, {10, 0}});
  // (0,0) -> (-5,0) is cut at -1.67, -3.33, -5: all refused; (-5,0) -> (10,0) is cut at
  // -3.125, -1.25 (refused), 0.625, ..., 10 (flown).
  EXPECT_EQ(r.refused_moves, 5);
  EXPECT_NEAR(r.flown.back().x, 10.0, 1e-12);
  EXPECT_NEAR(r.distance_m, 10.0, 1e-12);
}

// Replay is nothing but a sequence of step() calls: fly the same slots by
// heading and speed and compare everything.
TEST(Replay, AgreesWithStepping) {
  const Channel ch(preset("paper-calibrated"));
  Rng rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const Scenario s = make_scenario(ch, 10 + trial % 21, 13.0, 100 + trial);
    Path path{s.start};
    for (int k = 0; k < 12; ++k) path.push_back({rng.uniform(0, 100), rng.uniform(0, 100)});
    const auto r = replay(s, path);
    Mission m(s);
    for (std::size_t k = 1; k < r.flown.size(); ++k) {
      const Vec2 d = r.flown[k] - r.flown[k - 1];
      const double len = norm(d);
      m.step(std::atan2(d.y, d.x), len / s.d_max_m);
    }
    EXPECT_EQ(m.served_count(), r.served_count);
    EXPECT_EQ(m.slots(), r.slots);
    EXPECT_NEAR(m.distance(), r.distance_m, 1e-9);
    EXPECT_EQ(m.complete(), r.complete);
    for (int i = 0; i < s.gu_count(); ++i) EXPECT_EQ(m.served_slot(i), r.served_slot[i]);
  }
}

// Coverage by the service radius is the channel's H >= H_th (Eq. (3)).
TEST(Mission, CoverageAgreesWithChannelGain) {
  const Channel ch(preset("paper-calibrated"));
  Rng rng(11);
  for (double h : {10.0, 13.0, 20.0}) {
    const Scenario s = make_scenario(ch, 30, h, 9);
    Mission m(s);
    for (int k = 0; k < 2000; ++k) {
      m.step(rng.uniform(0, 2 * M_PI), 1.0);
      for (int i = 0; i < s.gu_count(); ++i) {
        const double dxy = dist(m.position(), s.gus[i]);
        if (std::abs(dxy - s.service_radius_m) < 1e-9) continue;
        const bool by_gain = ch.gain({m.position().x, m.position().y, h}, {s.gus[i].x, s.gus[i].y, 0}) >= ch.H_th();
        ASSERT_EQ(m.covered(i), by_gain) << "h=" << h << " i=" << i;
      }
    }
  }
}
