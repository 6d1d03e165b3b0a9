#pragma once
// Analysis of a training curve (episode returns and lengths) that may rise and then fall:
// the convergence rule of Fig. 2(c) ("converges in about 2000 instead of 4000", Sec. IV)
// read both in episodes and in environment steps (time slots), how much of its best level
// the curve has lost by the end, and the oscillation of its last quarter.
#include <nlohmann/json_fwd.hpp>
#include <vector>

namespace uavvlc::td3 {

/// What analyze_curve reports (episode numbers are 1-based; -1 = not defined).
struct CurveSummary {
  int window = 0;                 // moving-average window w = max(10, episodes / 20)
  double peak_ma = 0.0;           // highest moving average MA_e (e >= w)
  double low_ma = 0.0;            // lowest moving average
  double final_ma = 0.0;          // MA at the last episode
  int peak_episode = -1;          // where the highest MA is reached
  int convergence_episode = -1;   // first episode whose MA is within 5% of the MA range below the peak
  long long convergence_steps = -1;  // environment steps (slots) flown in episodes 1..convergence_episode
  int settled_episode = -1;       // first episode from which MA stays within that band around its final value
  double final_drop = 0.0;        // (peak_ma - final_ma) / (peak_ma - low_ma): 0 ends at the peak, 1 at the bottom
  double last_quarter_mean = 0.0; // mean return of the last quarter of the episodes
  double last_quarter_std = 0.0;  // its (population) standard deviation
  double last_quarter_cv = 0.0;   // std / |mean| (0 when the mean is 0): the oscillation measure
};

/// Every field of the summary under its own name (the planner's info.curve, the Python binding).
void to_json(nlohmann::json& j, const CurveSummary& s);

/// Analyses episode returns `ret` and lengths `len` (same size; len may be empty, then the
/// step counts stay -1) with a moving-average window of `window` episodes (0: the planners'
/// max(10, episodes / 20)) and a band of `band` times the moving average's range (the planners'
/// 0.05). Throws std::invalid_argument when sizes differ, window < 0 or band is not in (0, 1).
CurveSummary analyze_curve(const std::vector<double>& ret, const std::vector<int>& len, int window = 0,
                           double band = 0.05);

}  // namespace uavvlc::td3
