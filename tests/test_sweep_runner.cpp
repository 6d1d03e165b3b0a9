// Sweep orchestration end to end: threads, shards + merge (also through GNU
// parallel), Ctrl-C + resume, and the OMPL benchmark log export. "Identical"
// means equal after removing the wall-clock keys (runner.hpp strip_timings:
// every key containing "time" and ending in "_s").
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <functional>
#include <thread>

#include "bench/lib/ompl_log.hpp"
#include "bench/lib/runner.hpp"
#include "util/errors.hpp"
#include "tests/cli_util.hpp"

extern char** environ;

using namespace uavvlc;
using namespace uavvlc::testing;
namespace fs = std::filesystem;

namespace {

// Orchestration tests: the lower bound (0.3 s a scenario) is switched off to keep them fast.
const std::string kSweep = "--planners scan --gu-counts 10,13 --altitudes 12,opt --seeds 3 --quiet --set lower_bound=false";

bool on_path(const std::string& tool) { return std::system(("command -v " + tool + " >/dev/null 2>&1").c_str()) == 0; }

}  // namespace

TEST(SweepRunner, TimingKeysAreTheOnlyOnesStripped) {
  EXPECT_TRUE(is_timing_key("plan_time_s"));
  EXPECT_TRUE(is_timing_key("plan_time_mean_s"));
  EXPECT_TRUE(is_timing_key("train_time_s"));
  EXPECT_FALSE(is_timing_key("distance_m"));
  EXPECT_FALSE(is_timing_key("slots"));
  EXPECT_FALSE(is_timing_key("time"));
  const nlohmann::json j = {{"plan_time_s", 1.0}, {"info", {{"train_time_s", 2.0}, {"iters", 3}}}, {"seed", 4}};
  EXPECT_EQ(strip_timings(j), nlohmann::json({{"info", {{"iters", 3}}}, {"seed", 4}}));
}

TEST(SweepRunner, ShardSpecs) {
  const auto s = parse_shard("2/3");
  EXPECT_TRUE(s.active);
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 3);
  EXPECT_FALSE(in_shard(s, 0));
  EXPECT_TRUE(in_shard(s, 1));
  EXPECT_TRUE(in_shard(s, 4));
  EXPECT_TRUE(in_shard(ShardSpec{}, 7));
  for (const char* bad : {"0/2", "3/2", "1/0", "x", "1/", "/2", "-1/2", "1/2/3", "1.5/2"})
    EXPECT_THAT([&] { parse_shard(bad); },
                ::testing::ThrowsMessage<InputError>(::testing::HasSubstr(std::string("--shard ") + bad + ": must be K/N")))
        << bad;
}

