// libFuzzer target: the paths file of `bench_all score` (bench/lib/score.cpp, uavvlc.paths/1).
// Build: CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DUAVVLC_FUZZ=ON && ninja -C build-fuzz fuzz_paths
// Run:   build-fuzz/fuzz_paths -max_total_time=60 fuzz/corpus/paths
#include "fuzz/targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  uavvlc::fuzz::paths_input(data, size);
  return 0;
}
