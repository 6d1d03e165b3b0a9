// cetsp planner and the certified lower bound: instances whose optimum is known by
// construction, agreement with an exhaustive search over orders for I <= 10, and the
// bound never above any planner's replayed distance.
#include <gtest/gtest.h>

#include <cmath>

#include "env/channel.hpp"
#include "env/mission.hpp"
#include "util/rng.hpp"
#include "geom/exact.hpp"
#include "judge/lower_bound.hpp"
#include "geom/order.hpp"
#include "geom/touching.hpp"
#include "planners/registry.hpp"

using namespace uavvlc;
using namespace uavvlc::geom;
using namespace uavvlc::judge;

namespace {

Scenario custom(Vec2 start, std::vector<Vec2> gus, double r, bool closed = false) {
  Scenario s;
  s.area_m = 100.0;
  s.start = start;
  s.gus = std::move(gus);
  s.service_radius_m = r;
  s.reception_radius_m = r;
  s.d_max_m = 2.0;
  s.K_up = 1000;
  s.closed_tour = closed;
  return s;
}

struct Flown {
  ReplayResult replay;
  PlanOutput plan;
};

Flown fly(const std::string& planner, const Scenario& s, std::uint64_t seed = 1, const nlohmann::json& params = {}) {
  auto p = make_planner(planner);
  if (!params.is_null()) p->set_params(params);
  Flown f;
  f.plan = p->solve(s, seed, TerminationCondition());
  f.replay = replay(s, f.plan.path);
  return f;
}

}  // namespace

TEST(CetspTouching, TwoNeighbourStepIsTheReflectionPoint) {
  const Disk d{{0, 0}, 1.0};
  const Vec2 p = two_neighbour_step({-10, 5}, {10, 5}, d);
  EXPECT_NEAR(p.x, 0.0, 1e-9);
  EXPECT_NEAR(p.y, 1.0, 1e-9);
  // Asymmetric: compare with a fine scan of the circle.
  const Vec2 a{-7, 3}, b{4, 9};
  const Vec2 q = two_neighbour_step(a, b, d);
  double best = INFINITY;
  for (int k = 0; k < 200000; ++k) {
    const double t = 2 * M_PI * k / 200000;
    const Vec2 c{std::cos(t), std::sin(t)};
    best = std::min(best, dist(a, c) + dist(c, b));
  }
  EXPECT_NEAR(dist(a, q) + dist(q, b), best, 1e-8);
  EXPECT_NEAR(norm(q), 1.0, 1e-12);
  // A segment through the disk: no detour.
  const Vec2 m = two_neighbour_step({-5, 0.5}, {5, 0.5}, d);
  EXPECT_NEAR(m.y, 0.5, 1e-12);
}

TEST(CetspTouching, DualCertificateMatchesThePrimal) {
  Rng rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Disk> d;
    const int n = 2 + static_cast<int>(rng.below(12));
    for (int k = 0; k < n; ++k) d.push_back({{rng.uniform(0, 100), rng.uniform(0, 100)}, rng.uniform(1, 8)});
    for (bool closed : {false, true}) {
      const auto t = optimise_touching({50, 50}, d, closed);
      for (std::size_t k = 0; k < t.order.size(); ++k)
        ASSERT_LE(dist(t.points[k], d[t.order[k]].c), d[t.order[k]].r * (1 + 1e-12));
      const double lb = fixed_order_lower_bound({50, 50}, d, closed, {});
      EXPECT_LE(lb, t.length * (1 + 1e-12));
      // Disks spread out (few crossings): the certificate is tight.
      if (t.order.size() == d.size() && t.active == n) {
        EXPECT_GT(lb, t.length * (1 - 1e-4)) << trial;
      }
    }
  }
}

TEST(CetspKnownOptimum, DisksOnALine) {
  // Start (10, 50), disks of radius 2 at x = 20, 30, ..., 60: fly straight to x = 58.
  std::vector<Vec2> g;
  for (int k = 1; k <= 5; ++k) g.push_back({10.0 + 10 * k, 50});
  const Scenario s = custom({10, 50}, {g[3], g[0], g[4], g[2], g[1]}, 2.0);
  const auto f = fly("cetsp", s);
  ASSERT_TRUE(f.replay.served_all);
  EXPECT_NEAR(f.replay.distance_m, 48.0, 1e-3);
  const auto lb = cetsp_lower_bound(s);
  EXPECT_NEAR(lb.value, 48.0, 1e-6);
  EXPECT_LE(lb.value, f.replay.distance_m);
  // Closed: there and back.
  Scenario c = s;
  c.closed_tour = true;
  const auto fc = fly("cetsp", c);
  ASSERT_TRUE(fc.replay.complete);
  EXPECT_NEAR(fc.replay.distance_m, 96.0, 1e-3);
  EXPECT_NEAR(cetsp_lower_bound(c).value, 96.0, 1e-6);
}

