// bench_all end to end: the JSON schema, reproducibility from `config`, and
// every bad-input path (exit code 2, a message naming the field, nothing written).
#include <gtest/gtest.h>

#include "tests/cli_util.hpp"

using namespace uavvlc::testing;
namespace fs = std::filesystem;

TEST(BenchAll, WritesTheDocumentedSchema) {
  const auto dir = temp_dir("schema");
  const auto out = dir / "a.json";
  const auto r = run_bench_all("--planners scan --gu-counts 10,12 --seeds 2 --quiet --record-paths --out " +
                               out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("mean +- std"), std::string::npos) << r.output;
  const auto doc = read_json(out);
  EXPECT_EQ(doc.at("schema"), "uavvlc.bench/1");
  for (const char* k : {"lambertian_order", "H_th", "lambda", "h0", "h_opt_m", "service_radius_m",
                        "reception_radius_m"})
    EXPECT_TRUE(doc.at("derived").contains(k)) << k;
  EXPECT_NEAR(doc["derived"]["h_opt_m"].get<double>(), 13.0, 1e-3);
  ASSERT_EQ(doc.at("runs").size(), 4u);
  for (const auto& run : doc["runs"]) {
    for (const char* k : {"planner", "gu_count", "altitude_m", "seed", "served_all", "distance_m", "slots",
                          "plan_time_s", "flown_path"})
      EXPECT_TRUE(run.contains(k)) << k;
    EXPECT_TRUE(run["served_all"].get<bool>());
  }
  ASSERT_EQ(doc.at("summary").size(), 2u);
  for (const char* k : {"n", "distance_mean_m", "distance_std_m", "served_all_rate"})
    EXPECT_TRUE(doc["summary"][0].contains(k)) << k;
  EXPECT_EQ(doc["config"]["env"]["C_th_bps_hz"], 6.19);
  EXPECT_EQ(doc["config"]["planners"]["scan"]["margin"], 1e-6);
  fs::remove_all(dir);
}

static nlohmann::json without_times(nlohmann::json runs) {
  for (auto& r : runs) r.erase("plan_time_s");
  return runs;
}

