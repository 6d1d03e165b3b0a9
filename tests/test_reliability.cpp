// Reliability under abuse: compute-once caching under threads, a variance that is exactly
// zero for equal values, planners that give up when stopped, Ctrl-C in --instance mode, a
// huge --checkpoint, --config of a whole output, damaged resume files and TD3 checkpoints,
// and a full disk while writing the output.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mount.h>
#include <sys/wait.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <chrono>
#include <fstream>
#include <functional>
#include <thread>

#include "util/once_cache.hpp"
#include "bench/lib/report.hpp"
#include "bench/lib/runner.hpp"
#include "env/channel.hpp"
#include "util/errors.hpp"
#include "env/params.hpp"
#include "util/rng.hpp"
#include "geom/order.hpp"
#include "planners/registry.hpp"
#include "planners/td3/checkpoint.hpp"
#include "planners/td3/pheromone_env.hpp"
#include "planners/td3/td3_agent.hpp"
#include "tests/cli_util.hpp"

extern char** environ;

using namespace uavvlc;
using namespace uavvlc::testing;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
namespace fs = std::filesystem;

namespace {

nlohmann::json run_with_distance(double d) {
  return {{"planner", "p"}, {"gu_count", 10}, {"altitude_m", 13.0}, {"seed", 1}, {"served_all", true},
          {"distance_m", d}, {"plan_time_s", 0.0}, {"gap", nullptr}};
}

}  // namespace

TEST(OnceCache, ComputesEachKeyOnceWhenManyThreadsAskAtOnce) {
  OnceCache<int, int> cache;
  std::atomic<int> calls{0};
  std::vector<std::thread> pool;
  std::vector<int> got(16, 0);
  for (int t = 0; t < 16; ++t)
    pool.emplace_back([&, t] {
      got[t] = cache.get(7, [&] {
        ++calls;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));  // all threads arrive meanwhile
        return 42;
      });
    });
  for (auto& th : pool) th.join();
  EXPECT_EQ(calls.load(), 1);
  for (int v : got) EXPECT_EQ(v, 42);
  EXPECT_EQ(cache.get(8, [] { return 5; }), 5);  // another key computes on its own
}

TEST(OnceCache, AFailedComputationIsRethrownAndRetriedLater) {
  OnceCache<int, int> cache;
  EXPECT_THROW(cache.get(1, []() -> int { throw std::runtime_error("boom"); }), std::runtime_error);
  EXPECT_EQ(cache.get(1, [] { return 3; }), 3);
}

TEST(Summary, StdIsExactlyZeroForEqualDistances) {
  // sum-of-squares minus n mean^2 leaves rounding residue (1e-6 m at these magnitudes).
  Rng rng(3);
  for (int k = 0; k < 200; ++k) {
    const double d = rng.uniform(100.0, 2000.0);
    for (int n : {2, 3, 7}) {
      nlohmann::json runs = nlohmann::json::array();
      for (int i = 0; i < n; ++i) runs.push_back(run_with_distance(d));
      const auto s = summarize(runs);
      ASSERT_EQ(s.size(), 1u);
      ASSERT_EQ(s[0]["distance_std_m"].get<double>(), 0.0) << d << " x" << n;
      ASSERT_EQ(s[0]["distance_mean_m"].get<double>(), d);
    }
  }
  const nlohmann::json two = nlohmann::json::array({run_with_distance(100.0), run_with_distance(102.0)});
  EXPECT_DOUBLE_EQ(summarize(two)[0]["distance_std_m"].get<double>(), std::sqrt(2.0));
}

TEST(Table, ShowsASingleRunWithoutSpreadAndNamesRunsThatServedNone) {
  const nlohmann::json one = nlohmann::json::array({run_with_distance(123.4)});
  EXPECT_THAT(paper_table(summarize(one)), HasSubstr("123.4 (1/1)"));
  EXPECT_THAT(paper_table(summarize(one)), ::testing::Not(HasSubstr("123.4 +-")));
  nlohmann::json none = nlohmann::json::array({run_with_distance(1.0), run_with_distance(2.0), run_with_distance(3.0)});
  for (auto& r : none) r["served_all"] = false;
  EXPECT_THAT(paper_table(summarize(none)), HasSubstr("served all in 0/3 runs"));
  EXPECT_THAT(paper_table(summarize(none)), HasSubstr("h = 13.00 m"));
}

