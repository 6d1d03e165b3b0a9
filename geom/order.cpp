#include "geom/order.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace uavvlc::geom {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The Held-Karp table: dp[S * n + j] = shortest path from the start through set S ending at j (j in S).
std::vector<double> held_karp_table(const std::vector<double>& from_start, const std::vector<double>& cost, int n) {
  const std::uint32_t full = (1u << n) - 1;
  std::vector<double> dp(static_cast<std::size_t>(full + 1) * n, kInf);
  for (int j = 0; j < n; ++j) dp[(static_cast<std::size_t>(1u << j)) * n + j] = from_start[j];
  for (std::uint32_t S = 1; S <= full; ++S) {
    const double* row = &dp[static_cast<std::size_t>(S) * n];
    for (int j = 0; j < n; ++j) {
      if (!(S >> j & 1u)) continue;
      const double base = row[j];
      if (base == kInf) continue;
      const double* cj = &cost[static_cast<std::size_t>(j) * n];
      std::uint32_t rest = full & ~S;
      while (rest) {
        const int k = __builtin_ctz(rest);
        rest &= rest - 1;
        double& t = dp[static_cast<std::size_t>(S | (1u << k)) * n + k];
        const double v = base + cj[k];
        if (v < t) t = v;
      }
    }
  }
  return dp;
}

// The order of the table's shortest path over all n nodes ending at `last`, traced back.
std::vector<int> held_karp_trace(const std::vector<double>& dp, const std::vector<double>& cost, int n, int last) {
  std::vector<int> order(n, -1);
  std::uint32_t S = (1u << n) - 1;
  int j = last;
  for (int pos = n - 1; pos >= 0; --pos) {
    order[pos] = j;
    const std::uint32_t P = S & ~(1u << j);
    if (!P) break;
    const double target = dp[static_cast<std::size_t>(S) * n + j];
    int prev = -1;
    double bestd = kInf;
    for (int i = 0; i < n; ++i) {
      if (!(P >> i & 1u)) continue;
      const double d = std::abs(dp[static_cast<std::size_t>(P) * n + i] + cost[static_cast<std::size_t>(i) * n + j] - target);
      if (d < bestd) {
        bestd = d;
        prev = i;
      }
    }
    S = P;
    j = prev;
  }
  return order;
}

}  // namespace

double held_karp(const std::vector<double>& from_start, const std::vector<double>& cost,
                 const std::vector<double>& to_start, std::vector<int>* order) {
  const int n = static_cast<int>(from_start.size());
  if (n == 0) {
    if (order) order->clear();
    return 0.0;
  }
  if (n > kHeldKarpMax) throw std::invalid_argument("held_karp: too many nodes");
  const bool closed = !to_start.empty();
  const std::size_t full = (1u << n) - 1;
  const std::vector<double> dp = held_karp_table(from_start, cost, n);
  double best = kInf;
  int last = 0;
  for (int j = 0; j < n; ++j) {
    const double v = dp[full * n + j] + (closed ? to_start[j] : 0.0);
    if (v < best) {
      best = v;
      last = j;
    }
  }
  if (order) *order = held_karp_trace(dp, cost, n, last);
  return best;
}

std::vector<int> held_karp_order(Vec2 start, const std::vector<Vec2>& pts, bool closed) {
  const int n = static_cast<int>(pts.size());
  std::vector<double> fs(n), ts, c(static_cast<std::size_t>(n) * n);
  for (int i = 0; i < n; ++i) {
    fs[i] = dist(start, pts[i]);
    for (int j = 0; j < n; ++j) c[static_cast<std::size_t>(i) * n + j] = dist(pts[i], pts[j]);
  }
  if (closed) ts = fs;
  std::vector<int> order;
  held_karp(fs, c, ts, &order);
  return order;
}

double order_length(Vec2 start, const std::vector<Vec2>& pts, const std::vector<int>& order, bool closed) {
  return chain_length(start, order.size(), [&](std::size_t k) { return pts[order[k]]; }, closed);
}

int nearest_open(Vec2 p, const std::vector<Vec2>& pts, const std::vector<char>& open) {
  return nearest_step(static_cast<int>(pts.size()), [&](int j) { return dist2(p, pts[j]); }, open);
}

