// `bench_all score`: the paths file reader (bench/lib/score.*). Python's json.dump writes NaN,
// Infinity and -Infinity; they are refused naming the entry and the field, never a bare JSON
// parse error, and the free-form parts of an entry stay finite and shallow.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "bench/lib/score.hpp"
#include "util/errors.hpp"

using namespace uavvlc;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {

// A paths file of two entries on the default 100 m area; `second` is the second entry's tail.
std::string paths_text(const std::string& second) {
  return R"({"schema": "uavvlc.paths/1", "paths": [)"
         R"({"planner": "mine", "gu_count": 4, "altitude": "opt", "seed": 1, "waypoints": [[0.0, 0.0], [50.0, 50.0]]},)"
         R"({"planner": "mine", "gu_count": 4, "altitude": "opt", "seed": 2, )" +
         second + "}]}";
}

void score_text(const std::string& text) { (void)score_paths(parse_paths_text(text, "p.json"), false); }

}  // namespace

TEST(PathsFile, ANanCoordinateWrittenByPythonNamesTheEntryTheWaypointAndTheAxis) {
  EXPECT_THAT([] { score_text(paths_text(R"("waypoints": [[0.0, 0.0], [NaN, 3.0]])")); },
              ThrowsMessage<InputError>(
                  HasSubstr("paths[1].waypoints[1][0]: NaN is not a number; allowed: finite coordinates in [0, 100]")));
  EXPECT_THAT([] { score_text(paths_text(R"("waypoints": [[0.0, 0.0], [3.0, -Infinity]])")); },
              ThrowsMessage<InputError>(HasSubstr("paths[1].waypoints[1][1]: -Infinity is not a number")));
}

TEST(PathsFile, InfinityInAnyNumberFieldNamesThatField) {
  const std::string wp = R"("waypoints": [[0.0, 0.0]])";
  EXPECT_THAT([&] { score_text(paths_text(wp + R"(, "plan_time_s": Infinity)")); },
              ThrowsMessage<InputError>(HasSubstr("paths[1].plan_time_s: Infinity is not a number; allowed: a number of seconds >= 0")));
  EXPECT_THAT([&] { score_text(paths_text(wp + R"(, "info": {"loss": [1, NaN]})")); },
              ThrowsMessage<InputError>(HasSubstr("paths[1].info.loss[1]: NaN is not a number")));
  EXPECT_THAT([] { score_text(R"({"schema": "uavvlc.paths/1", "config": {"env": {"D_m": NaN}}, "paths": []})"); },
              ThrowsMessage<InputError>(HasSubstr("config.env.D_m: NaN is not a number")));
  EXPECT_THAT([] { score_text(paths_text(R"("waypoints": [[0.0, 0.0]], "seed": NaN)")); },
              ThrowsMessage<InputError>(HasSubstr("paths[1].seed: NaN is not a number; allowed: an integer in [1, 100000]")));
}

TEST(PathsFile, NanInsideAStringOrWhereNoValueMayStandIsNotANumber) {
  // A planner named "NaN" is a name; NaN as an object key is still malformed JSON.
  EXPECT_NO_THROW(score_text(R"({"schema": "uavvlc.paths/1", "config": {"lower_bound": false}, "paths": [)"
                             R"({"planner": "NaN", "gu_count": 3, "altitude": "opt", "seed": 1, "waypoints": [[0, 0]]}]})"));
  EXPECT_THAT([] { (void)parse_paths_text(R"({"schema": "uavvlc.paths/1", "paths": [{NaN: 1}]})", "p.json"); },
              ThrowsMessage<InputError>(HasSubstr("p.json: malformed JSON")));
  EXPECT_THAT([] { (void)parse_paths_text(R"({"a": NaNa})", "p.json"); },
              ThrowsMessage<InputError>(HasSubstr("malformed JSON")));
  EXPECT_THAT([] { (void)parse_paths_text(R"({"a": 1e999})", "p.json"); },
              ThrowsMessage<InputError>(HasSubstr("malformed JSON")));
}

TEST(PathsFile, DeeplyNestedInfoIsRefusedBeforeTheWriterRecursesIntoIt) {
  std::string deep;
  for (int k = 0; k < 100000; ++k) deep += "[";
  deep += "1";
  for (int k = 0; k < 100000; ++k) deep += "]";
  EXPECT_THAT([&] { score_text(paths_text(R"("waypoints": [[0.0, 0.0]], "info": {"x": )" + deep + "}")); },
              ThrowsMessage<InputError>(HasSubstr("paths[1].info.x[0]")));
  EXPECT_THAT([&] { score_text(paths_text(R"("waypoints": )" + deep)); },
              ThrowsMessage<InputError>(HasSubstr("paths[1].waypoints[0]: an array of 1 must be [x, y]")));
}

TEST(PathsFile, AValidFileIsScoredOneRunPerEntry) {
  const auto doc = parse_paths_text(paths_text(R"("waypoints": [[0.0, 0.0], [100.0, 100.0]])"), "p.json");
  EXPECT_EQ(check_paths(doc), 2u);
  EXPECT_EQ(score_paths(doc, false).at("runs").size(), 2u);
}
