// bench_all as an unkind user drives it: outputs that are inputs, links and FIFOs, two
// writers of one output, a full stdout, options that do not apply, damaged runs read back,
// Ctrl-C while scoring. Each case: exit code, a message naming the field, and no file
// damaged that existed before.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cstdio>

#include "bench/lib/run_check.hpp"
#include "bench/lib/runner.hpp"
#include "tests/cli_util.hpp"
#include "util/errors.hpp"

using namespace uavvlc::testing;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace {

const std::string kSmall = "--planners scan --gu-counts 8 --seeds 2 --set lower_bound=false --quiet";

// A paths file of one valid entry (the scan-like path of test_score.cpp's kind).
std::string valid_paths() {
  return R"({"schema": "uavvlc.paths/1", "paths": [{"planner": "mine", "gu_count": 4, "altitude": "opt", "seed": 1, )"
         R"("waypoints": [[0.0, 0.0], [50.0, 50.0], [100.0, 100.0]]}]})";
}

}  // namespace

TEST(BadInput, AnOutputThatIsAnInputIsRefusedAndTheInputKept) {
  const auto dir = temp_dir("sameout");
  write_text(dir / "p.json", valid_paths());
  fs::copy_file(fs::path(UAVVLC_SOURCE_DIR) / "tests/data/cetsp_line5.txt", dir / "inst.txt");
  ASSERT_EQ(run_bench_all(kSmall + " --out " + (dir / "c.json").string()).code, 0);
  fs::create_symlink(dir / "p.json", dir / "link.json");
  const std::string d = dir.string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"score " + d + "/p.json --out " + d + "/p.json", "is the same file as PATHS"},
      {"score " + d + "/p.json --out " + d + "/link.json", "is the same file as PATHS"},  // another spelling
      {"score " + d + "/p.json --out " + d + "/../" + dir.filename().string() + "/p.json", "is the same file as PATHS"},
      {"--instance " + d + "/inst.txt --planners scan --seeds 1 --out " + d + "/inst.txt", "is the same file as --instance"},
      {"--config " + d + "/c.json --quiet --out " + d + "/c.json", "is the same file as --config"},
      {"merge " + d + "/c.json " + d + "/c.json", "merge OUT " + d + "/c.json is the same file as IN"}};
  for (const auto& [args, message] : cases) {
    const std::string before_p = slurp(dir / "p.json"), before_i = slurp(dir / "inst.txt"), before_c = slurp(dir / "c.json");
    const auto r = run_bench_all(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_THAT(r.output, HasSubstr(message)) << args;
    EXPECT_EQ(slurp(dir / "p.json"), before_p) << args;
    EXPECT_EQ(slurp(dir / "inst.txt"), before_i) << args;
    EXPECT_EQ(slurp(dir / "c.json"), before_c) << args;
  }
  // --resume F --out F is how an interrupted sweep is finished: still allowed.
  EXPECT_EQ(run_bench_all(kSmall + " --resume " + d + "/c.json --out " + d + "/c.json").code, 0);
  fs::remove_all(dir);
}

TEST(BadInput, AnOutputSymlinkIsWrittenThroughAndAFifoRefused) {
  const auto dir = temp_dir("linkout");
  write_text(dir / "target.json", "old");
  fs::create_symlink(dir / "target.json", dir / "link.json");
  ASSERT_EQ(run_bench_all(kSmall + " --out " + (dir / "link.json").string()).code, 0);
  EXPECT_TRUE(fs::is_symlink(dir / "link.json"));
  EXPECT_EQ(read_json(dir / "target.json")["schema"], "uavvlc.bench/1");
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0644), 0);
  const auto r = run_bench_all(kSmall + " --out " + (dir / "fifo").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("/fifo: is not a regular file (a FIFO, device or socket)"));
  EXPECT_EQ(fs::status(dir / "fifo").type(), fs::file_type::fifo);
  fs::remove_all(dir);
}

TEST(BadInput, AFailedWriteToStdoutIsAnError) {
  const auto dir = temp_dir("devfull");
  // stderr to the pipe, stdout (the table) to a device that is always full.
  const std::string cmd = std::string(UAVVLC_BENCH_ALL) + " " + kSmall + " --out " + (dir / "x.json").string() +
                          " 2>&1 >/dev/full";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string output;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) output += buf;
  const int st = pclose(p);
  EXPECT_EQ(WIFEXITED(st) ? WEXITSTATUS(st) : -1, 2) << output;
  EXPECT_THAT(output, HasSubstr("stdout: writing the results failed: No space left on device"));
  fs::remove_all(dir);
}

TEST(BadInput, OptionsThatDoNotApplyToAnInstanceAreNamed) {
  const auto dir = temp_dir("instopts");
  const std::string inst = (fs::path(UAVVLC_SOURCE_DIR) / "tests/data/cetsp_line5.txt").string();
  const std::string base = "--instance " + inst + " --planners scan --seeds 1 --quiet --out " + (dir / "o.json").string();
  for (const std::string extra : {"--resume x.json", "--shard 1/2", "--gu-counts 10", "--altitudes 12",
                                  "--progress-dir p", "--ompl-log x", "--threads 2", "--checkpoint 5"}) {
    const auto r = run_bench_all(base + " " + extra);
    EXPECT_EQ(r.code, 2) << extra << "\n" << r.output;
    EXPECT_THAT(r.output, HasSubstr(extra.substr(0, extra.find(' ')) + ": does not apply to --instance")) << extra;
    EXPECT_FALSE(fs::exists(dir / "o.json")) << extra;
  }
  fs::remove_all(dir);
}

