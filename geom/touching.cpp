#include "geom/touching.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace uavvlc::geom {
namespace {

// The active polyline's vertices: start, the active touching points, start again if closed.
std::vector<Vec2> active_vertices(Vec2 s, const std::vector<int>& act, const std::vector<Vec2>& pts, bool closed) {
  std::vector<Vec2> v{s};
  for (int k : act) v.push_back(pts[k]);
  if (closed) v.push_back(s);
  return v;
}

// Chambolle-Pock primal-dual iterations for min sum_k |K x|_k over the disks: the dual
// step projects each leg's multiplier on the unit ball, the primal step projects each
// point on its disk. Convergent for this convex problem (no stalls at coincident
// points, unlike coordinate descent), so it gives the descent a near-optimal start.
void primal_dual(Vec2 s, const std::vector<Disk>& disks, const std::vector<int>& act, std::vector<Vec2>& pts,
                 bool closed, int iters, std::vector<Vec2>* dual = nullptr) {
  const int m = static_cast<int>(act.size());
  if (m == 0 || iters <= 0) return;
  const int L = closed ? m + 1 : m;
  double scale = 0;
  for (int j = 0; j < m; ++j) scale += disks[act[j]].r;
  scale = std::max(scale / m, 1e-9);
  const double tau = 0.5 * scale, sigma = 0.49 / scale;  // tau sigma ||K||^2 < 1 (||K|| <= 2)
  std::vector<Vec2> x(m), xbar(m), y(L, Vec2{0, 0});
  for (int j = 0; j < m; ++j) x[j] = xbar[j] = pts[act[j]];
  auto vert = [&](const std::vector<Vec2>& v, int i) { return i < 0 || i >= m ? s : v[i]; };
  for (int it = 0; it < iters; ++it) {
    for (int k = 0; k < L; ++k) {
      Vec2 v = y[k] + sigma * (vert(xbar, k) - vert(xbar, k - 1));
      const double nv = norm(v);
      if (nv > 1.0) v = (1.0 / nv) * v;
      y[k] = v;
    }
    for (int j = 0; j < m; ++j) {
      const Vec2 g = y[j] - (j + 1 < L ? y[j + 1] : Vec2{0, 0});  // (K^T y)_j
      const Vec2 nx = project_to_disk(x[j] - tau * g, disks[act[j]]);
      xbar[j] = 2.0 * nx - x[j];
      x[j] = nx;
    }
  }
  for (int j = 0; j < m; ++j) pts[act[j]] = x[j];
  if (dual) *dual = y;
}

// The best point of D_k and D_l together (the joint move of two coincident consecutive
// touching points) for the neighbours a and b (b unused at an open end), starting from
// `current`. If the best point of one disk lies in the other it is optimal over the lens;
// otherwise both constraints are active at the optimum (a single active one would make it
// that disk's optimum), i.e. it is a lens vertex.
Vec2 best_in_lens(Vec2 a, Vec2 b, bool open_end, const Disk& dk, const Disk& dl, Vec2 current) {
  auto cost = [&](Vec2 p) { return dist(a, p) + (open_end ? 0.0 : dist(p, b)); };
  auto inside = [&](Vec2 p, const Disk& d) { return dist2(p, d.c) <= d.r * d.r * (1 + 1e-12); };
  auto best_in = [&](const Disk& d) { return open_end ? project_to_disk(a, d) : two_neighbour_step(a, b, d); };
  Vec2 best = current;
  double bc = cost(best);
  auto offer = [&](Vec2 p) {
    const double c = cost(p);
    if (c < bc) {
      bc = c;
      best = p;
    }
  };
  const Vec2 qk = best_in(dk), ql = best_in(dl);
  if (inside(qk, dl)) offer(qk);
  if (inside(ql, dk)) offer(ql);
  const double d = dist(dk.c, dl.c);
  if (d > 0 && d < dk.r + dl.r && d > std::abs(dk.r - dl.r)) {  // the two circles cross: the lens vertices
    const double x = (dk.r * dk.r - dl.r * dl.r + d * d) / (2 * d);
    const double h = std::sqrt(std::max(0.0, dk.r * dk.r - x * x));
    const Vec2 e = (1.0 / d) * (dl.c - dk.c), base = dk.c + x * e, perp{-e.y, e.x};
    offer(base + h * perp);
    offer(base - h * perp);
  }
  return best;
}

/// The active touching points as coordinate descent sees them: active point j of the
/// polyline start -> pts[act[0]] -> ... (-> start) between its two neighbours.
class ActiveChain {
 public:
  ActiveChain(Vec2 s, const std::vector<Disk>& disks, const std::vector<int>& act, std::vector<Vec2>& pts,
              bool closed)
      : s_(s), disks_(disks), act_(act), pts_(pts), closed_(closed), m_(static_cast<int>(act.size())) {}

