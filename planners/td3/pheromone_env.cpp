#include "planners/td3/pheromone_env.hpp"

#include <algorithm>
#include <cmath>

#include "geom/order.hpp"

namespace uavvlc::td3 {

PheromoneEnv::PheromoneEnv(const Scenario& s, const PheromoneReward& r, int step_cap, Encoding enc)
    : sc_(s), m_(s), rw_(r), step_cap_(step_cap), I_(s.gu_count()), k_(std::min(enc.nearest_k, s.gu_count())),
      vector_action_(enc.vector_action),
      rsv_(s.service_radius_m), rrx_(s.reception_radius_m), d_prev_(s.gus.size()), d_now_(s.gus.size()) {
  order_.reserve(s.gus.size());
}

double PheromoneEnv::heading(float a0) { return M_PI * (static_cast<double>(a0) + 1.0); }
double PheromoneEnv::speed_frac(float a1) { return 0.5 * (static_cast<double>(a1) + 1.0); }

std::pair<double, double> PheromoneEnv::command(const VecF& a) const {
  if (!vector_action_) return {heading(a(0)), speed_frac(a(1))};
  const double x = a(0), y = a(1), len = std::hypot(x, y);
  return {len > 0.0 ? std::atan2(y, x) : 0.0, std::min(1.0, len)};
}

double PheromoneEnv::r_tanh(double z) const { return 2.0 / (1.0 + std::exp(-z / (I_ * rw_.kappa_cov))) - 1.0; }

void PheromoneEnv::distances(std::vector<double>& d) const {
  const auto& gus = m_.scenario().gus;
  const Vec2 p = m_.position();
  for (int i = 0; i < I_; ++i) d[i] = dist(p, gus[i]);
}

double PheromoneEnv::guide(const std::vector<double>& d) const {
  double g = 0.0;
  bool any = false;
  for (int i = 0; i < I_; ++i) {
    if (m_.served(i)) continue;
    const double gi = std::max(0.0, d[i] - rrx_);
    g = any ? std::min(g, gi) : gi;
    any = true;
  }
  return g;
}

void PheromoneEnv::observe(VecF& s) const {
  s.resize(state_dim());
  for (int i = 0; i < I_; ++i) {
    s(i) = m_.covered(i) ? 1.0f : 0.0f;     // b_{i,n}
    s(I_ + i) = m_.served(i) ? 1.0f : 0.0f;  // c_{i,n}
  }
  const double D = m_.scenario().area_m;
  s(2 * I_) = static_cast<float>(m_.position().x / D);
  s(2 * I_ + 1) = static_cast<float>(m_.position().y / D);
  s(2 * I_ + 2) = static_cast<float>(r_tanh(zeta_));
  if (k_ == 0) return;
  // Nearest-k unserved GUs, nearest first (ties by index: deterministic).
  order_.clear();
  for (int i = 0; i < I_; ++i)
    if (!m_.served(i)) order_.push_back(i);
  const auto& gus = m_.scenario().gus;
  const Vec2 p = m_.position();
  const int n = std::min<int>(k_, static_cast<int>(order_.size()));
  geom::nearest_first(order_, static_cast<std::size_t>(n), [&](int i) { return dist2(p, gus[i]); });
  float* f = s.data() + 2 * I_ + 3;
  for (int q = 0; q < k_; ++q, f += 3) {
    if (q < n) {
      f[0] = static_cast<float>((gus[order_[q]].x - p.x) / D);
      f[1] = static_cast<float>((gus[order_[q]].y - p.y) / D);
      f[2] = 1.0f;
    } else {
      f[0] = f[1] = f[2] = 0.0f;
    }
  }
}

void PheromoneEnv::reset(VecF& state) { reset(state, sc_.start); }

void PheromoneEnv::reset(VecF& state, Vec2 start) {
  if (!(m_.scenario().start == start)) {
    Scenario moved = sc_;
    moved.start = start;
    m_ = Mission(moved);
  }
  m_.reset();  // slot 0 (the start) is evaluated: GUs under the start are served there
  zeta_ = 0.0;
  level_prev_ = r_tanh(0.0);
  distances(d_prev_);
  guide_prev_ = guide(d_prev_);
  observe(state);
}

// Sum over the unserved GUs of the approach that kappa_con pays this slot (Eq. 13, or its
// clamped form), from d_prev_ to d_now_.
double PheromoneEnv::approach() const {
  double sum = 0.0;
  for (int i = 0; i < I_; ++i) {
    if (m_.served(i)) continue;
    if (rw_.con_clamped)
      sum += std::clamp(d_prev_[i], rsv_, rrx_) - std::clamp(d_now_[i], rsv_, rrx_);
    else if (d_now_[i] > rsv_ && d_now_[i] <= rrx_)
      sum += d_prev_[i] - d_now_[i];
  }
  return sum;
}

EnvStep PheromoneEnv::step(const VecF& a, VecF& next_state) {
  EnvStep out;
  const auto [theta, v] = command(a);
  out.slot = m_.step(theta, v);
  distances(d_now_);
  // Eq. (12) with the indicator of Eq. (13).
  double z = zeta_ + out.slot.served_now * rw_.kappa_cov - rw_.kappa_dis;
  if (rw_.rho != 0.0) z += rw_.rho * approach();
  if (out.slot.refused) z -= rw_.P_ob;
  const double g = guide(d_now_);  // g_n: the distances after this slot's move, the GUs still unserved
  z += rw_.rho_guide * (guide_prev_ - g);
  guide_prev_ = g;
  d_prev_.swap(d_now_);
  zeta_ = z;
  // Eq. (6), as printed (level) or as its change (difference).
  const double level = r_tanh(zeta_);
  double r = rw_.difference ? level - level_prev_ : level;
  level_prev_ = level;
  if (out.slot.complete) {
    out.terminal = true;
    if (m_.distance() > 0.0) r += rw_.kappa_r_dis / m_.distance();
  }
  out.reward = static_cast<float>(r);
  out.truncated = !out.terminal && m_.slots() >= step_cap_;
  observe(next_state);
  return out;
}

}  // namespace uavvlc::td3