TEST(BenchAll, ConfigReproducesTheRuns) {
  const auto dir = temp_dir("repro");
  const auto a = dir / "a.json", b = dir / "b.json", cfg = dir / "cfg.json";
  ASSERT_EQ(run_bench_all("--planners scan --gu-counts 11 --altitudes 12,opt --seeds 2 --set env.K_up=2 --quiet "
                          "--out " + a.string()).code, 0);
  const auto doc_a = read_json(a);
  write_text(cfg, doc_a["config"].dump());
  const auto r = run_bench_all("--config " + cfg.string() + " --quiet --out " + b.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto doc_b = read_json(b);
  EXPECT_EQ(doc_b["config"], doc_a["config"]);
  EXPECT_EQ(without_times(doc_b["runs"]), without_times(doc_a["runs"]));
  EXPECT_EQ(doc_a["config"]["env"]["K_up"], 2);
  fs::remove_all(dir);
}

struct BadInput {
  const char* args;
  const char* must_mention;
};

class BenchAllBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(BenchAllBadInput, ExitsTwoNamingTheFieldAndWritesNothing) {
  const auto dir = temp_dir("bad");
  const auto out = dir / "out.json";
  write_text(dir / "malformed.json", "{\"env\": {");
  write_text(dir / "sparse.json", "");
  write_text(dir / "unknown.json", R"({"env": {"bogus": 1}})");
  write_text(dir / "wrongtype.json", R"({"sweep": {"seeds": "three"}})");
  write_text(dir / "topkey.json", R"({"sweeps": {}})");
  write_text(dir / "nan.json", R"({"env": {"C_th_bps_hz": NaN}})");
  write_text(dir / "huge.json", R"({"env": {"C_th_bps_hz": 1e999}})");
  write_text(dir / "otherconfig.json", R"({"schema": "uavvlc.bench/1", "config": {}, "runs": []})");
  write_text(dir / "badrun.json", R"({"schema": "uavvlc.bench/1", "complete": true, "config": {}, "runs": [1]})");
  write_text(dir / "damagedrun.json", R"({"schema": "uavvlc.bench/1", "complete": true, "config": {}, "runs": [)"
                                      R"({"planner": "scan", "gu_count": 10, "altitude_m": 13, "seed": 1, "distance_m": "x"}]})");
  write_text(dir / "nanpaths.json", R"({"schema": "uavvlc.paths/1", "paths": [{"planner": "mine", "gu_count": 4, )"
                                    R"("altitude": "opt", "seed": 1, "waypoints": [[0.0, 0.0], [NaN, 3.0]]}]})");
  // Documents whose one run no judge could have written (merge reads them back).
  const auto one_run = [&](const char* name, const nlohmann::json& change) {
    nlohmann::json run = {{"planner", "scan"}, {"gu_count", 10}, {"altitude_m", 13}, {"seed", 1}, {"status", "exact"},
                          {"served_all", true}, {"served_count", 10}, {"distance_m", 400}, {"slots", 200},
                          {"plan_time_s", 0.001}};
    run.update(change);
    write_text(dir / name, nlohmann::json({{"schema", "uavvlc.bench/1"}, {"complete", true},
                                           {"config", nlohmann::json::object()}, {"runs", nlohmann::json::array({run})}}).dump());
  };
  one_run("negdist.json", {{"distance_m", -5e8}});
  one_run("overserved.json", {{"served_count", 11}});
  one_run("badstatus.json", {{"status", "great"}});
  one_run("strslots.json", {{"slots", "200"}});
  fs::resize_file(dir / "sparse.json", 0);
  fs::resize_file(dir / "sparse.json", (std::uintmax_t{1} << 30) + 1);  // sparse: no disk, no time
  fs::create_directories(dir / "afolder");
  const auto fixtures = std::distance(fs::directory_iterator(dir), fs::directory_iterator{});
  std::string args = GetParam().args;
  for (std::string::size_type p; (p = args.find("DIR")) != std::string::npos;) args.replace(p, 3, dir.string());
  const bool merge = args.rfind("merge", 0) == 0;
  if (!merge && args.find("--out") == std::string::npos) args += " --out " + out.string();
  const auto r = run_bench_all(args + " --quiet");
  EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(GetParam().must_mention), std::string::npos) << args << "\n" << r.output;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), fixtures);  // no temp files left
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Paths, BenchAllBadInput,
    ::testing::Values(BadInput{"--preset paper-literal", "infeasible physics"},
                      BadInput{"--preset nope", "preset"},
                      BadInput{"--planners scan,bogus", "planner \"bogus\" is unknown"},
                      BadInput{"--gu-counts 0", "gu_counts"},
                      BadInput{"--gu-counts 10,x", "--gu-counts"},
                      BadInput{"--seeds 0", "seeds"},
                      BadInput{"--altitudes 9", "h_min"},
                      BadInput{"--altitudes 30", "infeasible physics"},
                      BadInput{"--altitudes 10:5:1", "START:STOP:STEP"},
                      BadInput{"--altitudes nan", "--altitudes"},
                      BadInput{"--set env.K_up=0", "env.K_up"},
                      BadInput{"--set env.d_max_m=-1", "env.d_max_m"},
                      BadInput{"--set env.D_m=0", "env.D_m"},
                      BadInput{"--set env.C_th_bps_hz=\\\"x\\\"", "env.C_th_bps_hz has the wrong type"},
                      BadInput{"--set planners.scan.margin=3", "planners.scan.margin"},
                      BadInput{"--config DIR/malformed.json", "malformed JSON"},
                      BadInput{"--config DIR/unknown.json", "env.bogus"},
                      BadInput{"--config DIR/wrongtype.json", "config.sweep.seeds"},
                      BadInput{"--config DIR/topkey.json", "config.sweeps"},
                      BadInput{"--config DIR/missing.json", "cannot be read"},
                      BadInput{"--out DIR/nofolder/x.json", "does not exist"},
                      BadInput{"--bogus-flag", "bogus"},
                      // Sweep orchestration and more of the configuration parser.
                      BadInput{"--config DIR/nan.json", "malformed JSON"},
                      BadInput{"--config DIR/huge.json", "malformed JSON"},
                      BadInput{"--set env.C_th_bps_hz=NaN", "env.C_th_bps_hz has the wrong type"},
                      BadInput{"--set env.C_th_bps_hz=1e999", "env.C_th_bps_hz has the wrong type"},
                      BadInput{"--set env.d_max_m=0", "env.d_max_m"},
                      BadInput{"--set env.d_max_m=1e-5", "env.D_m / env.d_max_m"},
                      BadInput{"--set env.K_up=1.5", "env.K_up"},
                      BadInput{"--set env.D_m=-10", "env.D_m"},
                      BadInput{"--set planners.scan.bogus=1", "planners.scan.bogus"},
                      BadInput{"--config DIR/afolder", "cannot be read"},
                      BadInput{"--gu-counts -3", "gu_counts"},
                      BadInput{"--set 'sweep.gu_counts=[10,\"x\"]'", "config.sweep.gu_counts: entries must be integers"},
                      BadInput{"--set sweep.seeds=1.5", "config.sweep.seeds"},
                      BadInput{"--set sweep.seeds=4294967299", "config.sweep.seeds"},
                      BadInput{"--set 'sweep.gu_counts=[4294967306]'", "config.sweep.gu_counts"},
                      BadInput{"--altitudes 0", "sweep.altitudes"},
                      BadInput{"--altitudes 10:1e66:1.5", "more than 10000 altitudes"},
                      BadInput{"--altitudes -5", "sweep.altitudes"},
                      BadInput{"--set 'sweep.altitudes=[]'", "config.sweep.altitudes must be a non-empty array"},
                      BadInput{"--set 'sweep.planners=[\"nope\"]'", "planner \"nope\" is unknown"},
                      BadInput{"--shard 0/2", "--shard"},
                      BadInput{"--shard 3/2", "--shard"},
                      BadInput{"--shard 1/0", "--shard"},
                      BadInput{"--shard half", "--shard"},
                      BadInput{"--threads 0", "--threads"},
                      BadInput{"--threads -2", "--threads"},
                      BadInput{"--checkpoint -1", "--checkpoint"},
                      BadInput{"--checkpoint 0 --progress-dir DIR/p", "--progress-dir: only with --checkpoint S, S > 0"},
                      BadInput{"--progress-dir DIR/nofolder/p", "nofolder does not exist"},
                      BadInput{"--progress-dir /proc/uavvlc_progress", "--progress-dir /proc/uavvlc_progress: cannot be written"},
                      BadInput{"--resume DIR/missing.json", "--resume"},
                      BadInput{"--resume DIR/malformed.json", "malformed JSON"},
                      BadInput{"--resume DIR/unknown.json", "not a bench_all document"},
                      BadInput{"--resume DIR/otherconfig.json", "was written by another sweep: config.bound_budget_s is missing in the file"},
                      BadInput{"--out DIR/afolder", "is a folder"},
                      BadInput{"--out /proc/uavvlc_bench.json", "cannot be written"},
                      BadInput{"--ompl-log DIR/nofolder/x", "--ompl-log"},
                      BadInput{"merge DIR/out.json DIR/missing.json", "cannot be read"},
                      BadInput{"merge DIR/out.json DIR/unknown.json", "not a bench_all document"},
                      BadInput{"merge DIR/out.json DIR/badrun.json", "runs[0]"},
                      BadInput{"merge DIR/out.json", "IN is required"},
                      BadInput{"merge DIR/nofolder/out.json DIR/unknown.json", "does not exist"},
                      // Found by abuse: repeated entries, numbers in the suite's words, huge areas.
                      BadInput{"--planners scan,scan", "sweep.planners (--planners): \"scan\" is listed twice"},
                      BadInput{"--altitudes opt,opt", "sweep.altitudes (--altitudes): \"opt\" is listed twice"},
                      BadInput{"--altitudes 12,12.0", "is listed twice"},
                      BadInput{"--gu-counts 10,10", "sweep.gu_counts (--gu-counts): 10 is listed twice"},
                      BadInput{"--threads 1e10", "--threads 1e10: must be an integer in [1, 1024]"},
                      BadInput{"--threads two", "--threads two: must be an integer in [1, 1024]"},
                      BadInput{"--seeds 2.5", "--seeds 2.5: must be an integer in [1, 100000]"},
                      BadInput{"--td3-episodes 0", "--td3-episodes 0: must be an integer in [1, 1000000]"},
                      BadInput{"--checkpoint soon", "--checkpoint"},
                      BadInput{"--planners scan --gu-counts 10 --seeds 1 --set env.D_m=1e6", "env.D_m = 1e+06: scan would need"},
                      BadInput{"merge DIR/out.json DIR/damagedrun.json", "runs[0]: a damaged run"},
                      BadInput{"score DIR/nanpaths.json", "paths[0].waypoints[1][0]: NaN is not a number; allowed: finite coordinates in [0, 100]"},
                      // An empty value is a mistake, never "not given" (which would run the defaults).
                      BadInput{"--planners ''", "--planners: an empty value is not allowed"},
                      BadInput{"--gu-counts ''", "--gu-counts: an empty value is not allowed"},
                      BadInput{"--altitudes ''", "--altitudes: an empty value is not allowed"},
                      BadInput{"--shard ''", "--shard: an empty value is not allowed"},
                      BadInput{"--resume ''", "--resume: an empty value is not allowed"},
                      BadInput{"--config ''", "--config: an empty value is not allowed"},
                      BadInput{"--preset ''", "--preset: an empty value is not allowed"},
                      BadInput{"--best-known ''", "--best-known: an empty value is not allowed"},
                      BadInput{"--ompl-log ''", "--ompl-log: an empty value is not allowed"},
                      BadInput{"--out ''", "--out: an empty value is not allowed"},
                      BadInput{"--seeds ''", "--seeds: an empty value is not allowed"},
                      BadInput{"merge '' DIR/unknown.json", "OUT: an empty value is not allowed"},
                      BadInput{"score ''", "PATHS: an empty value is not allowed"},
                      // Runs read back pass the checks of a run just made.
                      BadInput{"merge DIR/out.json DIR/negdist.json", "runs[0]: a damaged run: distance_m is -500000000.0; allowed: a number in [0, inf]"},
                      BadInput{"merge DIR/out.json DIR/overserved.json", "runs[0]: a damaged run: served_count is 11; allowed: an integer in [0, 10]"},
                      BadInput{"merge DIR/out.json DIR/badstatus.json", "runs[0]: a damaged run: status is \"great\"; allowed: exact, approximate, timeout or failed"},
                      BadInput{"merge DIR/out.json DIR/strslots.json", "runs[0]: a damaged run: slots is \"200\"; allowed: an integer in"},
                      // Endless or huge inputs: refused at a cap, never read until memory runs out.
                      BadInput{"--config /dev/zero", "--config /dev/zero: binary data (a NUL byte at offset 0)"},
                      BadInput{"--resume /dev/zero", "--resume /dev/zero: binary data"},
                      BadInput{"merge DIR/out.json /dev/zero", "merge IN /dev/zero: binary data"},
                      BadInput{"score /dev/zero", "score PATHS /dev/zero: binary data"},
                      BadInput{"--instance /dev/zero", "--instance /dev/zero: binary data"},
                      BadInput{"--config DIR/sparse.json", "sparse.json: larger than 1024 MiB, the most the suite reads from one input file"},
                      BadInput{"score DIR/sparse.json", "sparse.json: larger than 1024 MiB"},
                      // Networks and batch workspaces beyond physical memory (about 220 GB here).
                      BadInput{"--planners td3 --gu-counts 10 --seeds 1 --set planners.td3.hidden=4096,4096,4096,4096,4096,4096,4096,4096 "
                               "--set planners.td3.batch=65536",
                               "planners.td3.hidden = \"4096,4096,4096,4096,4096,4096,4096,4096\", planners.td3.batch = 65536: the "
                               "networks and their batch workspaces would need about"},
                      // 1e8 transitions of 4912 B at I = 300: 491 GB, more than any machine we run on.
                      BadInput{"--planners td3 --gu-counts 10,300 --seeds 1 --set planners.td3.buffer_capacity=100000000",
                               "planners.td3.buffer_capacity = 100000000: the replay buffer would need 491 GB at I = 300"}),
    [](const ::testing::TestParamInfo<BadInput>& info) {
      std::string n;
      for (const char* c = info.param.args; *c; ++c) n += std::isalnum(static_cast<unsigned char>(*c)) ? *c : '_';
      return n + "_" + std::to_string(info.index);
    });