TEST(CetspKnownOptimum, DisksOnACircleClosedTour) {
  // n disks of radius r centred on a circle of radius R about (50, 50), the start at
  // a vertex of the inner regular polygon (circumradius R - r): the optimal closed
  // tour is that polygon, perimeter 2 n (R - r) sin(pi / n) (each vertex satisfies the
  // reflection condition by symmetry, and the cyclic order is optimal for points in
  // convex position).
  const double R = 30, r = 5;
  for (int n : {5, 6}) {
    std::vector<Vec2> g;
    for (int k = 0; k < n; ++k) g.push_back({50 + R * std::cos(2 * M_PI * k / n), 50 + R * std::sin(2 * M_PI * k / n)});
    const Vec2 start{50 + (R - r + 1e-7), 50};  // just inside disk 0
    const Scenario s = custom(start, g, r, true);
    const double opt = 2 * n * (R - r) * std::sin(M_PI / n);
    const auto f = fly("cetsp", s);
    ASSERT_TRUE(f.replay.complete);
    EXPECT_NEAR(f.replay.distance_m, opt, 1e-4 * opt) << n;
    const auto lb = cetsp_lower_bound(s);
    EXPECT_LE(lb.value, opt + 1e-9);
    EXPECT_GT(lb.value, 0.999 * opt) << "exact-subset bound " << lb.exact_subset;
  }
}

TEST(CetspKnownOptimum, OverlappingDisksMeetInALens) {
  // Three disks of radius 3 at (30, 50), (30, 52), (30, 48) from start (20, 50): the
  // nearest point of their common region is the lens vertex (30 - sqrt 5, 50).
  const Scenario s = custom({20, 50}, {{30, 52}, {30, 50}, {30, 48}}, 3.0);
  const double opt = 10 - std::sqrt(5.0);
  const auto f = fly("cetsp", s);
  ASSERT_TRUE(f.replay.served_all);
  EXPECT_NEAR(f.replay.distance_m, opt, 1e-4);
  const auto lb = cetsp_lower_bound(s);
  EXPECT_LE(lb.value, opt + 1e-9);
  EXPECT_GE(lb.value, lb.farthest * (1 - 1e-9));
  EXPECT_GT(lb.value, 0.99 * opt) << "exact-subset bound " << lb.exact_subset;
}

TEST(CetspKnownOptimum, DiskContainingTheStart) {
  const Scenario s = custom({20, 20}, {{21, 21}, {30, 20}}, 3.0);
  const auto f = fly("cetsp", s);
  ASSERT_TRUE(f.replay.served_all);
  EXPECT_NEAR(f.replay.distance_m, 7.0, 1e-4);
  EXPECT_NEAR(cetsp_lower_bound(s).value, 7.0, 1e-6);
  // Every disk contains the start: nothing to fly, bound 0.
  const Scenario z = custom({20, 20}, {{21, 21}, {19, 20}}, 3.0);
  const auto fz = fly("cetsp", z);
  EXPECT_TRUE(fz.replay.served_all);
  EXPECT_EQ(fz.replay.distance_m, 0.0);
  EXPECT_EQ(cetsp_lower_bound(z).value, 0.0);
}

TEST(CetspOrder, HeldKarpMatchesBruteForce) {
  Rng rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 1 + static_cast<int>(rng.below(7));
    std::vector<Vec2> p(n);
    for (auto& q : p) q = {rng.uniform(0, 10), rng.uniform(0, 10)};
    for (bool closed : {false, true}) {
      std::vector<int> o(n);
      for (int k = 0; k < n; ++k) o[k] = k;
      double brute = INFINITY;
      do brute = std::min(brute, order_length({0, 0}, p, o, closed));
      while (std::next_permutation(o.begin(), o.end()));
      const auto hk = held_karp_order({0, 0}, p, closed);
      EXPECT_NEAR(order_length({0, 0}, p, hk, closed), brute, 1e-9);
      auto nn = nearest_neighbour_order({0, 0}, p);
      improve_order({0, 0}, p, nn, closed);
      EXPECT_GE(order_length({0, 0}, p, nn, closed), brute - 1e-9);
    }
  }
}