std::vector<int> nearest_neighbour_order(Vec2 from, const std::vector<Vec2>& pts, std::vector<char> open) {
  auto cost = [&](int cur, int j) { return dist2(cur < 0 ? from : pts[cur], pts[j]); };
  return nearest_neighbour_chain(static_cast<int>(pts.size()), -1, cost, std::move(open));
}

namespace {

constexpr double kEps = 1e-10;

// Positions along an order of pts: -1 is the start; n is the start (closed) or nothing (open).
struct OrderGeometry {
  const Vec2& start;
  const std::vector<Vec2>& pts;
  bool closed;

  const Vec2* at(const std::vector<int>& o, int pos) const {
    if (pos < 0) return &start;
    if (pos >= static_cast<int>(o.size())) return closed ? &start : nullptr;
    return &pts[o[pos]];
  }
  static double d(const Vec2* a, const Vec2* b) { return a && b ? dist(*a, *b) : 0.0; }
};

// One 2-opt sweep: every reversal of positions i..j that shortens the order, applied at once.
bool two_opt_sweep(const OrderGeometry& g, std::vector<int>& order, const std::function<bool()>& stopped) {
  const int n = static_cast<int>(order.size());
  bool improved = false;
  for (int i = 0; i < n - 1 && !stopped(); ++i)
    for (int j = i + 1; j < n; ++j) {
      const Vec2 *p = g.at(order, i - 1), *a = g.at(order, i), *b = g.at(order, j), *q = g.at(order, j + 1);
      const double delta = g.d(p, b) + g.d(a, q) - g.d(p, a) - g.d(b, q);
      if (delta < -kEps) {
        std::reverse(order.begin() + i, order.begin() + j + 1);
        improved = true;
      }
    }
  return improved;
}

// The Or-opt move of positions i..i+L-1: to the gap (and direction) that shortens the order
// most, if any does. Returns whether it moved.
bool or_opt_move(const OrderGeometry& g, std::vector<int>& order, int i, int L) {
  const int n = static_cast<int>(order.size());
  const Vec2 *p = g.at(order, i - 1), *a = g.at(order, i), *b = g.at(order, i + L - 1), *q = g.at(order, i + L);
  const double gain = g.d(p, a) + g.d(b, q) - g.d(p, q);
  if (gain <= kEps) return false;
  std::vector<int> seg(order.begin() + i, order.begin() + i + L), rest;
  rest.reserve(n - L);
  rest.insert(rest.end(), order.begin(), order.begin() + i);
  rest.insert(rest.end(), order.begin() + i + L, order.end());
  double best = gain - kEps;
  int best_gap = -1;
  bool best_rev = false;
  for (int gap = 0; gap <= static_cast<int>(rest.size()); ++gap) {
    if (gap == i) continue;  // its own place
    const Vec2 *u = g.at(rest, gap - 1), *v = g.at(rest, gap);
    for (int rev = 0; rev < 2; ++rev) {
      const Vec2 *x = rev ? b : a, *y = rev ? a : b;
      const double c = g.d(u, x) + g.d(y, v) - g.d(u, v);
      if (c < best) {
        best = c;
        best_gap = gap;
        best_rev = rev;
      }
    }
  }
  if (best_gap < 0) return false;
  if (best_rev) std::reverse(seg.begin(), seg.end());
  rest.insert(rest.begin() + best_gap, seg.begin(), seg.end());
  order = std::move(rest);
  return true;
}

}  // namespace

bool improve_order(Vec2 start, const std::vector<Vec2>& pts, std::vector<int>& order, bool closed,
                   const std::function<bool()>& stop) {
  const int n = static_cast<int>(order.size());
  if (n < 2) return false;
  const OrderGeometry g{start, pts, closed};
  const std::function<bool()> stopped = [&] { return stop && stop(); };
  bool changed = false;
  for (int pass = 0; pass < 1000 && !stopped(); ++pass) {
    bool improved = two_opt_sweep(g, order, stopped);
    // Or-opt: move positions i..i+L-1 elsewhere, possibly reversed.
    for (int L = 1; L <= 3 && L < n; ++L)
      for (int i = 0; i + L <= n && !stopped(); ++i) improved = or_opt_move(g, order, i, L) || improved;
    if (!improved) break;
    changed = true;
  }
  return changed;
}

}  // namespace uavvlc::geom
