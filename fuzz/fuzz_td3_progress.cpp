// libFuzzer target: the TD3 progress file (planners/td3/training.hpp, load_progress), the
// JSON half of a stopped training that bench_all --resume continues.
// Build: CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DUAVVLC_FUZZ=ON && ninja -C build-fuzz fuzz_td3_progress
// Run:   build-fuzz/fuzz_td3_progress -max_total_time=60 fuzz/corpus/td3_progress
#include "fuzz/targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  uavvlc::fuzz::td3_progress_input(data, size);
  return 0;
}
