#pragma once
// The bodies of the fuzz targets, shared by the libFuzzer entry points (fuzz/*.cpp,
// CMake option UAVVLC_FUZZ) and by tests/test_sweep_fuzz_corpus.cpp, which replays
// the checked-in corpus in every normal build.
//
// Contract under test: any input either parses or is answered with InputError (exit
// code 2 in bench_all). Any other exception, crash or sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "bench/lib/config.hpp"
#include "bench/lib/runner.hpp"
#include "bench/lib/sweep.hpp"
#include "env/channel.hpp"
#include "env/errors.hpp"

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

// Hook for the CETSP instance parser (env/cetsp_instance.*, another branch): add
//   inline void instance_input(const std::uint8_t* data, std::size_t size) { ... }
// calling its parse function and catching InputError only, plus fuzz/fuzz_instance.cpp
// (a copy of fuzz/fuzz_config.cpp calling it) and a corpus folder fuzz/corpus/instance.
// CMake builds every fuzz/*.cpp as its own libFuzzer binary; no CMake edit needed.

}  // namespace uavvlc::fuzz
