// libFuzzer target: the bench configuration parser (bench/lib/config.cpp).
// Build: CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DUAVVLC_FUZZ=ON && ninja -C build-fuzz fuzz_config
// Run:   build-fuzz/fuzz_config -max_total_time=60 fuzz/corpus/config
#include "fuzz/targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  uavvlc::fuzz::config_input(data, size);
  return 0;
}