  int size() const { return m_; }

  // The exact best point of disk j for its two neighbours (open path: the last one has one).
  void update(int j) {
    const int k = act_[j];
    pts_[k] = last_of_open_path(j) ? project_to_disk(before(j), disks_[k])
                                   : two_neighbour_step(before(j), after(j), disks_[k]);
  }

  // Points j and j + 1 where they coincide (a stall of single-point steps in a lens) move
  // together to the best point of the lens.
  void joint(int j) {
    const int k = act_[j], l = act_[j + 1];
    if (dist2(pts_[k], pts_[l]) > 1e-18 * (1 + dist2(pts_[k], s_))) return;
    pts_[k] = pts_[l] = best_in_lens(before(j), after(j + 1), last_of_open_path(j + 1), disks_[k], disks_[l], pts_[k]);
  }

  double length() const {
    return chain_length(s_, act_.size(), [&](std::size_t j) { return pts_[act_[j]]; }, closed_);
  }

 private:
  Vec2 before(int j) const { return j > 0 ? pts_[act_[j - 1]] : s_; }
  Vec2 after(int j) const { return j + 1 < m_ ? pts_[act_[j + 1]] : s_; }
  bool last_of_open_path(int j) const { return j == m_ - 1 && !closed_; }

  Vec2 s_;
  const std::vector<Disk>& disks_;
  const std::vector<int>& act_;
  std::vector<Vec2>& pts_;
  bool closed_;
  int m_;
};

// Coordinate descent over the active disks: symmetric Gauss-Seidel sweeps with the joint
// lens move between them, until a sweep gains less than rel_tol of the length.
void descend(Vec2 s, const std::vector<Disk>& disks, const std::vector<int>& act, std::vector<Vec2>& pts,
             bool closed, const TouchingOptions& opt) {
  ActiveChain chain(s, disks, act, pts, closed);
  const int m = chain.size();
  if (m == 0) return;
  double prev_len = chain.length();
  for (int sweep = 0; sweep < opt.max_sweeps; ++sweep) {
    for (int j = 0; j < m; ++j) chain.update(j);
    for (int j = 0; j + 1 < m; ++j) chain.joint(j);
    for (int j = m - 1; j >= 0; --j) chain.update(j);
    const double len = chain.length();
    if (prev_len - len <= opt.rel_tol * std::max(len, 1e-300)) break;
    prev_len = len;
  }
}

}  // namespace

Vec2 two_neighbour_step(Vec2 a, Vec2 b, const Disk& d) {
  const Vec2 q = closest_on_segment(a, b, d.c);
  if (dist2(q, d.c) <= d.r * d.r) return q;  // the segment meets the disk: no detour needed
  // Both a and b are outside: the optimum is the reflection point on the arc between
  // the rays c->a and c->b (Alhazen's condition: the normal bisects the two legs).
  const double ta = std::atan2(a.y - d.c.y, a.x - d.c.x);
  const double tb = std::atan2(b.y - d.c.y, b.x - d.c.x);
  const double delta = std::remainder(tb - ta, 2.0 * M_PI);
  auto point = [&](double t) {
    const double th = ta + t * delta;
    return Vec2{d.c.x + d.r * std::cos(th), d.c.y + d.r * std::sin(th)};
  };
  // Derivative of |a - p| + |b - p| along the arc parameter t in [0, 1].
  auto slope = [&](double t) {
    const double th = ta + t * delta;
    const Vec2 e{std::cos(th), std::sin(th)};
    const Vec2 p{d.c.x + d.r * e.x, d.c.y + d.r * e.y};
    const Vec2 tangent{-e.y * d.r * delta, e.x * d.r * delta};
    const Vec2 pa = p - a, pb = p - b;
    const double na = norm(pa), nb = norm(pb);
    return (na > 0 ? dot(pa, tangent) / na : 0.0) + (nb > 0 ? dot(pb, tangent) / nb : 0.0);
  };
  if (std::abs(delta) < 1e-15) return point(0.0);
  double lo = 0.0, hi = 1.0, glo = slope(lo), ghi = slope(hi);
  if (!(glo < 0.0)) return point(0.0);
  if (!(ghi > 0.0)) return point(1.0);
  // Illinois (regula falsi with halving): superlinear and always bracketed.
  int side = 0;
  double t = 0.5;
  for (int it = 0; it < 60 && hi - lo > 1e-14; ++it) {
    t = (lo * ghi - hi * glo) / (ghi - glo);
    if (!(t > lo && t < hi)) t = 0.5 * (lo + hi);
    const double g = slope(t);
    if (g == 0.0) break;
    if (g < 0) {
      lo = t;
      glo = g;
      if (side == -1) ghi *= 0.5;
      side = -1;
    } else {
      hi = t;
      ghi = g;
      if (side == 1) glo *= 0.5;
      side = 1;
    }
  }
  return point(t);
}

