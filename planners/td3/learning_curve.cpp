#include "planners/td3/learning_curve.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numeric>
#include <stdexcept>

namespace uavvlc::td3 {
namespace {

// Mean and population std of ret[from..end).
void tail_stats(const std::vector<double>& ret, std::size_t from, CurveSummary& s) {
  const auto n = static_cast<double>(ret.size() - from);
  const double mean = std::accumulate(ret.begin() + from, ret.end(), 0.0) / n;
  double var = 0.0;
  for (std::size_t e = from; e < ret.size(); ++e) var += (ret[e] - mean) * (ret[e] - mean);
  s.last_quarter_mean = mean;
  s.last_quarter_std = std::sqrt(var / n);
  s.last_quarter_cv = mean != 0.0 ? s.last_quarter_std / std::abs(mean) : 0.0;
}

// The moving average MA_e = mean of ret[e-w+1..e] (fewer at the start), one value per episode.
std::vector<double> moving_average(const std::vector<double>& ret, int window) {
  std::vector<double> ma(ret.size(), 0.0);
  double acc = 0.0;
  for (std::size_t e = 0; e < ret.size(); ++e) {
    acc += ret[e];
    if (e >= static_cast<std::size_t>(window)) acc -= ret[e - window];
    ma[e] = acc / static_cast<double>(std::min<std::size_t>(e + 1, window));
  }
  return ma;
}

}  // namespace

CurveSummary analyze_curve(const std::vector<double>& ret, const std::vector<int>& len, int window,
                           double band_fraction) {
  if (!len.empty() && len.size() != ret.size())
    throw std::invalid_argument("analyze_curve: episode lengths and returns differ in size");
  if (window < 0) throw std::invalid_argument("analyze_curve: window must be >= 0 (0: max(10, episodes / 20))");
  if (!(band_fraction > 0.0 && band_fraction < 1.0))
    throw std::invalid_argument("analyze_curve: band must be in (0, 1) (the planners': 0.05)");
  CurveSummary s;
  const int n = static_cast<int>(ret.size());
  s.window = window > 0 ? window : std::max(10, n / 20);
  if (n < s.window) return s;
  tail_stats(ret, ret.size() - std::max<std::size_t>(1, ret.size() / 4), s);
  const auto ma = moving_average(ret, s.window);
  const auto first = ma.begin() + (s.window - 1);
  const auto peak = std::max_element(first, ma.end());
  s.peak_ma = *peak, s.low_ma = *std::min_element(first, ma.end()), s.final_ma = ma.back();
  s.peak_episode = static_cast<int>(peak - ma.begin()) + 1;
  const double band = band_fraction * (s.peak_ma - s.low_ma);
  s.final_drop = s.peak_ma > s.low_ma ? (s.peak_ma - s.final_ma) / (s.peak_ma - s.low_ma) : 0.0;
  // Rise: the first time the curve reaches its best level (a curve that later falls has
  // still converged there; final_drop says how much of it is lost by the end).
  const auto reach = std::find_if(first, ma.end(), [&](double v) { return v >= s.peak_ma - band; });
  s.convergence_episode = static_cast<int>(reach - ma.begin()) + 1;
  if (!len.empty())
    s.convergence_steps = std::accumulate(len.begin(), len.begin() + s.convergence_episode, 0LL);
  // Settle: the earlier rule, from which episode on MA stays near its final value.
  int e = n - 1;
  while (e >= s.window - 1 && std::abs(ma[e] - s.final_ma) <= band) --e;
  s.settled_episode = e + 2;
  return s;
}

void to_json(nlohmann::json& j, const CurveSummary& s) {
  j = {{"window", s.window},
       {"peak_ma", s.peak_ma},
       {"low_ma", s.low_ma},
       {"final_ma", s.final_ma},
       {"peak_episode", s.peak_episode},
       {"convergence_episode", s.convergence_episode},
       {"convergence_steps", s.convergence_steps},
       {"settled_episode", s.settled_episode},
       {"final_drop", s.final_drop},
       {"last_quarter_mean", s.last_quarter_mean},
       {"last_quarter_std", s.last_quarter_std},
       {"last_quarter_cv", s.last_quarter_cv}};
}

}  // namespace uavvlc::td3
