// The order branch and bound (geom/order_bnb.hpp) against the exhaustive
// search of exact.hpp on small random instances, its behaviour when stopped early or
// pruned by a given upper bound, and the iterated local search of ils.hpp.
#include <gtest/gtest.h>

#include <algorithm>

#include "util/rng.hpp"
#include "geom/exact.hpp"
#include "geom/ils.hpp"
#include "geom/order_bnb.hpp"

using namespace uavvlc;
using namespace uavvlc::geom;

namespace {

OrderBnbOptions bnb_options(long node_budget, double upper) {
  OrderBnbOptions o;
  o.node_budget = node_budget;
  o.upper = upper;
  return o;
}

struct Instance {
  Vec2 start;
  std::vector<Disk> disks;
  bool closed;
};

// n disks of one random radius in [1, 12] in a 60 m square; none contains the start.
Instance random_instance(Rng& rng, int n, bool closed) {
  Instance in{{rng.uniform(0, 60), rng.uniform(0, 60)}, {}, closed};
  const double r = rng.uniform(1, 12);
  while (static_cast<int>(in.disks.size()) < n) {
    const Vec2 c{rng.uniform(0, 60), rng.uniform(0, 60)};
    if (dist(c, in.start) > r) in.disks.push_back({c, r});
  }
  return in;
}

ExactResult exhaustive(const Instance& in) {
  ExactOptions eo;
  eo.node_budget = 100000000;
  return exact_cetsp(in.start, in.disks, in.closed, eo);
}

}  // namespace

TEST(CetspOrderBnb, EqualsTheExhaustiveOptimumWhereItCompletes) {
  Rng rng(21);
  int checked = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const Instance in = random_instance(rng, 3 + trial % 4, trial % 2 == 0);
    const auto ex = exhaustive(in);
    ASSERT_TRUE(ex.complete);
    const auto b = order_bnb(in.start, in.disks, in.closed, bnb_options(1000000, 0));
    ASSERT_TRUE(b.complete) << trial;
    EXPECT_LE(b.lower, ex.upper * (1 + 1e-9)) << trial;  // a bound: never above the optimum
    EXPECT_GE(b.lower, ex.upper * (1 - 1e-6)) << trial;  // and equal to it when complete
    EXPECT_NEAR(b.upper, ex.upper, 1e-6 * ex.upper) << trial;
    ++checked;
  }
  EXPECT_EQ(checked, 24);
}

TEST(CetspOrderBnb, StoppedByItsBudgetItStaysBelowTheOptimum) {
  Rng rng(22);
  for (int trial = 0; trial < 8; ++trial) {
    const Instance in = random_instance(rng, 7, trial % 2 == 1);
    const double opt = exhaustive(in).upper;
    for (long nodes : {1L, 5L, 30L}) {
      const auto b = order_bnb(in.start, in.disks, in.closed, bnb_options(nodes, 0));
      EXPECT_LE(b.lower, opt * (1 + 1e-9)) << trial << " nodes " << nodes;
      EXPECT_GE(b.upper, opt * (1 - 1e-9)) << trial;  // leaves are feasible tours
    }
  }
}

TEST(CetspOrderBnb, PruningWithTheOptimumAsUpperBoundKeepsTheBoundValid) {
  Rng rng(23);
  for (int trial = 0; trial < 8; ++trial) {
    const Instance in = random_instance(rng, 6, trial % 2 == 0);
    const double opt = exhaustive(in).upper;
    const auto b = order_bnb(in.start, in.disks, in.closed, bnb_options(1000000, opt));
    EXPECT_TRUE(b.complete);
    EXPECT_LE(b.lower, opt * (1 + 1e-9)) << trial;
    EXPECT_GE(b.lower, opt * (1 - 1e-6)) << trial;
  }
}

TEST(CetspOrderBnb, OrderAlongTheBestTourListsEveryDiskOnce) {
  Rng rng(24);
  const Instance in = random_instance(rng, 9, false);
  const auto b = order_bnb(in.start, in.disks, in.closed, bnb_options(1000000, 0));
  ASSERT_FALSE(b.best.order.empty());
  auto order = order_along(in.start, in.disks, b.best, in.closed);
  ASSERT_EQ(order.size(), in.disks.size());
  std::sort(order.begin(), order.end());
  for (int k = 0; k < static_cast<int>(order.size()); ++k) EXPECT_EQ(order[k], k);
}

TEST(CetspIls, NeverLongerThanItsStartAndTheSameForTheSameSeed) {
  Rng gen(25);
  for (int trial = 0; trial < 6; ++trial) {
    const Instance in = random_instance(gen, 25, trial % 2 == 0);
    const TouchingResult start = optimise_touching(in.start, in.disks, in.closed);  // the input order
    std::vector<TouchingResult> runs;
    for (int rep = 0; rep < 2; ++rep) {
      Rng rng(7);
      IlsOptions opt;
      opt.kicks = 60;
      runs.push_back(iterated_local_search(in.start, in.disks, start, in.closed, opt, rng, [] { return false; }));
    }
    EXPECT_LE(runs[0].length, start.length);
    EXPECT_EQ(runs[0].order, runs[1].order);
    EXPECT_EQ(runs[0].length, runs[1].length);
    ASSERT_EQ(runs[0].order.size(), in.disks.size());
    for (std::size_t k = 0; k < runs[0].order.size(); ++k) {
      const Disk& d = in.disks[runs[0].order[k]];
      EXPECT_LE(dist(runs[0].points[k], d.c), d.r * (1 + 1e-9));  // every point in its disk
    }
  }
}
