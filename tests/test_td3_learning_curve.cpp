// The convergence rule for learning curves that rise and may fall (learning_curve.hpp).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "planners/td3/learning_curve.hpp"

using namespace uavvlc::td3;

namespace {
// Rises linearly from 0 to 1 over `rise` episodes, holds 1 until `fall_at`, then falls
// linearly to `end_level` by episode n.
std::vector<double> rise_hold_fall(int n, int rise, int fall_at, double end_level) {
  std::vector<double> r(n);
  for (int e = 0; e < n; ++e) {
    if (e < rise) r[e] = static_cast<double>(e) / rise;
    else if (e < fall_at) r[e] = 1.0;
    else r[e] = 1.0 + (end_level - 1.0) * (e - fall_at) / static_cast<double>(n - 1 - fall_at);
  }
  return r;
}
}  // namespace

TEST(LearningCurve, ARisingThenFlatCurveConvergesWhereItReachesThePlateau) {
  const auto r = rise_hold_fall(2000, 1000, 2000, 1.0);
  const CurveSummary s = analyze_curve(r, std::vector<int>(2000, 3));
  EXPECT_EQ(s.window, 100);
  // MA_e >= 0.95 once the window's mean is there: about episode 1000 (rise) + a part of w.
  EXPECT_GT(s.convergence_episode, 950);
  EXPECT_LT(s.convergence_episode, 1060);
  EXPECT_EQ(s.convergence_steps, 3LL * s.convergence_episode);
  EXPECT_NEAR(s.final_drop, 0.0, 1e-12);
  EXPECT_NEAR(s.settled_episode, s.convergence_episode, 2);
}

TEST(LearningCurve, ACurveThatRisesAndFallsConvergesAtItsRiseNotAtItsEnd) {
  const auto r = rise_hold_fall(8000, 2000, 3000, 0.0);
  const CurveSummary s = analyze_curve(r, {});
  EXPECT_GT(s.convergence_episode, 1900);
  EXPECT_LT(s.convergence_episode, 2400);
  EXPECT_EQ(s.convergence_steps, -1);      // no lengths given
  EXPECT_GT(s.settled_episode, 7500);      // the old rule: meaningless here
  EXPECT_NEAR(s.final_drop, 1.0, 0.02);    // ends at its lowest level
  EXPECT_NEAR(s.peak_ma, 1.0, 1e-9);
}

TEST(LearningCurve, StepsCountTheSlotsOfTheEpisodesUpToConvergence) {
  std::vector<double> r(200, 1.0);
  for (int e = 0; e < 100; ++e) r[e] = 0.0;
  std::vector<int> len(200);
  for (int e = 0; e < 200; ++e) len[e] = e < 100 ? 300 : 50;  // long failing, short good episodes
  const CurveSummary s = analyze_curve(r, len);
  ASSERT_EQ(s.window, 10);
  EXPECT_EQ(s.convergence_episode, 110);  // the first window of ten 1.0s
  EXPECT_EQ(s.convergence_steps, 100LL * 300 + 10LL * 50);
}

TEST(LearningCurve, LastQuarterOscillationIsStdOverMean) {
  std::vector<double> r(400, 0.0);
  for (int e = 300; e < 400; ++e) r[e] = e % 2 == 0 ? 1.0 : 3.0;  // mean 2, std 1
  const CurveSummary s = analyze_curve(r, {});
  EXPECT_DOUBLE_EQ(s.last_quarter_mean, 2.0);
  EXPECT_DOUBLE_EQ(s.last_quarter_std, 1.0);
  EXPECT_DOUBLE_EQ(s.last_quarter_cv, 0.5);
}

TEST(LearningCurve, TooShortACurveHasNoConvergenceEpisode) {
  const CurveSummary s = analyze_curve(std::vector<double>(5, 1.0), {});
  EXPECT_EQ(s.convergence_episode, -1);
  EXPECT_EQ(s.convergence_steps, -1);
}

TEST(LearningCurve, LengthsOfAnotherSizeAreRejected) {
  EXPECT_THROW(
      {
        try {
          analyze_curve(std::vector<double>(20, 0.0), std::vector<int>(3, 1));
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("lengths"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
}

TEST(LearningCurve, AShorterWindowSeesAFastRiseThatTheBudgetsWindowAveragesAway) {
  // 8000 episodes that rise over the first 100 and then creep up by 1% to the end: the
  // budget's window (400) starts after the rise, so its range is the creep alone and its
  // convergence is late; a 20-episode window sees the rise and converges near episode 100.
  std::vector<double> r(8000);
  for (int e = 0; e < 8000; ++e) r[e] = e < 100 ? e / 100.0 : 1.0 + 0.01 * e / 7999.0;
  const CurveSummary wide = analyze_curve(r, {});
  const CurveSummary narrow = analyze_curve(r, {}, 20);
  EXPECT_EQ(wide.window, 400);
  EXPECT_EQ(narrow.window, 20);
  EXPECT_GT(wide.convergence_episode, 2000);  // 2571: where the creep comes within 5% of its own range
  EXPECT_GT(narrow.convergence_episode, 95);
  EXPECT_LT(narrow.convergence_episode, 130);
  EXPECT_THAT([&] { analyze_curve(r, {}, -1); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("window must be >= 0")));
  // A wider band is reached earlier on the rise: 80% of the range instead of 95%.
  const CurveSummary loose = analyze_curve(r, {}, 20, 0.2);
  EXPECT_LT(loose.convergence_episode, narrow.convergence_episode);
  EXPECT_GT(loose.convergence_episode, 75);
  for (const double band : {0.0, 1.0})
    EXPECT_THAT([&] { analyze_curve(r, {}, 20, band); },
                ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("band must be in (0, 1)")))
        << band;
}