namespace {

// The dual function L(u) for leg multipliers u (|u_k| <= 1; one per leg).
double dual_value(Vec2 start, const std::vector<Disk>& disks, const std::vector<Vec2>& u, bool closed) {
  const std::size_t n = disks.size(), legs = u.size();
  if (n == 0) return 0.0;
  double val = -dot(u[0], start);
  for (std::size_t j = 1; j <= n; ++j) {
    const Vec2 g = u[j - 1] - (j < legs ? u[j] : Vec2{0, 0});
    val += dot(g, disks[j - 1].c) - disks[j - 1].r * norm(g);
  }
  if (closed) val += dot(u[n], start);
  return val;
}

}  // namespace

double primal_dual_bound(Vec2 start, const std::vector<Disk>& disks, bool closed, int iters) {
  if (disks.empty()) return 0.0;
  std::vector<int> act(disks.size());
  std::vector<Vec2> pts(disks.size()), y;
  for (std::size_t k = 0; k < disks.size(); ++k) {
    act[k] = static_cast<int>(k);
    pts[k] = disks[k].c;
  }
  primal_dual(start, disks, act, pts, closed, iters, &y);
  for (auto& v : y) {  // rounding: keep every multiplier in the unit ball
    const double nv = norm(v);
    if (nv > 1.0) v = (1.0 / nv) * v;
  }
  return dual_value(start, disks, y, closed);
}

double order_dual_bound(Vec2 start, const std::vector<Disk>& disks, const std::vector<Vec2>& points, bool closed) {
  // sum_k |x_{k+1} - x_k| >= sum_k u_k . (x_{k+1} - x_k) for |u_k| <= 1; minimising the
  // right side over x_j in disk j gives g_j . c_j - r_j |g_j| with g_j = u_{j-1} - u_j.
  const std::size_t n = disks.size();
  if (n == 0) return 0.0;
  std::vector<Vec2> x{start};
  x.insert(x.end(), points.begin(), points.end());
  if (closed) x.push_back(start);
  const std::size_t legs = x.size() - 1;
  std::vector<Vec2> u(legs);
  Vec2 last{0, 0};
  for (std::size_t k = 0; k < legs; ++k) {
    const Vec2 v = x[k + 1] - x[k];
    const double L = norm(v);
    u[k] = L > 1e-12 ? (1.0 / L) * v : last;  // a zero leg: carry the direction through
    last = u[k];
  }
  return dual_value(start, disks, u, closed);
}