TEST(BadInput, ASecondWriterOfOneOutputIsRefusedNamingTheFirst) {
  const auto dir = temp_dir("lock");
  const auto out = dir / "o.json";
  CliResult second;
  // The first writer: long enough (a lower bound per scenario) to be running when the second starts.
  const int first = run_bench_all_and_signal(
      "--planners cetsp --gu-counts 25 --seeds 40 --quiet --checkpoint 0 --out " + out.string(), SIGINT, [&] {
        if (!fs::exists(dir / "o.json.lock")) return false;
        second = run_bench_all(kSmall + " --out " + out.string());
        return true;
      });
  EXPECT_EQ(second.code, 2) << second.output;
  EXPECT_THAT(second.output, HasSubstr("--out " + out.string() + ": another bench_all (pid "));
  EXPECT_THAT(second.output, HasSubstr("is writing it (lock " + out.string() + ".lock)"));
  EXPECT_EQ(first, 130);
  EXPECT_FALSE(fs::exists(dir / "o.json.lock"));  // removed by the first when it ends
  EXPECT_EQ(run_bench_all(kSmall + " --out " + out.string()).code, 0);  // and the output is free again
  fs::remove_all(dir);
}

TEST(BadInput, ScoreStopsOnTheFirstCtrlCAndWritesNothing) {
  const auto dir = temp_dir("scoreint");
  // 60 scenarios of 30 GUs: each needs its lower bound (~0.3 s), far longer than the wait below.
  nlohmann::json paths = {{"schema", "uavvlc.paths/1"}, {"paths", nlohmann::json::array()}};
  for (int seed = 1; seed <= 60; ++seed)
    paths["paths"].push_back({{"planner", "mine"}, {"gu_count", 30}, {"altitude", "opt"}, {"seed", seed},
                              {"waypoints", {{0.0, 0.0}, {50.0, 50.0}}}});
  write_text(dir / "p.json", paths.dump());
  const auto t0 = std::chrono::steady_clock::now();
  const int code = run_bench_all_and_signal(
      "score " + (dir / "p.json").string() + " --quiet --out " + (dir / "s.json").string(), SIGINT,
      [&] { return std::chrono::steady_clock::now() - t0 > std::chrono::milliseconds(1500); });
  EXPECT_EQ(code, 130);
  EXPECT_FALSE(fs::exists(dir / "s.json"));
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(8));  // promptly, not after all 60
  fs::remove_all(dir);
}

TEST(BadInput, AResumedDocumentWithAnImpossibleRunIsRefusedNamingTheField) {
  const auto dir = temp_dir("resumebad");
  const auto good = dir / "good.json";
  ASSERT_EQ(run_bench_all(kSmall + " --out " + good.string()).code, 0);
  const nlohmann::json doc = read_json(good);
  const std::vector<std::pair<nlohmann::json, std::string>> cases = {
      {{{"distance_m", -5e8}}, "runs[0]: a damaged run: distance_m is -500000000.0"},
      {{{"served_count", 9}}, "runs[0]: a damaged run: served_count is 9; allowed: an integer in [0, 8]"},
      {{{"status", "bogus"}}, "runs[0]: a damaged run: status is \"bogus\""},
      {{{"plan_time_s", "0.1"}}, "runs[0]: a damaged run: plan_time_s is \"0.1\""},
      {{{"served_all", false}}, "runs[0]: a damaged run: served_all is false; allowed: true exactly when"},
      {{{"served_order", {0, 0, 1, 2, 3, 4, 5, 6}}}, "runs[0]: a damaged run: served_order"}};
  for (const auto& [change, message] : cases) {
    nlohmann::json bad = doc;
    bad["runs"][0].update(change);
    write_text(dir / "bad.json", bad.dump());
    const auto r = run_bench_all(kSmall + " --resume " + (dir / "bad.json").string() + " --out " +
                                 (dir / "o.json").string());
    EXPECT_EQ(r.code, 2) << change << "\n" << r.output;
    EXPECT_THAT(r.output, HasSubstr(message)) << change;
    EXPECT_FALSE(fs::exists(dir / "o.json"));
  }
  fs::remove_all(dir);
}

// The checks a run read back must pass hold for every run the judge makes.
TEST(BadInput, EveryRunJustMadePassesTheReadBackChecks) {
  const auto dir = temp_dir("runcheck");
  const auto out = dir / "o.json";
  ASSERT_EQ(run_bench_all("--planners scan,greedy-rrt,aco-rrt,cetsp,td3 --td3-episodes 2 --gu-counts 1,6 --seeds 2 "
                          "--quiet --record-paths --out " + out.string()).code, 0);
  const auto doc = read_json(out);
  ASSERT_EQ(doc["runs"].size(), 20u);
  for (const auto& run : doc["runs"]) EXPECT_NO_THROW(uavvlc::check_run(run, "run")) << run.dump().substr(0, 300);
  EXPECT_THAT([] { uavvlc::check_run(nlohmann::json::array(), "runs[3]"); },
              ::testing::ThrowsMessage<uavvlc::InputError>(HasSubstr("runs[3]: must be a run object")));
  fs::remove_all(dir);
}