TEST(BenchAll, LowerBoundCanBeSwitchedOffAndIsSharedAcrossPlanners) {
  const auto dir = temp_dir("lb");
  const auto a = dir / "a.json", b = dir / "b.json";
  ASSERT_EQ(run_bench_all("--planners scan,cetsp --gu-counts 8 --seeds 2 --quiet --out " + a.string()).code, 0);
  ASSERT_EQ(run_bench_all("--planners scan --gu-counts 8 --seeds 2 --quiet --set lower_bound=false --out " +
                          b.string()).code, 0);
  const auto da = read_json(a), db = read_json(b);
  ASSERT_EQ(da["runs"].size(), 4u);
  for (int k = 0; k < 2; ++k) {  // the same scenario gives the same bound to every planner
    EXPECT_GT(da["runs"][k]["lower_bound_m"].get<double>(), 0.0);
    EXPECT_EQ(da["runs"][k]["lower_bound_m"], da["runs"][k + 2]["lower_bound_m"]);
    EXPECT_LE(da["runs"][k]["lower_bound_m"].get<double>(), da["runs"][k + 2]["distance_m"].get<double>());
  }
  EXPECT_EQ(db["config"]["lower_bound"], false);
  for (const auto& r : db["runs"]) {
    EXPECT_TRUE(r["lower_bound_m"].is_null());
    EXPECT_TRUE(r["gap"].is_null());
  }
  fs::remove_all(dir);
}
