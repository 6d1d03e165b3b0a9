#pragma once
// Training output for a person watching: a one-line progress bar on stderr.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>

#include "planners/td3/training.hpp"

namespace uavvlc::td3 {

// A one-line progress bar on stderr, about 100 updates per run, only when stderr is a terminal.
class ProgressBar {
 public:
  ProgressBar(bool wanted, std::string name, int gu_count, int episodes)
      : on_(wanted && isatty(STDERR_FILENO)), name_(std::move(name)), I_(gu_count), episodes_(episodes) {}
  ~ProgressBar() {
    if (on_) std::fprintf(stderr, "\n");
  }
  void update(int done, double ret, int served, const Rollout& best) const {
    if (!on_ || (done % std::max(1, episodes_ / 100) != 0 && done != episodes_)) return;
    const int w = 30, filled = static_cast<int>(w * (done + 0.0) / episodes_);
    std::fprintf(stderr, "\r%s I=%d [%.*s%*s] %d/%d ret %.2f served %d/%d best %d/%d %.0f m ", name_.c_str(), I_, filled,
                 "##############################", w - filled, "", done, episodes_, ret, served, I_, best.served, I_,
                 best.distance_m);
  }

 private:
  bool on_;
  std::string name_;
  int I_, episodes_;
};

}  // namespace uavvlc::td3