TEST(SweepRunner, ThreadCountDoesNotChangeTheDocument) {
  const auto dir = temp_dir("threads");
  const auto a = dir / "t1.json", b = dir / "t3.json";
  ASSERT_EQ(run_bench_all(kSweep + " --threads 1 --out " + a.string()).code, 0);
  const auto r = run_bench_all(kSweep + " --threads 3 --out " + b.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto da = read_json(a), db = read_json(b);
  ASSERT_EQ(da["runs"].size(), 12u);
  EXPECT_EQ(strip_timings(da["runs"]).dump(), strip_timings(db["runs"]).dump());
  EXPECT_EQ(strip_timings(da["summary"]).dump(), strip_timings(db["summary"]).dump());
  EXPECT_EQ(strip_timings(no_provenance(da)).dump(), strip_timings(no_provenance(db)).dump());
  EXPECT_EQ(da["complete"], true);
  fs::remove_all(dir);
}

TEST(SweepRunner, ShardsMergeToTheUnshardedDocument) {
  const auto dir = temp_dir("shards");
  ASSERT_EQ(run_bench_all(kSweep + " --out " + (dir / "full.json").string()).code, 0);
  std::string ins;
  for (int k = 1; k <= 3; ++k) {
    const auto f = dir / ("s" + std::to_string(k) + ".json");
    const auto r = run_bench_all(kSweep + " --shard " + std::to_string(k) + "/3 --out " + f.string());
    ASSERT_EQ(r.code, 0) << r.output;
    const auto d = read_json(f);
    EXPECT_EQ(d["runs"].size(), 4u);
    EXPECT_EQ(d["shard"]["index"], k);
    ins = f.string() + " " + ins;  // reversed order on purpose
  }
  const auto r = run_bench_all("merge --quiet " + (dir / "merged.json").string() + " " + ins);
  ASSERT_EQ(r.code, 0) << r.output;
  const auto full = read_json(dir / "full.json"), merged = read_json(dir / "merged.json");
  EXPECT_EQ(strip_timings(merged["runs"]).dump(), strip_timings(full["runs"]).dump());
  EXPECT_EQ(strip_timings(no_provenance(merged)).dump(), strip_timings(no_provenance(full)).dump());
  EXPECT_EQ(merged["provenance"]["commit"], full["provenance"]["commit"]);
  EXPECT_EQ(merged["provenance"]["build"], full["provenance"]["build"]);

  // A shard missing, twice the same shard, an unfinished shard: exit 2 naming it.
  auto m = run_bench_all("merge " + (dir / "x.json").string() + " " + (dir / "s1.json").string() + " " +
                         (dir / "s2.json").string());
  EXPECT_EQ(m.code, 2);
  EXPECT_NE(m.output.find("shard 3/3 is missing"), std::string::npos) << m.output;
  m = run_bench_all("merge " + (dir / "x.json").string() + " " + (dir / "s1.json").string() + " " +
                    (dir / "s1.json").string() + " " + (dir / "s2.json").string());
  EXPECT_EQ(m.code, 2);
  EXPECT_NE(m.output.find("are both shard 1/3"), std::string::npos) << m.output;
  auto partial = read_json(dir / "s3.json");
  partial["complete"] = false;
  write_text(dir / "p3.json", partial.dump());
  m = run_bench_all("merge " + (dir / "x.json").string() + " " + (dir / "s1.json").string() + " " +
                    (dir / "s2.json").string() + " " + (dir / "p3.json").string());
  EXPECT_EQ(m.code, 2);
  EXPECT_NE(m.output.find("incomplete"), std::string::npos) << m.output;
  ASSERT_EQ(run_bench_all("--planners scan --gu-counts 11 --seeds 1 --quiet --shard 1/1 --out " +
                          (dir / "other.json").string()).code, 0);
  m = run_bench_all("merge " + (dir / "x.json").string() + " " + (dir / "s1.json").string() + " " +
                    (dir / "other.json").string());
  EXPECT_EQ(m.code, 2);
  EXPECT_NE(m.output.find("different config"), std::string::npos) << m.output;
  EXPECT_FALSE(fs::exists(dir / "x.json"));
  fs::remove_all(dir);
}

TEST(SweepRunner, TwoShardsThroughGnuParallel) {
  if (!on_path("parallel")) GTEST_SKIP() << "GNU parallel (Debian package `parallel`) is not installed";
  const auto dir = temp_dir("parallel");
  ASSERT_EQ(run_bench_all(kSweep + " --out " + (dir / "full.json").string()).code, 0);
  const std::string cmd = "parallel --will-cite --halt now,fail=1 " + std::string(UAVVLC_BENCH_ALL) + " " + kSweep +
                          " --shard {}/2 --out " + (dir / "shard{}.json").string() + " ::: 1 2 > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto r = run_bench_all("merge --quiet " + (dir / "merged.json").string() + " " +
                               (dir / "shard1.json").string() + " " + (dir / "shard2.json").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(strip_timings(read_json(dir / "merged.json")["runs"]).dump(),
            strip_timings(read_json(dir / "full.json")["runs"]).dump());
  fs::remove_all(dir);
}

// bench_all ARGS --out OUT > LOG, sent `sig` once `ready` holds (cli_util.hpp).
static int run_and_signal(const std::string& args, const fs::path& out, const fs::path& log, int sig,
                          const std::function<bool()>& ready) {
  return run_bench_all_and_signal(args + " --out " + out.string() + " > " + log.string() + " 2>&1", sig, ready);
}

static int run_and_interrupt(const std::string& args, const fs::path& out, const fs::path& log) {
  // Ctrl-C once the first progress lines are out.
  return run_and_signal(args, out, log, SIGINT, [&] { return slurp(log).find("[50/") != std::string::npos; });
}

TEST(SweepRunner, InterruptedRunResumesToTheSameResult) {
  const auto dir = temp_dir("interrupt");
  // Big enough that it cannot finish in the moment between progress line 50 and SIGINT.
  const std::string sweep = "--planners scan --gu-counts 30 --seeds 20000 --set lower_bound=false --threads 2";
  const int code = run_and_interrupt(sweep, dir / "part.json", dir / "log.txt");
  ASSERT_EQ(code, kExitInterrupted) << slurp(dir / "log.txt");
  const auto part = read_json(dir / "part.json");
  EXPECT_EQ(part["complete"], false);
  EXPECT_GE(part["runs"].size(), 50u);
  EXPECT_LT(part["runs"].size(), 20000u);
  EXPECT_NE(slurp(dir / "log.txt").find("--resume"), std::string::npos);
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();  // atomic: no temp left

  // The partial runs are kept as they are; only the rest is computed.
  const auto r = run_bench_all(sweep + " --quiet --resume " + (dir / "part.json").string() + " --out " +
                               (dir / "resumed.json").string());
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_EQ(run_bench_all(sweep + " --quiet --out " + (dir / "full.json").string()).code, 0);
  const auto resumed = read_json(dir / "resumed.json"), full = read_json(dir / "full.json");
  EXPECT_EQ(resumed["complete"], true);
  EXPECT_EQ(strip_timings(resumed["runs"]).dump(), strip_timings(full["runs"]).dump());
  EXPECT_EQ(strip_timings(resumed["summary"]).dump(), strip_timings(full["summary"]).dump());
  // Timing included: the finished runs are reused, not recomputed (with 2 threads the
  // finished cells need not be a prefix: the cell running at SIGINT was discarded).
  std::size_t reused = 0;
  for (const auto& p : part["runs"]) {
    const auto& q = resumed["runs"][p["seed"].get<int>() - 1];
    EXPECT_EQ(q, p);
    reused += q == p;
  }
  EXPECT_EQ(reused, part["runs"].size());

  // Resuming with another config is bad input.
  const auto bad = run_bench_all("--planners scan --gu-counts 30 --seeds 20000 --set lower_bound=false --set env.K_up=2 --quiet --resume " +
                                 (dir / "part.json").string() + " --out " + (dir / "bad.json").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("config.env.K_up is"), std::string::npos) << bad.output;
  fs::remove_all(dir);
}

TEST(SweepRunner, ResumeOfAShardKeepsToTheShard) {
  const auto dir = temp_dir("resume_shard");
  ASSERT_EQ(run_bench_all(kSweep + " --shard 1/2 --out " + (dir / "s1.json").string()).code, 0);
  // Shard 1's runs are not cells of shard 2.
  auto r = run_bench_all(kSweep + " --shard 2/2 --resume " + (dir / "s1.json").string() + " --out " +
                         (dir / "s2.json").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("not in --shard 2/2"), std::string::npos) << r.output;
  // Resuming a finished shard as the whole sweep computes the other half.
  r = run_bench_all(kSweep + " --resume " + (dir / "s1.json").string() + " --out " + (dir / "all.json").string());
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_EQ(run_bench_all(kSweep + " --out " + (dir / "full.json").string()).code, 0);
  EXPECT_EQ(strip_timings(read_json(dir / "all.json")["runs"]).dump(),
            strip_timings(read_json(dir / "full.json")["runs"]).dump());
  fs::remove_all(dir);
}

TEST(SweepRunner, OmplLogLoadsIntoOmplBenchmarkStatistics) {
  if (!on_path("ompl_benchmark_statistics") || !on_path("sqlite3"))
    GTEST_SKIP() << "ompl_benchmark_statistics (Debian ompl-demos) or sqlite3 is not installed";
  const auto dir = temp_dir("ompl");
  const auto r = run_bench_all(kSweep + " --out " + (dir / "b.json").string() + " --ompl-log " +
                               (dir / "bench").string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::vector<std::string> logs;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".log") logs.push_back(e.path().string());
  ASSERT_EQ(logs.size(), 4u);  // 2 GU counts x 2 altitudes
  std::string files;
  for (const auto& l : logs) files += " " + l;
  const auto db = dir / "b.db";
  const std::string load = "ompl_benchmark_statistics -d " + db.string() + files + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(load.c_str()), 0) << load;
  const auto q = dir / "q.txt";
  const std::string query =
      "sqlite3 -separator ' ' " + db.string() +
      " \"SELECT e.gu_count, p.name, COUNT(*), SUM(r.solved), SUM(r.seed), "
      "printf('%.6f', SUM(r.solution_length)) FROM runs r JOIN experiments e ON e.id = r.experimentid JOIN "
      "plannerConfigs p ON p.id = r.plannerid GROUP BY e.id ORDER BY e.id\" > " + q.string();
  ASSERT_EQ(std::system(query.c_str()), 0);
  const auto doc = read_json(dir / "b.json");
  // Expected from the JSON document, experiment by experiment (first-run order).
  std::string expected;
  for (std::size_t e = 0; e < 4; ++e) {
    double len = 0;
    int solved = 0, seeds = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      const auto& run = doc["runs"][e * 3 + k];
      len += run["distance_m"].get<double>();
      solved += run["served_all"].get<bool>();
      seeds += run["seed"].get<int>();
    }
    char b[64];
    std::snprintf(b, sizeof b, "%.6f", len);
    expected += std::to_string(doc["runs"][e * 3]["gu_count"].get<int>()) + " scan 3 " + std::to_string(solved) +
                " " + std::to_string(seeds) + " " + b + "\n";
  }
  EXPECT_EQ(slurp(q), expected);
  fs::remove_all(dir);
}