static void expect_matches_exhaustive(const std::vector<int>& Is, int seeds, bool with_closed, int expected) {
  // Exhaustive: branch and bound over every order with optimised touching points
  // (pruning only by certified prefix bounds, so every order is covered).
  const Channel ch(preset("paper-calibrated"));
  int checked = 0;
  for (double r : {13.0, 7.0})
    for (int I : Is)
      for (int seed = 1; seed <= seeds; ++seed) {
        Scenario s = make_scenario(ch, I, 13.0, 100 + seed);
        s.service_radius_m = r;
        s.K_up = 1000;
        for (bool closed : {false, true}) {
          if (closed && !with_closed) continue;
          s.closed_tour = closed;
          std::vector<Disk> d;
          for (const auto& g : s.gus)
            if (dist2(g, s.start) > r * r) d.push_back({g, r});
          ExactOptions eo;
          eo.node_budget = 2000000;
          const auto ex = exact_cetsp(s.start, d, closed, eo);
          ASSERT_TRUE(ex.complete);
          const auto f = fly("cetsp", s, seed);
          ASSERT_TRUE(f.replay.complete);
          EXPECT_LE(f.replay.distance_m, ex.upper * 1.005) << "r=" << r << " I=" << I << " seed=" << seed
                                                           << " closed=" << closed;
          EXPECT_GE(f.replay.distance_m, ex.lower * (1 - 1e-9));
          ++checked;
        }
      }
  EXPECT_EQ(checked, expected);
}

TEST(CetspPlanner, MatchesExhaustiveSearchUpToEightGus) { expect_matches_exhaustive({4, 6, 8}, 2, true, 24); }

// I = 9, 10: the exhaustive search takes about 4 minutes on the project machine, so this
// runs on demand: unit_tests --gtest_also_run_disabled_tests --gtest_filter='*NineAndTen*'
TEST(CetspPlanner, DISABLED_MatchesExhaustiveSearchNineAndTenGus) { expect_matches_exhaustive({9, 10}, 1, false, 4); }

TEST(CetspLowerBound, NeverAboveAnyReplayedDistance) {
  Rng rng(11);
  const Channel ch(preset("paper-calibrated"));
  int runs = 0, positive = 0;
  for (int trial = 0; trial < 45; ++trial) {
    const int I = 1 + static_cast<int>(rng.below(30));
    Scenario s = make_scenario(ch, I, 13.0, 1000 + trial);
    s.service_radius_m = rng.uniform(2.0, 20.0);
    s.K_up = 1 + static_cast<int>(rng.below(3));
    s.closed_tour = trial % 3 == 0;
    s.start = {rng.uniform(0, 100), rng.uniform(0, 100)};
    LowerBoundOptions lo;
    lo.bnb_nodes = 300;  // a smaller tree than the default keeps the test fast; every part is exercised
    const auto lb = cetsp_lower_bound(s, lo);
    positive += lb.value > 0;
    for (const char* p : {"scan", "cetsp"}) {
      if (s.closed_tour && std::string(p) == "scan") continue;  // scan's path does not return
      const auto f = fly(p, s, trial, std::string(p) == "cetsp" ? nlohmann::json{{"starts", 3}, {"bnb_nodes", 200}, {"budget", 50}}
                                                          : nlohmann::json());
      ASSERT_TRUE(f.replay.complete) << p << " trial " << trial;
      EXPECT_LE(lb.value, f.replay.distance_m) << p << " trial " << trial << " I=" << I;
      ++runs;
    }
  }
  EXPECT_GT(runs, 55);
  EXPECT_GT(positive, 37);
}

TEST(CetspPlanner, DeterministicAndInsideTheArea) {
  const Channel ch(preset("paper-calibrated"));
  for (int seed = 1; seed <= 5; ++seed) {
    const Scenario s = make_scenario(ch, 30, 13.0, seed);
    const auto a = fly("cetsp", s, seed), b = fly("cetsp", s, seed);
    ASSERT_EQ(a.plan.path.size(), b.plan.path.size());
    for (std::size_t k = 0; k < a.plan.path.size(); ++k) ASSERT_EQ(a.plan.path[k], b.plan.path[k]);
    EXPECT_TRUE(a.replay.served_all);
    EXPECT_EQ(a.replay.refused_moves, 0);
    EXPECT_EQ(a.plan.info.at("repairs").get<int>(), 0);
    // Shorter than SCAN's boustrophedon by far.
    EXPECT_LT(a.replay.distance_m, fly("scan", s).replay.distance_m);
  }
}
