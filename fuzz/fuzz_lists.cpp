// libFuzzer target: the command-line list parsers (--altitudes, --gu-counts, --shard).
// Run: build-fuzz/fuzz_lists -max_total_time=60 fuzz/corpus/lists
#include "fuzz/targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  uavvlc::fuzz::list_input(data, size);
  return 0;
}
