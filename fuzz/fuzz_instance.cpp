// libFuzzer target: the CETSP instance importer (bench/lib/cetsp_instance.cpp).
// Build: CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DUAVVLC_FUZZ=ON && ninja -C build-fuzz fuzz_instance
// Run:   build-fuzz/fuzz_instance -max_total_time=60 fuzz/corpus/instance
#include "fuzz/targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  uavvlc::fuzz::instance_input(data, size);
  return 0;
}
