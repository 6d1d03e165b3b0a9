#pragma once
// The bodies of the fuzz targets, shared by the libFuzzer entry points (fuzz/*.cpp,
// CMake option UAVVLC_FUZZ) and by tests/test_sweep_fuzz_corpus.cpp, which replays
// the checked-in corpus in every normal build.
//
// Contract under test: any input either parses or is answered with InputError (exit
// code 2 in bench_all). Any other exception, crash or sanitizer report is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/lib/config.hpp"
#include "bench/lib/runner.hpp"
#include "bench/lib/score.hpp"
#include "bench/lib/sweep.hpp"
#include "bench/lib/cetsp_instance.hpp"
#include "env/channel.hpp"
#include "env/mission.hpp"
#include "util/errors.hpp"
#include "planners/td3/checkpoint.hpp"
#include "planners/td3/td3_agent.hpp"
#include "planners/td3/training.hpp"
#include "util/checksum.hpp"

namespace uavvlc::fuzz {

// A --config file: bytes -> JSON -> merge_config -> finalize -> physics -> cells.
inline void config_input(const std::uint8_t* data, std::size_t size) {
  // nlohmann's own parser is not under test; its rejections are bench_all's "malformed JSON".
  const auto j = nlohmann::json::parse(data, data + size, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return;
  try {
    BenchConfig c;
    merge_config(c, j);
    finalize(c);
    const Channel ch(c.env);
    const auto alts = resolve_altitudes(c, ch);
    // The sweep size is bounded by the validated ranges, but can still be 1e10 cells.
    const double n = static_cast<double>(c.sweep.planners.size()) * c.sweep.gu_counts.size() * alts.size() *
                     c.sweep.seeds;
    if (n <= 1e5) (void)make_cells(c, alts);
    nlohmann::json out = c;  // the `config` written back must serialize
    (void)out.dump();
  } catch (const InputError&) {
  }
}

// The command-line list parsers: the first byte picks --altitudes, --gu-counts or --shard.
inline void list_input(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 3) {
      case 0: (void)parse_altitudes(text); break;
      case 1: (void)parse_int_list(text, "--gu-counts"); break;
      default: (void)parse_shard(text); break;
    }
  } catch (const InputError&) {
  }
}

// A CETSP instance file (env/cetsp_instance.*): bytes -> parse -> a Scenario that the
// mission simulator accepts (the start and every centre inside the area).
inline void instance_input(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const CetspInstance inst = parse_cetsp_instance(in, "fuzz", 2.0);
    const Scenario& s = inst.scenario;
    if (!(s.service_radius_m > 0) || s.gus.empty() || !(s.area_m > 0)) throw std::logic_error("bad scenario accepted");
    auto inside = [&](Vec2 p) { return p.x >= 0 && p.y >= 0 && p.x <= s.area_m && p.y <= s.area_m; };
    if (!inside(s.start)) throw std::logic_error("start outside the area");
    for (const auto& g : s.gus)
      if (!inside(g)) throw std::logic_error("centre outside the area");
    if (s.gus.size() <= 64) (void)replay(s, {s.start, s.gus.front()});
  } catch (const InputError&) {
  }
}

// The agent every checkpoint of fuzz/corpus/td3_checkpoint was written from.
inline td3::Td3Hyper checkpoint_hyper() {
  td3::Td3Hyper h;
  h.actor_hidden = h.critic_hidden = {8};
  h.batch = 4;
  h.learning_starts = 4;
  h.buffer_capacity = 32;
  return h;
}

// A TD3 checkpoint file (planners/td3/checkpoint.hpp, its public load API): bytes -> file
// -> load into an agent of the corpus' shape, with the replay buffer. Damaged files must
// be answered with InputError, never a crash or an out-of-range buffer.
inline void td3_checkpoint_input(const std::uint8_t* data, std::size_t size) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("uavvlc_fuzz_td3_" + std::to_string(::getpid()) + ".ckpt")).string();
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  td3::Td3Agent agent(3, 1, checkpoint_hyper(), 1);
  try {
    td3::load_checkpoint(agent, path, true);
    auto& R = agent.buffer();
    const int cap = checkpoint_hyper().buffer_capacity;
    if (R.size() < 0 || R.size() > cap) throw std::logic_error("a buffer size beyond the capacity was accepted");
    if (R.next_index() < 0 || R.next_index() >= cap) throw std::logic_error("a buffer position beyond the capacity was accepted");
  } catch (const InputError&) {
  }
  std::remove(path.c_str());
}

