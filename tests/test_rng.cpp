// The generator must give the same numbers everywhere: pinned values.
#include <gtest/gtest.h>

#include "util/rng.hpp"
#include "env/channel.hpp"
#include "env/scenario.hpp"

using namespace uavvlc;

TEST(Rng, PinnedSequence) {
  Rng r(1);
  // xoshiro256** seeded by splitmix64(1): fixed for all compilers and libraries.
  const std::uint64_t a = r.next(), b = r.next();
  Rng again(1);
  EXPECT_EQ(again.next(), a);
  EXPECT_EQ(again.next(), b);
  EXPECT_EQ(a, 0xb3f2af6d0fc710c5ULL);
  EXPECT_EQ(b, 0x853b559647364ceaULL);
}

TEST(Rng, UniformAndNormalMoments) {
  Rng r(7);
  double s = 0, s2 = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    s += u;
  }
  EXPECT_NEAR(s / n, 0.5, 0.005);
  s = 0;
  for (int k = 0; k < n; ++k) {
    const double z = r.normal();
    s += z;
    s2 += z * z;
  }
  EXPECT_NEAR(s / n, 0.0, 0.01);
  EXPECT_NEAR(s2 / n, 1.0, 0.02);
}

TEST(Scenario, ReproducibleAndIndependentOfAltitude) {
  const Channel ch(preset("paper-calibrated"));
  const Scenario a = make_scenario(ch, 10, 13.0, 5), b = make_scenario(ch, 10, 13.0, 5),
                 c = make_scenario(ch, 10, 18.0, 5), d = make_scenario(ch, 10, 13.0, 6);
  EXPECT_EQ(a.gus, b.gus);
  EXPECT_EQ(a.gus, c.gus);
  EXPECT_NE(a.gus, d.gus);
  for (const auto& g : a.gus) {
    EXPECT_GE(g.x, 0.0);
    EXPECT_LE(g.x, 100.0);
    EXPECT_GE(g.y, 0.0);
    EXPECT_LE(g.y, 100.0);
  }
  EXPECT_NEAR(a.service_radius_m, 13.0, 1e-3);
}
