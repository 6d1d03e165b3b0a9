#include "geom/ils.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom/order.hpp"

namespace uavvlc::geom {
namespace {


// Cheapest point of disk d between u and v: the point and its insertion cost
// |u-q| + |q-v| - |u-v| (v == nullptr: an open path's end, cost |u-q|).
struct Insertion {
  Vec2 q;
  double cost;
};

Insertion insert_cost(Vec2 u, const Vec2* v, const Disk& d) {
  if (!v) {
    const Vec2 q = project_to_disk(u, d);
    return {q, dist(u, q)};
  }
  const Vec2 q = two_neighbour_step(u, *v, d);
  return {q, dist(u, q) + dist(q, *v) - dist(u, *v)};
}

// A lower bound on insert_cost, O(1): |u-q| >= |u-c| - r for q in the disk.
double insert_cost_floor(Vec2 u, const Vec2* v, const Disk& d) {
  if (!v) return std::max(0.0, dist(u, d.c) - d.r);
  return std::max(0.0, dist(u, d.c) + dist(d.c, *v) - 2.0 * d.r - dist(u, *v));
}

// A tour under local search: disk indices in visiting order and one point each.
class Tour {
 public:
  Tour(Vec2 s, const std::vector<Disk>& disks, bool closed) : s_(s), disks_(&disks), closed_(closed) {}

  std::vector<int> ord;
  std::vector<Vec2> pt;

  int size() const { return static_cast<int>(ord.size()); }
  // Position -1 is the start; position n the start again (closed) or nothing (open).
  const Vec2* at(int i) const {
    if (i < 0) return &s_;
    if (i >= size()) return closed_ ? &s_ : nullptr;
    return &pt[i];
  }
  static double leg(const Vec2* a, const Vec2* b) { return a && b ? dist(*a, *b) : 0.0; }
  double length() const { return path_length(s_, pt, closed_); }
  const Disk& disk(int i) const { return (*disks_)[ord[i]]; }

  // One symmetric Gauss-Seidel sweep of exact two-neighbour steps.
  void sweep() {
    const int n = size();
    auto step = [&](int i) {
      const Vec2* b = at(i + 1);
      pt[i] = b ? two_neighbour_step(*at(i - 1), *b, disk(i)) : project_to_disk(*at(i - 1), disk(i));
    };
    for (int i = 0; i < n; ++i) step(i);
    for (int i = n - 1; i >= 0; --i) step(i);
  }

  // Gain of removing position i with the other points fixed.
  double removal_gain(int i) const {
    const Vec2 *a = at(i - 1), *b = at(i + 1);
    return leg(a, &pt[i]) + leg(&pt[i], b) - leg(a, b);
  }

  // Cheapest leg (e, e+1) for the disk of position i, skipping the legs at i; the
  // cost must beat `limit`. Returns the leg index or -2.
  int best_leg(int i, const Disk& d, double limit, Vec2& q) const {
    int best = -2;
    for (int e = -1; e < size(); ++e) {
      if (e == i - 1 || e == i) continue;
      const Vec2 *u = at(e), *v = at(e + 1);
      if (!u || (!v && e + 1 < size())) continue;
      if (insert_cost_floor(*u, v, d) >= limit) continue;
      const Insertion ins = insert_cost(*u, v, d);
      if (ins.cost < limit) {
        limit = ins.cost;
        best = e;
        q = ins.q;
      }
    }
    return best;
  }

  // Moves position i to just after leg start e (e in the old numbering), point q.
  void move(int i, int e, Vec2 q) {
    const int k = ord[i];
    ord.erase(ord.begin() + i);
    pt.erase(pt.begin() + i);
    const int at_pos = e < i ? e + 1 : e;
    ord.insert(ord.begin() + at_pos, k);
    pt.insert(pt.begin() + at_pos, q);
  }

  // Removes position i, returning its disk index.
  int remove(int i) {
    const int k = ord[i];
    ord.erase(ord.begin() + i);
    pt.erase(pt.begin() + i);
    return k;
  }

  // Inserts disk k at its cheapest leg.
  void insert_cheapest(int k) {
    Vec2 q;
    int e = best_leg(size() + 1, (*disks_)[k], std::numeric_limits<double>::infinity(), q);
    if (e < -1) {  // empty tour
      e = -1;
      q = project_to_disk(s_, (*disks_)[k]);
    }
    ord.insert(ord.begin() + e + 1, k);
    pt.insert(pt.begin() + e + 1, q);
  }

  bool relocate_pass(double eps);
  bool two_opt_pass(double eps);