TEST(SweepRunner, OmplLogHasGapColumnWhenRunsCarryIt) {
  nlohmann::json doc = {{"config", {{"sweep", {{"planners", {"p"}}, {"seeds", 1}}}, {"planners", {{"p", {{"k", 1}}}}}}},
                        {"runs",
                         {{{"planner", "p"}, {"gu_count", 5}, {"altitude_m", 13.0}, {"seed", 1}, {"status", "exact"},
                           {"served_all", true}, {"distance_m", 10.5}, {"plan_time_s", 0.25}, {"gap", 0.1},
                           {"lower_bound_m", 9.5}}}}};
  const auto logs = ompl_logs(doc, "x");
  ASSERT_EQ(logs.size(), 1u);
  EXPECT_EQ(logs[0].file, "x.I5.h13.000.log");
  const auto& t = logs[0].text;
  for (const char* s : {"Experiment uavvlc_I5_h13.000\n", "time REAL\n", "solved BOOLEAN\n", "solution length REAL\n",
                        "gap REAL\n", "lower bound REAL\n", "status ENUM\n", "status|exact|approximate|timeout|failed\n",
                        "k INTEGER = 1\n", "1 planners\np\n", "0.25; 1; 10.5; 0; 1; "})
    EXPECT_NE(t.find(s), std::string::npos) << s << "\n" << t;
}

TEST(SweepRunner, KilledRunLeavesAValidCheckpointToResume) {
  const auto dir = temp_dir("kill");
  const std::string sweep = "--planners scan --gu-counts 30 --seeds 20000 --set lower_bound=false --quiet";
  const auto out = dir / "ck.json";
  // kill -9 (no chance to clean up) right after the first checkpoint landed.
  const int code = run_and_signal(sweep + " --checkpoint 0.05", out, dir / "log.txt", SIGKILL,
                                  [&] { return fs::exists(out); });
  ASSERT_EQ(code, -SIGKILL) << slurp(dir / "log.txt");
  const auto ck = read_json(out);  // atomic writes: always a whole document
  EXPECT_EQ(ck["complete"], false);
  EXPECT_LT(ck["runs"].size(), 20000u);
  const auto r = run_bench_all(sweep + " --resume " + out.string() + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_EQ(run_bench_all(sweep + " --out " + (dir / "full.json").string()).code, 0);
  EXPECT_EQ(strip_timings(read_json(out)["runs"]).dump(), strip_timings(read_json(dir / "full.json")["runs"]).dump());
  fs::remove_all(dir);
}
