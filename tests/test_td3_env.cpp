// The TD3 environment: state layout, action mapping, and the pheromone reward of
// Eqs. (6), (12), (13) on hand-placed GUs.
#include <gtest/gtest.h>

#include <cmath>

#include "env/channel.hpp"
#include "planners/td3/pheromone_env.hpp"

using namespace uavvlc;
using namespace uavvlc::td3;

namespace {

// Service radius 13 m, reception radius 22.5 m (paper-calibrated at h* = 13 m).
Scenario two_gus() {
  const Channel ch(preset("paper-calibrated"));
  Scenario s = make_scenario(ch, 2, ch.optimal_altitude(), 1);
  s.start = {50, 50};
  s.gus = {{50 + 18, 50}, {10, 90}};  // GU 0 in the reception annulus, GU 1 far away
  return s;
}

VecF action(double heading, double speed) {
  VecF a(2);
  a(0) = static_cast<float>(heading / M_PI - 1.0);
  a(1) = static_cast<float>(2.0 * speed - 1.0);
  return a;
}

}  // namespace

TEST(Td3Env, ActionMapping) {
  EXPECT_DOUBLE_EQ(PheromoneEnv::heading(-1.0f), 0.0);
  EXPECT_DOUBLE_EQ(PheromoneEnv::heading(1.0f), 2 * M_PI);
  EXPECT_DOUBLE_EQ(PheromoneEnv::speed_frac(-1.0f), 0.0);
  EXPECT_DOUBLE_EQ(PheromoneEnv::speed_frac(1.0f), 1.0);
}

TEST(Td3Env, StateIsCoverageServiceNormalisedPositionAndPheromone) {
  const Scenario sc = two_gus();
  PheromoneEnv env(sc, {}, 100);
  VecF s;
  env.reset(s);
  ASSERT_EQ(s.size(), 2 * 2 + 3);
  EXPECT_EQ(s(0), 0.0f);
  EXPECT_EQ(s(2), 0.0f);
  EXPECT_FLOAT_EQ(s(4), 0.5f);
  EXPECT_FLOAT_EQ(s(5), 0.5f);
  EXPECT_FLOAT_EQ(s(6), 0.0f);  // r_tanh(zeta_0 = 0)
}

TEST(Td3Env, ApproachingInsideTheReceptionAnnulusEarnsRhoPerMetre) {
  const Scenario sc = two_gus();
  PheromoneReward rw;
  rw.kappa_cov = 1.0;
  rw.kappa_dis = 0.02;
  rw.rho = 0.1;
  PheromoneEnv env(sc, rw, 100);
  VecF s, s2;
  env.reset(s);
  // Towards GU 0 (east) at full speed: d goes 18 -> 16, inside (13, 22.5]: +0.1 * 2 - 0.02.
  auto st = env.step(action(2 * M_PI, 1.0), s2);  // heading 2 pi = east
  EXPECT_NEAR(env.zeta(), 0.2 - 0.02, 1e-9);
  EXPECT_NEAR(st.reward, env.r_tanh(env.zeta()), 1e-6);
  EXPECT_NEAR(env.r_tanh(0.18), std::tanh(0.18 / (2 * 2 * 1.0)), 1e-12);
  // Away (west): d 16 -> 18, still in the annulus: the same amount is lost (sign of paper-notes).
  env.step(action(M_PI, 1.0), s2);
  EXPECT_NEAR(env.zeta(), 0.18 - 0.2 - 0.02, 1e-9);
  // The original reward (rho = 0): only the per-slot loss.
  rw.rho = 0.0;
  PheromoneEnv plain(sc, rw, 100);
  plain.reset(s);
  plain.step(action(2 * M_PI, 1.0), s2);
  EXPECT_NEAR(plain.zeta(), -0.02, 1e-12);
}

TEST(Td3Env, ServingAddsKappaCovAndCompletionAddsRdis) {
  Scenario sc = two_gus();
  sc.gus = {{50 + 14.5, 50}};  // one GU, 14.5 m east: served after one 2 m slot (d = 12.5 <= 13)
  PheromoneReward rw;
  rw.rho = 0.1;
  PheromoneEnv env(sc, rw, 100);
  VecF s, s2;
  env.reset(s);
  const auto st = env.step(action(2 * M_PI, 1.0), s2);
  EXPECT_TRUE(st.terminal);
  EXPECT_FALSE(st.truncated);
  // No kappa_con: the GU is served, so delta = 0 (Eq. 13), and d is inside the service radius.
  EXPECT_NEAR(env.zeta(), 1.0 - 0.02, 1e-9);
  EXPECT_NEAR(st.reward, env.r_tanh(env.zeta()) + 1.0 / 2.0, 1e-6);  // r_dis = 1 / 2 m
  EXPECT_EQ(s2(0), 1.0f);                                          // b
  EXPECT_EQ(s2(1), 1.0f);                                          // c
}

TEST(Td3Env, RefusedMoveCostsPobAndTheCapTruncates) {
  Scenario sc = two_gus();
  sc.start = {0, 0};
  PheromoneReward rw;
  rw.P_ob = 0.5;
  PheromoneEnv env(sc, rw, 2);
  VecF s, s2;
  env.reset(s);
  auto st = env.step(action(M_PI, 1.0), s2);  // west from the corner: refused
  EXPECT_TRUE(st.slot.refused);
  EXPECT_NEAR(env.zeta(), -0.02 - 0.5, 1e-12);
  EXPECT_FALSE(st.truncated);
  st = env.step(action(M_PI / 4, 1.0), s2);
  EXPECT_TRUE(st.truncated);
  EXPECT_FALSE(st.terminal);
}

// reward_form = difference: each slot pays the change of r_tanh(zeta), so the
// undiscounted return telescopes to r_tanh(zeta_final) + kappa_r_dis r_dis; the
// level form pays r_tanh(zeta_n) itself.
TEST(Td3Env, DifferenceFormTelescopesToTheFinalPheromone) {
  Scenario sc = two_gus();
  sc.gus = {{50 + 20.5, 50}};  // 20.5 m east: in the annulus, served after 4 slots east (d = 12.5)
  PheromoneReward rw;
  rw.rho = 0.1;
  rw.difference = true;
  rw.kappa_r_dis = 10.0;
  PheromoneReward lv = rw;
  lv.difference = false;
  PheromoneEnv env(sc, rw, 100), level(sc, lv, 100);
  VecF s, s2, t, t2;
  env.reset(s);
  level.reset(t);
  double ret = 0.0, prev = 0.0;
  EnvStep st, lt;
  for (int k = 0; k < 4; ++k) {
    st = env.step(action(0.0, 1.0), s2);
    lt = level.step(action(0.0, 1.0), t2);
    EXPECT_NEAR(env.zeta(), level.zeta(), 1e-12);  // the pheromone itself does not depend on the form
    const double bonus = st.terminal ? 10.0 / 8.0 : 0.0;
    EXPECT_NEAR(st.reward, env.r_tanh(env.zeta()) - prev + bonus, 1e-6);
    EXPECT_NEAR(lt.reward, level.r_tanh(level.zeta()) + bonus, 1e-6);
    prev = env.r_tanh(env.zeta());
    ret += st.reward;
  }
  ASSERT_TRUE(st.terminal);
  EXPECT_NEAR(ret, env.r_tanh(env.zeta()) + 10.0 / 8.0, 1e-5);
  // zeta: 3 slots of +0.2 approach (20.5 -> 14.5) and the serving slot, minus 4 kappa_dis.
  EXPECT_NEAR(env.zeta(), 3 * 0.2 + 1.0 - 4 * 0.02, 1e-9);
}