// The fingerprint every progress file of fuzz/corpus/td3_progress was written with.
inline nlohmann::json progress_fingerprint() { return {{"planner", "fuzz"}, {"seed", 1}}; }

// The training state every progress file of fuzz/corpus/td3_progress was written from.
inline td3::TrainingState progress_state() {
  td3::TrainingState st{td3::Td3Agent(3, 1, checkpoint_hyper(), 1), Rng(2)};
  st.best = {st.agent.actor(), {}, 0, false};
  return st;
}

// A TD3 progress file (planners/td3/training.hpp, load_progress): bytes -> PATH beside a valid
// agent file "agent.ckpt" -> load into a state of the corpus' shape. An odd first byte means:
// the rest is a JSON document whose checksum is set right before writing, so that the fuzzer
// also reaches the checks behind the checksum (a random change almost never passes it).
// Anything but InputError, or a refused file that changed the state, is a finding.
inline void td3_progress_input(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  // One folder per process with the agent file, removed when the process ends.
  static const struct Scratch {
    fs::path dir = fs::temp_directory_path() / ("uavvlc_fuzz_progress_" + std::to_string(::getpid()));
    Scratch() {
      fs::create_directories(dir);
      td3::TrainingState st = progress_state();
      td3::save_checkpoint(st.agent, (dir / "agent.ckpt").string(), true);
    }
    ~Scratch() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  } scratch;
  const fs::path& dir = scratch.dir;
  std::string bytes(reinterpret_cast<const char*>(data), size);
  if (size > 0 && (data[0] & 1)) {
    nlohmann::json j = nlohmann::json::parse(bytes.substr(1), nullptr, false);
    if (j.is_object()) {
      j.erase("checksum");
      const std::string sum = fnv1a64_hex(j.dump());
      j["checksum"] = sum;
      bytes = j.dump();
    }
  }
  const std::string path = (dir / "run.json").string();
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  td3::TrainingState st = progress_state();
  const nlohmann::json before = st.curve;
  try {
    if (!td3::load_progress(st, path, progress_fingerprint())) throw std::logic_error("an existing file was not read");
    if (st.episode < 0 || st.transitions < 0 || static_cast<int>(st.curve.episode.size()) != st.episode)
      throw std::logic_error("an inconsistent progress file was accepted");
  } catch (const InputError&) {
    if (nlohmann::json(st.curve) != before || st.episode != 0) throw std::logic_error("a refused file was half-loaded");
  }
}

// True if some number anywhere in `j` is NaN or infinite (written as null: a silent change).
inline bool holds_non_finite(const nlohmann::json& j) {
  std::vector<const nlohmann::json*> todo{&j};
  while (!todo.empty()) {
    const nlohmann::json* v = todo.back();
    todo.pop_back();
    if (v->is_number_float() && !std::isfinite(v->get<double>())) return true;
    if (v->is_structured())
      for (const auto& x : *v) todo.push_back(&x);
  }
  return false;
}

// A `bench_all score` paths file (bench/lib/score.*, schema uavvlc.paths/1): bytes -> text
// parser (Python's NaN / Infinity included) -> validation -> replay by the judge. Small files
// on the default area are scored in full (lower bound off: it has its own tests and costs
// 0.3 s at I = 30); the document must hold one run per entry and finite numbers only.
inline void paths_input(const std::uint8_t* data, std::size_t size) {
  try {
    nlohmann::json doc = parse_paths_text(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
    const std::size_t n = check_paths(doc);
    if (n == 0) throw std::logic_error("a paths file without entries was accepted");
    const auto& c = doc.contains("config") ? doc.at("config") : nlohmann::json::object();
    bool small = n <= 8 && !c.contains("env") && !c.contains("preset");
    for (const auto& e : doc.at("paths")) small = small && e.at("gu_count").get<int>() <= 16;
    if (!small) return;
    doc["config"]["lower_bound"] = false;
    const nlohmann::json out = score_paths(doc, true);
    if (out.at("runs").size() != n) throw std::logic_error("the scored document lost or added runs");
    if (holds_non_finite(out)) throw std::logic_error("a non-finite number reached the scored document");
    (void)out.dump();
  } catch (const InputError&) {
  }
}

}  // namespace uavvlc::fuzz
