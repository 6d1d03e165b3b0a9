// Replays the checked-in fuzz corpus (fuzz/corpus/) through the fuzz target bodies
// in every build, so a crash the fuzzer once found stays fixed without clang.
// The bodies throw on anything but InputError; here that fails the test.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "fuzz/targets.hpp"

namespace fs = std::filesystem;

static void replay(const char* folder, void (*body)(const std::uint8_t*, std::size_t)) {
  const fs::path dir = fs::path(UAVVLC_SOURCE_DIR) / "fuzz" / "corpus" / folder;
  ASSERT_TRUE(fs::is_directory(dir)) << dir;
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::ifstream f(e.path(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(f)), {});
    EXPECT_NO_THROW(body(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size())) << e.path();
    ++n;
  }
  EXPECT_GT(n, 0);
}

TEST(SweepFuzzCorpus, ConfigParser) { replay("config", uavvlc::fuzz::config_input); }
TEST(SweepFuzzCorpus, ListParsers) { replay("lists", uavvlc::fuzz::list_input); }

TEST(SweepFuzzCorpus, BodiesRejectWithInputErrorOnly) {
  // Inputs of each kind docs/bad-input.md lists; none may escape as another exception.
  for (const std::string s : {"{\"env\": {\"C_th_bps_hz\": NaN}}", "{\"env\": {\"K_up\": 0}}", "{\"sweep\": 3}",
                              "{\"sweep\": {\"gu_counts\": [0]}}", "{\"planners\": {\"scan\": 1}}",
                              "{\"planners\": {\"nope\": {}}}", "[]", "{\"env\": {\"d_max_m\": -1}}",
                              "{\"sweep\": {\"altitudes\": [9]}}", "{\"sweep\": {\"gu_counts\": [1e300]}}"})
    EXPECT_NO_THROW(uavvlc::fuzz::config_input(reinterpret_cast<const std::uint8_t*>(s.data()), s.size())) << s;
  for (const std::string& s : {std::string("\0nan", 4), std::string("\0-1:5:0", 7), std::string("\x01", 1),
                              std::string("\x02" "99999999/1", 11)})
    EXPECT_NO_THROW(uavvlc::fuzz::list_input(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()));
}

TEST(SweepFuzzCorpus, InstanceParser) { replay("instance", uavvlc::fuzz::instance_input); }

TEST(SweepFuzzCorpus, Td3CheckpointReader) { replay("td3_checkpoint", uavvlc::fuzz::td3_checkpoint_input); }
TEST(SweepFuzzCorpus, PathsFileReader) { replay("paths", uavvlc::fuzz::paths_input); }
TEST(SweepFuzzCorpus, Td3ProgressReader) { replay("td3_progress", uavvlc::fuzz::td3_progress_input); }

// The corpus starts the fuzzer from files that load: a damaged one is the fuzzer's to make.
TEST(SweepFuzzCorpus, Td3ProgressCorpusHoldsLoadableFiles) {
  const fs::path dir = fs::temp_directory_path() / ("uavvlc_progress_corpus_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  auto st = uavvlc::fuzz::progress_state();
  uavvlc::td3::save_checkpoint(st.agent, (dir / "agent.ckpt").string(), true);
  fs::copy_file(fs::path(UAVVLC_SOURCE_DIR) / "fuzz/corpus/td3_progress/episode3.json", dir / "run.json");
  ASSERT_TRUE(uavvlc::td3::load_progress(st, (dir / "run.json").string(), uavvlc::fuzz::progress_fingerprint()));
  EXPECT_EQ(st.episode, 3);
  fs::remove_all(dir);
}