TEST(ImproveOrder, GivesUpAtOnceWhenStopped) {
  Rng rng(1);
  std::vector<Vec2> pts(3000);
  for (auto& p : pts) p = {rng.uniform(0, 1000), rng.uniform(0, 1000)};
  std::vector<int> order(pts.size());
  for (int i = 0; i < static_cast<int>(order.size()); ++i) order[i] = i;
  const auto before = order;
  int asked = 0;
  EXPECT_FALSE(geom::improve_order({0, 0}, pts, order, false, [&] { return ++asked > 0; }));
  EXPECT_EQ(order, before);
  EXPECT_GE(asked, 1);
}

TEST(ConfigDifference, NamesTheFirstDifferingField) {
  const nlohmann::json a = {{"env", {{"K_up", 1}}}, {"sweep", {{"seeds", 3}}}};
  nlohmann::json b = a;
  b["sweep"]["seeds"] = 2;
  EXPECT_EQ(config_difference(a, b, "config", "this sweep", "the file"),
            "config.sweep.seeds is 2 in the file but 3 in this sweep");
  EXPECT_EQ(config_difference(a, a, "config", "x", "y"), "");
  b.erase("env");
  EXPECT_EQ(config_difference(a, b, "config", "this sweep", "the file"), "config.env is missing in the file");
}

