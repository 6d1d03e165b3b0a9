#pragma once
// The process-wide interrupt flag: the Ctrl-C handler sets it, and every long loop of the
// suite (planners, the bound, the sweep) asks it, so that one signal stops everything promptly.
#include <atomic>

namespace uavvlc {

inline std::atomic<bool>& interrupt_flag() {
  static std::atomic<bool> flag{false};
  return flag;
}

}  // namespace uavvlc