namespace {

// Places every passive disk on the active polyline (its nearest segment) and writes the
// whole path, in visiting order, to `out`. Passive disks the polyline does not cross
// go to `missed` (the caller reinstates them) and the result is false.
bool materialise(Vec2 s, const std::vector<Disk>& disks, const std::vector<int>& act, const std::vector<char>& passive,
                 std::vector<Vec2>& pts, bool closed, TouchingResult& out, std::vector<int>& missed) {
  const auto v = active_vertices(s, act, pts, closed);
  struct Slot {
    int seg;
    double t;
    int disk;
    Vec2 p;
  };
  std::vector<Slot> slots;
  for (std::size_t j = 0; j < act.size(); ++j) slots.push_back({static_cast<int>(j), 1.0, act[j], pts[act[j]]});
  for (int k = 0; k < static_cast<int>(disks.size()); ++k) {
    if (!passive[k]) continue;
    const PolylinePoint at = closest_on_polyline(v, disks[k].c);
    if (at.distance2 <= disks[k].r * disks[k].r) {
      slots.push_back({at.segment, at.t, k, at.point});  // on that segment, before its active end point
      pts[k] = at.point;
    } else {
      missed.push_back(k);
    }
  }
  if (!missed.empty()) return false;
  std::stable_sort(slots.begin(), slots.end(),
                   [](const Slot& a, const Slot& b) { return a.seg < b.seg || (a.seg == b.seg && a.t < b.t); });
  out.order.clear();
  out.points.clear();
  for (const auto& sl : slots) {
    out.order.push_back(sl.disk);
    out.points.push_back(sl.p);
  }
  out.length = path_length(s, out.points, closed);
  out.active = static_cast<int>(act.size());
  return true;
}

// Marks passive the active disks that the path crosses anyway with their point strictly
// inside (greedy, in order; a tight point binds). Returns whether any was dropped.
bool drop_crossed(Vec2 s, const std::vector<Disk>& disks, const std::vector<int>& act, const std::vector<Vec2>& pts,
                  bool closed, std::vector<char>& passive) {
  bool dropped = false;
  std::vector<int> keep;
  for (std::size_t j = 0; j < act.size(); ++j) {
    const int k = act[j];
    const Disk& d = disks[k];
    const Vec2 a = keep.empty() ? s : pts[keep.back()];
    const bool last = j + 1 == act.size();
    bool crossed;
    if (last && !closed) {
      crossed = dist2(a, d.c) <= d.r * d.r;
    } else {
      const Vec2 b = last ? s : pts[act[j + 1]];
      crossed = dist2(closest_on_segment(a, b, d.c), d.c) <= d.r * d.r;
    }
    if (crossed && dist2(pts[k], d.c) < d.r * d.r * (1 - 1e-9)) {
      passive[k] = 1;
      dropped = true;
    } else {
      keep.push_back(k);
    }
  }
  return dropped;
}

}  // namespace

TouchingResult optimise_touching(Vec2 s, const std::vector<Disk>& disks, bool closed, const TouchingOptions& opt) {
  const int n = static_cast<int>(disks.size());
  TouchingResult best;
  best.length = n == 0 ? 0.0 : std::numeric_limits<double>::infinity();
  if (n == 0) return best;
  std::vector<Vec2> pts(n);
  for (int k = 0; k < n; ++k) pts[k] = disks[k].c;
  std::vector<char> passive(n, 0);
  for (int round = 0; round <= opt.max_drop_rounds; ++round) {
    std::vector<int> act;
    for (int k = 0; k < n; ++k)
      if (!passive[k]) act.push_back(k);
    if (round == 0) primal_dual(s, disks, act, pts, closed, opt.primal_dual_iters);
    descend(s, disks, act, pts, closed, opt);
    TouchingResult cand;
    std::vector<int> missed;
    if (!materialise(s, disks, act, passive, pts, closed, cand, missed)) {
      for (int k : missed) {
        passive[k] = 0;  // reinstate, restarting from its centre
        pts[k] = disks[k].c;
      }
      continue;
    }
    if (cand.length < best.length) best = cand;
    if (!drop_crossed(s, disks, act, pts, closed, passive)) break;
  }
  if (!std::isfinite(best.length)) {  // never happens in practice: all disks active is always feasible
    std::fill(passive.begin(), passive.end(), 0);
    std::vector<int> act(n);
    std::iota(act.begin(), act.end(), 0);
    descend(s, disks, act, pts, closed, opt);
    std::vector<int> missed;
    materialise(s, disks, act, passive, pts, closed, best, missed);
  }
  return best;
}

TouchingResult touch_in_order(Vec2 start, const std::vector<Disk>& disks, const std::vector<int>& order, bool closed,
                              const TouchingOptions& opt) {
  std::vector<Disk> d;
  d.reserve(order.size());
  for (int k : order) d.push_back(disks[k]);
  TouchingResult t = optimise_touching(start, d, closed, opt);
  for (auto& o : t.order) o = order[o];
  return t;
}

}  // namespace uavvlc::geom
