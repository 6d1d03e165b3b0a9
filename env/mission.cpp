#include "env/mission.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "geom/order.hpp"
#include "util/errors.hpp"

namespace uavvlc {
namespace {
// Slack for rounding when a path runs along the area's edge or ends on a waypoint.
constexpr double kEps = 1e-9;
}  // namespace

Mission::Mission(const Scenario& s) : s_(s), r2_(s.service_radius_m * s.service_radius_m) {
  gx_.reserve(s.gus.size());
  gy_.reserve(s.gus.size());
  for (const auto& g : s.gus) {
    gx_.push_back(g.x);
    gy_.push_back(g.y);
  }
  served_.assign(s.gus.size(), 0);
  covered_.assign(s.gus.size(), 0);
  served_slot_.assign(s.gus.size(), -1);
  service_order_.reserve(s.gus.size());
  eligible_.reserve(s.gus.size());
  reset();
}

void Mission::reset() {
  pos_ = s_.start;
  distance_ = 0.0;
  slots_ = served_count_ = refused_ = 0;
  complete_ = waiting_ = all_served_ = false;
  std::fill(served_.begin(), served_.end(), 0);
  std::fill(served_slot_.begin(), served_slot_.end(), -1);
  service_order_.clear();
  SlotOutcome slot0;
  evaluate_slot(slot0);
}

SlotOutcome Mission::step(double heading_rad, double speed_frac) {
  const double len = std::clamp(speed_frac, 0.0, 1.0) * s_.d_max_m;
  return move({len * std::cos(heading_rad), len * std::sin(heading_rad)});
}

SlotOutcome Mission::move(Vec2 delta) {
  SlotOutcome out;
  if (complete_) {
    out.complete = true;
    return out;
  }
  double len = norm(delta);
  if (len > s_.d_max_m) {  // Eq. (5c)
    delta = (s_.d_max_m / len) * delta;
    len = s_.d_max_m;
  }
  Vec2 next = pos_ + delta;
  const double D = s_.area_m;
  if (next.x < -kEps || next.y < -kEps || next.x > D + kEps || next.y > D + kEps) {
    out.refused = true;  // boundary rule: the move is not made
    ++refused_;
  } else {
    pos_ = {std::clamp(next.x, 0.0, D), std::clamp(next.y, 0.0, D)};
    out.moved_m = len;
    distance_ += len;
  }
  ++slots_;
  evaluate_slot(out);
  return out;
}

void Mission::evaluate_slot(SlotOutcome& out) {
  const std::size_t I = gx_.size();
  const double px = pos_.x, py = pos_.y;
  eligible_.clear();
  for (std::size_t i = 0; i < I; ++i) {
    const double dx = gx_[i] - px, dy = gy_[i] - py;
    const bool b = dx * dx + dy * dy <= r2_;  // Eq. (3): H >= H_th
    covered_[i] = b;
    if (b && !served_[i]) eligible_.push_back(static_cast<int>(i));  // Eq. (4)
  }
  const std::size_t K = static_cast<std::size_t>(s_.K_up);
  if (eligible_.size() > K) {
    // Eq. (5a): the K_up highest gains = smallest horizontal distances, ties to the lower index.
    auto d2 = [&](int i) {
      const double dx = gx_[i] - px, dy = gy_[i] - py;
      return dx * dx + dy * dy;
    };
    geom::nearest_first(eligible_, K, d2);
    waiting_ = true;
    eligible_.resize(K);
  } else {
    waiting_ = false;
  }
  for (int i : eligible_) {
    served_[i] = 1;
    served_slot_[i] = slots_;
    service_order_.push_back(i);
  }
  served_count_ += static_cast<int>(eligible_.size());
  out.served_now = static_cast<int>(eligible_.size());
  all_served_ = served_count_ == static_cast<int>(I);
  complete_ = all_served_ && (!s_.closed_tour || dist2(pos_, s_.start) <= kEps * kEps);
  out.complete = complete_;
}

ReplayResult replay(const Scenario& s, const Path& path) {
  Mission m(s);
  ReplayResult r;
  r.path_length_m = path_length(path);
  r.flown.push_back(m.position());
  auto record = [&](const SlotOutcome& o) {
    r.max_slot_m = std::max(r.max_slot_m, o.moved_m);
    r.flown.push_back(m.position());
  };
  auto hover_while_waiting = [&] {
    while (!m.complete() && m.waiting()) record(m.move({0.0, 0.0}));
  };
  hover_while_waiting();
  Vec2 from = s.start;
  for (const Vec2& wp : path) {
    if (m.complete()) break;
    const double len = dist(from, wp);
    if (len <= kEps) {
      from = wp;
      continue;
    }
    const double slots_needed = std::ceil(len / s.d_max_m - 1e-12);
    if (!(slots_needed <= 1e9))  // also catches inf and NaN from a malformed path
      throw InputError("replay: a path segment of " + std::to_string(len) + " m needs more than 1e9 slots of d_max");
    const int k = static_cast<int>(slots_needed);
    for (int j = 1; j <= k && !m.complete(); ++j) {
      const Vec2 target = j == k ? wp : from + (static_cast<double>(j) / k) * (wp - from);
      const SlotOutcome o = m.move(target - m.position());
      record(o);
      hover_while_waiting();  // a refused move (boundary rule) just leaves the UAV where it is
    }
    from = wp;
  }
  r.complete = m.complete();
  r.served_count = m.served_count();
  r.served_all = r.served_count == s.gu_count();
  r.distance_m = m.distance();
  r.slots = m.slots();
  r.refused_moves = m.refused_moves();
  r.served_slot.resize(s.gus.size());
  for (int i = 0; i < s.gu_count(); ++i) r.served_slot[i] = m.served_slot(i);
  r.served_order = m.service_order();
  return r;
}

}  // namespace uavvlc