TEST(BenchAll, HugeCheckpointIntervalNeitherHangsNorIgnoresTheEnd) {
  const auto dir = temp_dir("ck1e10");
  const auto r = run_bench_all("--planners scan --gu-counts 10 --seeds 1 --checkpoint 1e10 --quiet --out " +
                               (dir / "o.json").string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(read_json(dir / "o.json")["complete"], true);
  fs::remove_all(dir);
}

TEST(BenchAll, CtrlCInInstanceModeExits130AndDropsTheCutRun) {
  const auto dir = temp_dir("inst_int");
  const auto out = dir / "i.json", log = dir / "log.txt";
  const std::string args = "--instance " + std::string(UAVVLC_SOURCE_DIR) +
                           "/tests/data/cetsp_random12.txt --planners scan,td3 --seeds 1 --td3-episodes 1000000 "
                           "--set lower_bound=false --out " + out.string();
  // SIGINT once td3 (after scan's finished run) is training.
  const int code = run_bench_all_and_signal(args + " > " + log.string() + " 2>&1", SIGINT,
                                            [&] { return slurp(log).find("[instance] scan") != std::string::npos; });
  ASSERT_EQ(code, kExitInterrupted) << slurp(log);
  const auto doc = read_json(out);
  EXPECT_EQ(doc["complete"], false);
  ASSERT_EQ(doc["runs"].size(), 1u) << doc["runs"].dump();
  EXPECT_EQ(doc["runs"][0]["planner"], "scan");
  EXPECT_THAT(slurp(log), HasSubstr("interrupted"));
  fs::remove_all(dir);
}

TEST(BenchAll, ConfigAcceptsAWholeOutputDocument) {
  const auto dir = temp_dir("cfgdoc");
  const std::string sweep = "--planners scan --gu-counts 8 --seeds 2 --set lower_bound=false --quiet";
  ASSERT_EQ(run_bench_all(sweep + " --out " + (dir / "a.json").string()).code, 0);
  const auto r = run_bench_all("--quiet --config " + (dir / "a.json").string() + " --out " + (dir / "b.json").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(strip_timings(read_json(dir / "a.json")["runs"]), strip_timings(read_json(dir / "b.json")["runs"]));
  fs::remove_all(dir);
}

TEST(BenchAll, DamagedResumeFilesAreRefusedNamingTheProblem) {
  const auto dir = temp_dir("damaged_resume");
  const std::string sweep = "--planners scan --gu-counts 8 --seeds 2 --set lower_bound=false --quiet";
  const auto good = dir / "good.json";
  ASSERT_EQ(run_bench_all(sweep + " --out " + good.string()).code, 0);
  const std::string text = slurp(good);
  write_text(dir / "truncated.json", text.substr(0, text.size() / 2));
  auto doc = read_json(good);
  doc["runs"][1]["distance_m"] = "far";
  write_text(dir / "corrupt.json", doc.dump());
  doc = read_json(good);
  doc["runs"].push_back(doc["runs"][0]);
  write_text(dir / "oversized.json", doc.dump());
  doc = read_json(good);
  doc["runs"][0]["info"] = "DEEP";
  std::string deep = doc.dump();
  deep.replace(deep.find("\"DEEP\""), 6, std::string(100000, '[') + std::string(100000, ']'));
  write_text(dir / "deep.json", deep);
  const std::pair<const char*, const char*> cases[] = {
      {"truncated.json", "malformed JSON"}, {"corrupt.json", "runs[1]: a damaged run"},
      {"oversized.json", "runs[2] repeats an earlier run"}, {"deep.json", "nested deeper than 64 levels"}};
  for (const auto& [file, message] : cases) {
    const auto r = run_bench_all(sweep + " --resume " + (dir / file).string() + " --out " + (dir / "o.json").string());
    EXPECT_EQ(r.code, 2) << file << "\n" << r.output;
    EXPECT_THAT(r.output, HasSubstr(message)) << file;
    EXPECT_FALSE(fs::exists(dir / "o.json")) << file;
  }
  fs::remove_all(dir);
}

TEST(Td3Checkpoint, DamagedFilesThrowTheDocumentedErrorNeverCrash) {
  const auto dir = temp_dir("damaged_td3");
  td3::Td3Hyper h;
  h.actor_hidden = h.critic_hidden = {8};
  h.batch = 4;
  h.learning_starts = 4;
  h.buffer_capacity = 32;
  td3::Td3Agent a(3, 1, h, 1);
  const auto good = dir / "good.ckpt";
  td3::save_checkpoint(a, good.string());
  const std::string bytes = slurp(good);
  auto load = [&](const std::string& content) {
    const auto p = dir / "bad.ckpt";
    std::ofstream(p, std::ios::binary) << content;
    td3::Td3Agent b(3, 1, h, 1);
    td3::load_checkpoint(b, p.string());
  };
  EXPECT_NO_THROW(load(bytes));
  for (std::size_t cut : {std::size_t{0}, std::size_t{5}, std::size_t{12}, bytes.size() / 3, bytes.size() - 1})
    EXPECT_THAT([&] { load(bytes.substr(0, cut)); }, ThrowsMessage<InputError>(HasSubstr("checkpoint"))) << cut;
  std::string corrupt = bytes;
  corrupt[20] = static_cast<char>(corrupt[20] ^ 0x5A);  // inside the first item's name
  EXPECT_THAT([&] { load(corrupt); }, ThrowsMessage<InputError>(HasSubstr("checkpoint")));
  td3::Td3Hyper bigger = h;
  bigger.actor_hidden = {16};
  td3::Td3Agent c(3, 1, bigger, 1);
  td3::save_checkpoint(c, (dir / "big.ckpt").string());
  EXPECT_THAT([&] { load(slurp(dir / "big.ckpt")); }, ThrowsMessage<InputError>(HasSubstr("different state size")));
  fs::remove_all(dir);
}

TEST(BenchAll, FullDiskKeepsThePreviousOutputAndLeavesNoTemporary) {
  const auto dir = temp_dir("fulldisk");
  if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=64k") != 0) {
    fs::remove_all(dir);
    GTEST_SKIP() << "cannot mount a 64 KiB tmpfs at " << dir << " (needs root or CAP_SYS_ADMIN): " << std::strerror(errno);
  }
  const auto out = dir / "out.json";
  const std::string common = "--planners scan --set lower_bound=false --quiet --out " + out.string();
  ASSERT_EQ(run_bench_all(common + " --gu-counts 8 --seeds 1").code, 0);
  const std::string previous = slurp(out);
  // --record-paths at I = 30 writes far more than the 64 KiB of the disk.
  const auto r = run_bench_all(common + " --gu-counts 30 --seeds 10 --record-paths");
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("No space left on device"));
  EXPECT_THAT(r.output, HasSubstr("is unchanged"));
  EXPECT_EQ(slurp(out), previous);
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path(), out) << "left behind: " << e.path();
  ::umount(dir.c_str());
  fs::remove_all(dir);
}

