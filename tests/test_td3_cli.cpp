// bench_all --td3-episodes: sets the episodes of all three td3 planners; the run's
// JSON carries the learning curve and the training time.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/cli_util.hpp"

namespace fs = std::filesystem;
using namespace uavvlc::testing;

TEST(Td3Cli, EpisodesFlagReachesEveryVariantAndTheJson) {
  const auto dir = temp_dir("td3cli");
  const auto out = dir / "td3.json";
  const auto r = run_bench_all(
      "--planners td3,td3-plain --gu-counts 4 --seeds 1 --td3-episodes 3 --set planners.td3.step_cap=40 "
      "--set planners.td3-plain.step_cap=40 --set planners.td3.learning_starts=50 "
      "--set planners.td3-plain.learning_starts=50 --set planners.td3.batch=32 --set planners.td3-plain.batch=32 "
      "--quiet --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto doc = read_json(out);
  EXPECT_EQ(doc["config"]["planners"]["td3"]["episodes"], 3);
  EXPECT_EQ(doc["config"]["planners"]["td3-plain"]["episodes"], 3);
  ASSERT_EQ(doc["runs"].size(), 2u);
  for (const auto& run : doc["runs"]) {
    EXPECT_EQ(run["info"]["learning_curve"]["episode_return"].size(), 3u);
    EXPECT_TRUE(run["info"].contains("train_time_s"));
    EXPECT_TRUE(run.contains("served_all"));
  }
  fs::remove_all(dir);
}

TEST(Td3Cli, EpisodesFlagOutOfRangeExitsTwo) {
  const auto r = run_bench_all("--planners td3 --td3-episodes 0 --quiet --out /tmp/uavvlc_td3_never.json");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--td3-episodes"), std::string::npos) << r.output;
}