 private:
  Vec2 s_;
  const std::vector<Disk>* disks_;
  bool closed_;
};

// First-improvement relocation of single disks.
bool Tour::relocate_pass(double eps) {
  bool improved = false;
  for (int i = 0; i < size(); ++i) {
    const double gain = removal_gain(i);
    if (gain <= eps) continue;
    Vec2 q;
    const int e = best_leg(i, disk(i), gain - eps, q);
    if (e < -1) continue;
    move(i, e, q);
    improved = true;
  }
  return improved;
}

// First-improvement 2-opt on the fixed points: reverse positions i..j.
bool Tour::two_opt_pass(double eps) {
  bool improved = false;
  const int n = size();
  for (int i = 0; i + 1 < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const Vec2 *p = at(i - 1), *a = at(i), *b = at(j), *q = at(j + 1);
      const double delta = leg(p, b) + leg(a, q) - leg(p, a) - leg(b, q);
      if (delta < -eps) {
        std::reverse(ord.begin() + i, ord.begin() + j + 1);
        std::reverse(pt.begin() + i, pt.begin() + j + 1);
        improved = true;
      }
    }
  return improved;
}

// All three neighbourhoods to a common local optimum (bounded number of rounds).
void local_search(Tour& t) {
  double len = t.length();
  for (int round = 0; round < 200; ++round) {
    const double eps = 1e-10 * std::max(len, 1e-300);
    for (int k = 0; k < 3; ++k) t.sweep();
    const bool moved = t.relocate_pass(eps) | t.two_opt_pass(eps);
    const double now = t.length();
    if (!moved && !(now < len * (1 - 1e-9))) break;
    len = now;
  }
}

// Ruin and recreate: a random disk and its nearest centres removed, then re-inserted.
void kick(Tour& t, const std::vector<Disk>& disks, const IlsOptions& opt, Rng& rng) {
  const int n = t.size();
  const int span = std::max(0, opt.ruin_max - opt.ruin_min);
  const int m = std::min(n - 1, opt.ruin_min + static_cast<int>(rng.below(static_cast<std::uint64_t>(span) + 1)));
  if (m <= 0) return;
  const Vec2 c = disks[t.ord[rng.below(static_cast<std::uint64_t>(n))]].c;
  std::vector<int> out = t.ord;  // the m disks of centre nearest to c
  nearest_first(out, static_cast<std::size_t>(m), [&](int k) { return dist2(disks[k].c, c); });
  out.resize(static_cast<std::size_t>(m));
  for (int k : out) t.remove(static_cast<int>(std::find(t.ord.begin(), t.ord.end(), k) - t.ord.begin()));
  for (int j = m - 1; j > 0; --j) std::swap(out[j], out[rng.below(static_cast<std::uint64_t>(j) + 1)]);
  for (int k : out) t.insert_cheapest(k);
}

// The exact fixed-order optimum of t's order (touching.hpp), in disk indices.
TouchingResult polish(Vec2 s, const std::vector<Disk>& disks, const std::vector<int>& ord, bool closed) {
  TouchingResult r = touch_in_order(s, disks, ord, closed);
  return r;
}

}  // namespace

TouchingResult iterated_local_search(Vec2 s, const std::vector<Disk>& disks, const TouchingResult& start, bool closed,
                                     const IlsOptions& opt, Rng& rng, const std::function<bool()>& stop) {
  if (start.order.size() < 3) return start;
  Tour cur(s, disks, closed);
  cur.ord = start.order;
  cur.pt = start.points;
  local_search(cur);
  Tour best = cur;
  double cur_len = cur.length(), best_len = cur_len;
  for (int it = 0; it < opt.kicks && !stop(); ++it) {
    Tour cand = cur;
    kick(cand, disks, opt, rng);
    local_search(cand);
    const double len = cand.length();
    if (len < best_len * (1 - 1e-12)) {
      best = cand;
      best_len = len;
    }
    if (len < cur_len * (1 + opt.accept_worse)) {
      cur = std::move(cand);
      cur_len = len;
    }
    if (cur_len > best_len * (1 + 4 * opt.accept_worse)) {  // drifted too far: restart from the best
      cur = best;
      cur_len = best_len;
    }
  }
  TouchingResult out = polish(s, disks, best.ord, closed);
  if (!(out.length <= best_len)) {  // the sweeps' points were better: keep them
    out.order = best.ord;
    out.points = best.pt;
    out.length = best_len;
    out.active = best.size();
  }
  return out.length < start.length ? out : start;
}

}  // namespace uavvlc::geom
