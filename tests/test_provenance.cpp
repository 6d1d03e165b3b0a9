// Provenance (bench/lib/platform.hpp): every document bench_all writes says which commit and
// build made it, and `merge` refuses shards of different builds unless told otherwise.
#include <cstdio>
#include <regex>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bench/lib/merge.hpp"
#include "bench/lib/platform.hpp"
#include "bench/lib/score.hpp"
#include "cli_util.hpp"
#include "util/errors.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace uavvlc;
using namespace uavvlc::testing;

namespace {

const std::string kTiny = "--planners scan --gu-counts 6 --seeds 2 --quiet --set lower_bound=false";

// The fields `jq .provenance` must show, with their types.
void expect_provenance(const json& p, const std::string& producer) {
  ASSERT_TRUE(p.is_object()) << p.dump();
  const std::string commit = p.at("commit").get<std::string>();
  EXPECT_TRUE(commit == "unknown" || std::regex_match(commit, std::regex("[0-9a-f]{40}"))) << commit;
  EXPECT_TRUE(p.at("dirty").is_boolean() || p.at("dirty") == "unknown") << p.at("dirty");
  EXPECT_FALSE(p.at("build").at("compiler").get<std::string>().empty());
  EXPECT_TRUE(p.at("build").contains("cxx_flags"));
  EXPECT_TRUE(p.at("build").contains("compile_options"));
  EXPECT_THAT(p.at("build").at("vector").at("bits").get<int>(), ::testing::AnyOf(64, 128, 256, 512));
  for (const char* lib : {"ompl", "eigen", "nlohmann_json"})
    EXPECT_FALSE(p.at("libraries").at(lib).get<std::string>().empty()) << lib;
  EXPECT_TRUE(p.at("libraries").contains("libxsmm"));
  EXPECT_GE(p.at("host").at("cores").get<int>(), 1);
  EXPECT_TRUE(std::regex_match(p.at("date").get<std::string>(), std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)")));
  EXPECT_EQ(p.at("producer"), producer);
}

// Two complete shards of kTiny in `dir`: s1.json, s2.json.
void make_shards(const fs::path& dir) {
  for (int k = 1; k <= 2; ++k) {
    const auto r = run_bench_all(kTiny + " --shard " + std::to_string(k) + "/2 --out " +
                                 (dir / ("s" + std::to_string(k) + ".json")).string());
    ASSERT_EQ(r.code, 0) << r.output;
  }
}

}  // namespace

TEST(Provenance, OfThisBuild) {
  expect_provenance(provenance_json("test"), "test");
  // The identity leaves out what changes from run to run of one build.
  const json doc = {{"provenance", provenance_json("a")}};
  json later = doc;
  later["provenance"]["date"] = "2000-01-01T00:00:00Z";
  later["provenance"]["producer"] = "b";
  EXPECT_EQ(provenance_identity(doc), provenance_identity(later));
  later["provenance"]["commit"] = "0000000000000000000000000000000000000000";
  EXPECT_NE(provenance_identity(doc), provenance_identity(later));
  EXPECT_TRUE(provenance_identity(json::object()).is_null());
}

TEST(Provenance, InEveryBenchDocument) {
  const auto dir = temp_dir("provenance_docs");
  const auto r = run_bench_all(kTiny + " --out " + (dir / "a.json").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const json a = read_json(dir / "a.json");
  expect_provenance(a.at("provenance"), "bench_all");
  EXPECT_EQ(a["provenance"]["build"]["compiler"], a["config"]["build"]["compiler"]);

  write_text(dir / "p.json", R"({"schema": "uavvlc.paths/1", "provenance": {"producer": "my trainer"},
    "config": {"lower_bound": false}, "paths": [{"planner": "mine", "gu_count": 6, "seed": 1, "altitude": "opt",
    "waypoints": [[0, 0], [50, 50]]}]})");
  const auto s = run_bench_all("score --quiet " + (dir / "p.json").string() + " --out " + (dir / "s.json").string());
  ASSERT_EQ(s.code, 0) << s.output;
  const json sd = read_json(dir / "s.json");
  expect_provenance(sd.at("provenance"), "bench_all score");
  EXPECT_EQ(sd["provenance"]["paths_provenance"]["producer"], "my trainer");
  EXPECT_THAT([] { (void)score_paths(json::parse(R"({"schema": "uavvlc.paths/1", "provenance": 3, "paths": []})"), false); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("provenance")));
  fs::remove_all(dir);
}

TEST(Provenance, MergeKeepsTheShardsBuild) {
  const auto dir = temp_dir("provenance_merge");
  make_shards(dir);
  const auto r = run_bench_all("merge --quiet " + (dir / "m.json").string() + " " + (dir / "s1.json").string() + " " +
                               (dir / "s2.json").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const json m = read_json(dir / "m.json"), s1 = read_json(dir / "s1.json");
  EXPECT_EQ(provenance_identity(m), provenance_identity(s1));
  EXPECT_EQ(m["provenance"]["mixed_builds"], false);
  ASSERT_EQ(m["provenance"]["shards"].size(), 2u);
  EXPECT_EQ(m["provenance"]["shards"][0]["provenance"], s1["provenance"]);
  expect_provenance(m["provenance"]["merged_by"], "bench_all merge");
  fs::remove_all(dir);
}

TEST(Provenance, MergeRefusesMixedBuildsUnlessAllowed) {
  const auto dir = temp_dir("provenance_mixed");
  make_shards(dir);
  json s2 = read_json(dir / "s2.json");
  s2["provenance"]["commit"] = "0123456789abcdef0123456789abcdef01234567";
  write_text(dir / "s2.json", s2.dump());
  const std::string ins = " " + (dir / "s1.json").string() + " " + (dir / "s2.json").string();
  const auto refused = run_bench_all("merge --quiet " + (dir / "m.json").string() + ins);
  EXPECT_EQ(refused.code, 2);
  EXPECT_THAT(refused.output, ::testing::HasSubstr("different build"));
  EXPECT_THAT(refused.output, ::testing::HasSubstr("--allow-mixed-builds"));
  EXPECT_FALSE(fs::exists(dir / "m.json"));

  const auto allowed = run_bench_all("merge --quiet --allow-mixed-builds " + (dir / "m.json").string() + ins);
  ASSERT_EQ(allowed.code, 0) << allowed.output;
  const json m = read_json(dir / "m.json");
  EXPECT_EQ(m["provenance"]["mixed_builds"], true);
  EXPECT_EQ(m["provenance"]["shards"][1]["provenance"]["commit"], s2["provenance"]["commit"]);
  EXPECT_EQ(m["provenance"]["shards"][0]["provenance"], read_json(dir / "s1.json")["provenance"]);

  // A shard written before provenance existed is another build too.
  s2.erase("provenance");
  write_text(dir / "s2.json", s2.dump());
  EXPECT_EQ(run_bench_all("merge --quiet " + (dir / "m2.json").string() + ins).code, 2);
  fs::remove_all(dir);
}

TEST(Provenance, TheLearningCurveTableStartsWithIt) {
  FILE* p = popen((std::string(UAVVLC_TD3_PENDULUM) +
                   " --seeds 1 --steps 200 --start-steps 100 --hidden 8,8 --eval-every 100 2>/dev/null").c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string first;
  for (int c = std::fgetc(p); c != EOF && c != '\n'; c = std::fgetc(p)) first.push_back(static_cast<char>(c));
  while (std::fgetc(p) != EOF) {
  }
  ASSERT_EQ(pclose(p), 0);
  const std::string tag = "# provenance ";
  ASSERT_EQ(first.rfind(tag, 0), 0u) << first;
  const json prov = json::parse(first.substr(tag.size()));
  expect_provenance(prov, "td3_pendulum");
  EXPECT_EQ(prov.at("run").at("steps"), 200);
}
