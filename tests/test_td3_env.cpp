// The TD3 environment: state layout, action mapping, and the pheromone reward of
// Eqs. (6), (12), (13) on hand-placed GUs.
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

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
  // Away (west): d 16 -> 18, still in the annulus: the same amount is lost (the approaching sign, docs/paper.md).
  env.step(action(M_PI, 1.0), s2);
  EXPECT_NEAR(env.zeta(), 0.18 - 0.2 - 0.02, 1e-9);
  // The original reward (rho = 0): only the per-slot loss.
  rw.rho = 0.0;
  PheromoneEnv plain(sc, rw, 100);
  plain.reset(s);
  plain.step(action(2 * M_PI, 1.0), s2);
  EXPECT_NEAR(plain.zeta(), -0.02, 1e-12);
}

// To and fro across the reception radius (22.52 m): from 23.5 m in to 21.5 m, then out again.
// Eq. (13) as printed pays each step in (+rho * 2) and not the step out; the clamped form
// pays the step in only for the part inside the annulus and takes it back on the way out.
TEST(Td3Env, PrintedKappaConPaysALoopAcrossTheReceptionRadiusAndTheClampedFormDoesNot) {
  Scenario sc = two_gus();
  sc.start = {50 + 18 - 23.5, 50};  // 23.5 m west of GU 0
  PheromoneReward rw;
  rw.kappa_dis = 0.0;
  for (const bool clamped : {false, true}) {
    rw.con_clamped = clamped;
    PheromoneEnv env(sc, rw, 100);
    VecF s, s2;
    env.reset(s);
    for (int k = 0; k < 10; ++k) {
      env.step(action(2 * M_PI, 1.0), s2);  // east, 2 m closer
      env.step(action(M_PI, 1.0), s2);      // west, back to 23.5 m
    }
    // Printed: 2 m paid per loop, never given back; clamped: every loop sums to 0.
    EXPECT_NEAR(env.zeta(), clamped ? 0.0 : 10 * 0.1 * 2.0, 1e-9) << (clamped ? "clamped" : "printed");
  }
  // Inside the annulus both forms pay rho per metre, towards and away alike.
  rw.con_clamped = true;
  PheromoneEnv env(sc, rw, 100);
  VecF s, s2;
  env.reset(s);
  env.step(action(2 * M_PI, 1.0), s2);  // 23.5 -> 21.5: only the 1.02 m inside count
  EXPECT_NEAR(env.zeta(), 0.1 * (sc.reception_radius_m - 21.5), 1e-9);
  env.step(action(2 * M_PI, 1.0), s2);  // 21.5 -> 19.5
  EXPECT_NEAR(env.zeta(), 0.1 * (sc.reception_radius_m - 19.5), 1e-9);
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

// action = vector: heading atan2(a_1, a_0), speed min(1, |a|); no seam due east.
TEST(Td3Env, VectorActionIsAPlanarDirectionAndSpeed) {
  const Scenario sc = two_gus();
  Encoding enc;
  enc.vector_action = true;
  PheromoneEnv env(sc, {}, 100, enc), angle(sc, {}, 100);
  VecF a(2);
  a << 0.0f, 0.5f;  // north at half speed
  auto [th, v] = env.command(a);
  EXPECT_NEAR(th, M_PI / 2, 1e-12);
  EXPECT_NEAR(v, 0.5, 1e-7);
  a << -1.0f, -1.0f;  // south-west, |a| = sqrt 2 clipped to full speed
  std::tie(th, v) = env.command(a);
  EXPECT_NEAR(th, -3 * M_PI / 4, 1e-12);
  EXPECT_DOUBLE_EQ(v, 1.0);
  a << 0.0f, 0.0f;  // hover
  EXPECT_DOUBLE_EQ(env.command(a).second, 0.0);
  // Headings just either side of east are neighbouring actions (the angle encoding puts
  // them at a_0 = -1 and a_0 = +1).
  a << 1.0f, 0.01f;
  const double up = env.command(a).first;
  a << 1.0f, -0.01f;
  EXPECT_NEAR(up - env.command(a).first, 0.02, 1e-4);
  // The paper's angle encoding is unchanged by default.
  a << 0.0f, 1.0f;
  EXPECT_NEAR(angle.command(a).first, M_PI, 1e-12);
  EXPECT_DOUBLE_EQ(angle.command(a).second, 1.0);
  // A step moves the UAV as commanded: east at full speed from (50, 50).
  VecF s, s2;
  env.reset(s);
  a << 1.0f, 0.0f;
  env.step(a, s2);
  EXPECT_NEAR(env.mission().position().x, 52.0, 1e-9);
  EXPECT_NEAR(env.mission().position().y, 50.0, 1e-9);
}

// nearest_k: relative positions of the k nearest unserved GUs, nearest first, with a
// presence flag; zeros once fewer than k remain.
TEST(Td3Env, NearestKFeaturesListUnservedGusNearestFirst) {
  Scenario sc = two_gus();
  sc.gus = {{50 + 30, 50}, {50, 50 + 14.5}, {10, 90}};  // GU 1 is served after one slot north
  Encoding enc;
  enc.nearest_k = 3;
  PheromoneEnv env(sc, {}, 100, enc);
  VecF s, s2;
  env.reset(s);
  ASSERT_EQ(env.state_dim(), 2 * 3 + 3 + 9);
  ASSERT_EQ(s.size(), env.state_dim());
  const int f = 2 * 3 + 3;
  EXPECT_FLOAT_EQ(s(f + 0), 0.0f);  // GU 1: (0, +14.5) / 100
  EXPECT_FLOAT_EQ(s(f + 1), 0.145f);
  EXPECT_FLOAT_EQ(s(f + 2), 1.0f);
  EXPECT_FLOAT_EQ(s(f + 3), 0.30f);  // GU 0
  EXPECT_FLOAT_EQ(s(f + 4), 0.0f);
  EXPECT_FLOAT_EQ(s(f + 6), -0.40f);  // GU 2
  EXPECT_FLOAT_EQ(s(f + 7), 0.40f);
  VecF a(2);
  a(0) = -0.5f;  // theta = pi (a_0 + 1) = pi / 2: north
  a(1) = 1.0f;
  env.step(a, s2);
  ASSERT_TRUE(env.mission().served(1));
  EXPECT_FLOAT_EQ(s2(f + 0), 0.30f);  // GU 0 is now the nearest unserved
  EXPECT_FLOAT_EQ(s2(f + 1), -0.02f);
  EXPECT_FLOAT_EQ(s2(f + 5), 1.0f);   // GU 2 second
  EXPECT_FLOAT_EQ(s2(f + 6), 0.0f);   // third slot empty
  EXPECT_FLOAT_EQ(s2(f + 7), 0.0f);
  EXPECT_FLOAT_EQ(s2(f + 8), 0.0f);
}

// rho_guide: potential-based shaping on g = max(0, nearest unserved distance - reception
// radius). It pays for approaching an isolated GU and, summed over a mission, depends
// only on the start.
TEST(Td3Env, GuideShapingIsPotentialBased) {
  Scenario sc = two_gus();
  sc.start = {10, 10};
  sc.gus = {{10 + 40, 10}};  // 40 m east: g_0 = 40 - 22.516
  PheromoneReward rw;
  rw.rho = 0.0;
  rw.kappa_dis = 0.0;
  rw.rho_guide = 0.5;
  PheromoneEnv env(sc, rw, 1000);
  VecF s, s2, a(2);
  env.reset(s);
  const double g0 = 40.0 - sc.reception_radius_m;
  a << 1.0f, 1.0f;  // angle encoding: heading 2 pi (east), full speed
  env.step(a, s2);
  EXPECT_NEAR(env.zeta(), 0.5 * 2.0, 1e-9);  // 2 m closer, still beyond reception
  a << 0.0f, 1.0f;                          // west: the gain is given back
  env.step(a, s2);
  EXPECT_NEAR(env.zeta(), 0.0, 1e-9);
  // A detour north, then straight to the GU: the shaping sums to rho_guide g_0.
  a << -0.5f, 1.0f;
  for (int k = 0; k < 5; ++k) env.step(a, s2);
  EnvStep st;
  for (int k = 0; k < 200 && !st.terminal; ++k) {
    const Vec2 p = env.mission().position(), d = sc.gus[0] - p;
    a(0) = static_cast<float>(std::atan2(d.y, d.x) / M_PI - 1.0);
    if (a(0) < -1.0f) a(0) += 2.0f;
    st = env.step(a, s2);
  }
  ASSERT_TRUE(st.terminal);
  EXPECT_NEAR(env.zeta(), 0.5 * g0 + 1.0, 1e-9);  // shaping + kappa_cov for the one GU served
}

// g_n is taken after the slot: at the UAV's new position and over the GUs still unserved.
// Here the slot serves the GU inside reception (g_{n-1} = 0), so g_n is the far GU's gap.
TEST(Td3Env, GuideAfterASlotUsesTheNewPositionAndTheGusStillUnserved) {
  Scenario sc = two_gus();
  sc.gus[0] = {50 + 14.5, 50};  // served after one 2 m slot east
  PheromoneReward rw;
  rw.rho = 0.0;
  rw.kappa_dis = 0.0;
  rw.rho_guide = 0.5;
  PheromoneEnv env(sc, rw, 1000);
  VecF s, s2;
  env.reset(s);
  const EnvStep st = env.step(action(0.0, 1.0), s2);  // east, full speed, towards GU 0
  ASSERT_EQ(st.slot.served_now, 1);
  ASSERT_TRUE(env.mission().served(0));
  const double g_n = dist(env.mission().position(), sc.gus[1]) - sc.reception_radius_m;
  ASSERT_GT(g_n, 0.0);
  EXPECT_NEAR(env.zeta(), rw.kappa_cov + rw.rho_guide * (0.0 - g_n), 1e-9);
}