TEST(Td3Resources, ABufferBeyondPhysicalMemoryIsRefusedNamingTheParameter) {
  auto p = make_planner("td3");
  p->set_params({{"buffer_capacity", 100000000}});
  // 1e8 transitions at I = 1000: (2 (2000 + 3 + 9) + 2 + 2) * 4 B = 16112 B each, 1.6 TB in all.
  EXPECT_THAT([&] { p->check_resources(1000); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("planners.td3.buffer_capacity = 100000000"),
                                              HasSubstr("1.61e+03 GB at I = 1000"),
                                              HasSubstr("physical memory"))));
  auto small = make_planner("td3");
  small->set_params({{"buffer_capacity", 1000}});
  EXPECT_NO_THROW(small->check_resources(30));
  EXPECT_NO_THROW(make_planner("scan")->check_resources(10000));  // planners without a hook accept any size
}

TEST(Td3Resources, TheBufferEstimateIsWhatTheConstructorAllocates) {
  for (int I : {10, 20, 30}) {
    const int sd = td3::PheromoneEnv::state_dim_for(I, 3), ad = td3::PheromoneEnv::action_dim();
    td3::ReplayBuffer b(sd, ad, 50);
    const auto held = (b.states().size() + b.next_states().size() + b.actions().size() + b.rewards().size() +
                       b.not_done().size()) * sizeof(float);
    EXPECT_EQ(td3::ReplayBuffer::bytes_for(sd, ad, 50), held) << I;
  }
  EXPECT_EQ(td3::ReplayBuffer::bytes_for(td3::PheromoneEnv::state_dim_for(30, 0), 2, 100000), 52000000u);
  EXPECT_THAT([] { td3::check_buffer_fits("planners.x.buffer_capacity", 1000, 10, 2, 5, 1000); },
              ThrowsMessage<InputError>(AllOf(HasSubstr("planners.x.buffer_capacity = 1000"),
                                              HasSubstr("at most 10 transitions"))));
}

TEST(BenchAll, HStarWrittenOutBesideOptIsTheSameAltitudeListedTwice) {
  // h* as this build computes it (the digits can differ between builds: no fixed number here).
  const std::string h = nlohmann::json(Channel(preset("paper-calibrated")).optimal_altitude()).dump();
  const auto dir = temp_dir("hstar");
  const auto r = run_bench_all("--planners scan --gu-counts 10 --seeds 1 --quiet --altitudes opt," + h + " --out " +
                               (dir / "out.json").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(h + " resolves to h = " + h + " m, which is already listed"));
  EXPECT_FALSE(fs::exists(dir / "out.json"));
  fs::remove_all(dir);
}

// Ctrl-C inside a long training: the training's progress stays beside --out, a --resume
// goes on inside the cell, and the result is the uninterrupted one; the progress goes once stored.
TEST(BenchAll, CtrlCInsideATrainingKeepsItsProgressAndTheResumeEndsAsIfNeverStopped) {
  const auto dir = temp_dir("train_progress");
  const std::string sweep =
      "--planners td3 --gu-counts 5 --seeds 1 --td3-episodes 150 --set lower_bound=false --quiet "
      "--set planners.td3.hidden=32,32 --set planners.td3.step_cap=150 --set planners.td3.buffer_capacity=20000 ";
  const auto whole = run_bench_all(sweep + "--checkpoint 0 --out " + (dir / "whole.json").string());
  ASSERT_EQ(whole.code, 0) << whole.output;
  const auto progress = dir / "bench_all.progress";
  const auto has_progress = [&] {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(progress, ec))
      if (e.path().extension() == ".json") return true;
    return false;
  };
  const std::string flags = sweep + "--checkpoint 0.2 ";
  const int code = run_bench_all_and_signal(flags + "--out " + (dir / "a.json").string(), SIGINT, has_progress);
  ASSERT_EQ(code, kExitInterrupted);
  EXPECT_EQ(read_json(dir / "a.json")["runs"].size(), 0u);
  ASSERT_TRUE(has_progress());
  const auto resumed = run_bench_all(flags + "--resume " + (dir / "a.json").string() + " --out " + (dir / "b.json").string());
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_EQ(strip_timings(read_json(dir / "b.json")["runs"]), strip_timings(read_json(dir / "whole.json")["runs"]));
  EXPECT_FALSE(fs::exists(progress)) << "the stored run's progress files stayed";
  fs::remove_all(dir);
}
