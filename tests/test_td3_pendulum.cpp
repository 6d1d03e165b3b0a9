// The TD3 engine on a task with a known answer: Gymnasium's Pendulum-v1
// (tools/pendulum/pendulum.hpp). The dynamics are checked against values computed
// from Gymnasium's formulas; the learning test runs the TD3 authors' protocol at a small
// budget (64-wide nets, 1000 warm-up steps, 9000 steps in all, about 6 s) and fails if the
// engine stops learning: the untrained actor scores about -1500 per episode, the trained one
// must average better than -400 over the evaluations at 8000 and 9000 steps. The full
// 256x256 curve: the td3_pendulum tool (docs/paper-budget.md).
#include <gtest/gtest.h>

#include <cmath>

#include "util/rng.hpp"
#include "tools/pendulum/pendulum.hpp"

using namespace uavvlc;
using namespace uavvlc::td3;

TEST(Pendulum, OneStepFollowsGymnasiumsSemiImplicitEuler) {
  Pendulum p;
  p.set_state(1.0, 0.5);
  EXPECT_NEAR(p.step(0.5), -1.026, 1e-12);  // u = 1: 1 + 0.1 * 0.25 + 0.001
  EXPECT_NEAR(p.theta_dot(), 1.2811032386059225, 1e-12);
  EXPECT_NEAR(p.theta(), 1.064055161930296, 1e-12);
}

TEST(Pendulum, CostUsesTheNormalisedAngleAndTheClippedTorque) {
  Pendulum p;
  p.set_state(2.0 * M_PI + 0.1, -7.95);
  EXPECT_NEAR(p.step(3.0), -6.33425, 1e-9);  // a = 3 is clipped to u = 2; theta counts as 0.1
  EXPECT_NEAR(p.theta_dot(), -7.57512493751488, 1e-12);
}

TEST(Pendulum, SpeedIsClippedToEight) {
  Pendulum p;
  p.set_state(-1.5, -7.9);
  EXPECT_NEAR(p.step(-1.0), -(2.25 + 0.1 * 7.9 * 7.9 + 0.004), 1e-12);
  EXPECT_DOUBLE_EQ(p.theta_dot(), -8.0);
  EXPECT_NEAR(p.theta(), -1.9, 1e-12);
}

TEST(Pendulum, EpisodesAreTruncatedAfterTwoHundredSteps) {
  Pendulum p;
  Rng rng(3);
  p.reset(rng);
  EXPECT_LE(std::abs(p.theta()), M_PI);
  EXPECT_LE(std::abs(p.theta_dot()), 1.0);
  for (int t = 0; t < 199; ++t) {
    p.step(0.0);
    EXPECT_FALSE(p.truncated());
  }
  p.step(0.0);
  EXPECT_TRUE(p.truncated());
  const VecF o = p.observe();
  EXPECT_NEAR(o(0) * o(0) + o(1) * o(1), 1.0, 1e-6);
}

TEST(Pendulum, Td3WithTheAuthorsProtocolLearnsToSwingUpAtASmallBudget) {
  PendulumProtocol p;
  p.hidden = {64, 64};
  p.start_steps = 1000;
  p.total_steps = 9000;
  p.eval_every = 1000;
  const auto curve = train_pendulum(p, 1);
  ASSERT_EQ(curve.size(), 10u);
  EXPECT_LT(curve.front().mean_return, -1000.0) << "the untrained actor should not balance";
  // Measured: -205.6 at 8000 and -173.2 at 9000 steps (seed 2: -125.8, -102.3).
  const double late = 0.5 * (curve[8].mean_return + curve[9].mean_return);
  EXPECT_GT(late, -400.0) << "TD3 no longer learns Pendulum";
}

TEST(Pendulum, TrainingIsReproducibleForASeed) {
  PendulumProtocol p;
  p.hidden = {16, 16};
  p.batch = 32;
  p.start_steps = 200;
  p.total_steps = 600;
  p.eval_every = 300;
  p.eval_episodes = 1;
  const auto a = train_pendulum(p, 7), b = train_pendulum(p, 7);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].mean_return, b[k].mean_return);
}
