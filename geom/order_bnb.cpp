#include "geom/order_bnb.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>

#include "geom/exact.hpp"

namespace uavvlc::geom {
namespace {

struct Node {
  double lb;
  std::vector<int> seq;
  int next;  // the disk to branch on (farthest from the node's path)
  bool operator<(const Node& o) const { return lb > o.lb; }  // min-heap on the bound
};

// The disk outside `in` farthest beyond the polyline (excess distance - r), or -1 if
// the polyline meets every disk.
int farthest_unmet(Vec2 s, const std::vector<Disk>& disks, const std::vector<char>& in, const TouchingResult& t,
                   bool closed) {
  std::vector<Vec2> v{s};
  v.insert(v.end(), t.points.begin(), t.points.end());
  if (closed) v.push_back(s);
  int best = -1;
  double worst = 0.0;
  for (int k = 0; k < static_cast<int>(disks.size()); ++k) {
    if (in[k]) continue;
    const double d = v.size() == 1 ? dist(s, disks[k].c) : dist(closest_on_polyline(v, disks[k].c).point, disks[k].c);
    if (d - disks[k].r > worst) {
      worst = d - disks[k].r;
      best = k;
    }
  }
  return best;
}

// Certified bound and primal path of the sequence's fixed-order problem.
double evaluate(Vec2 s, const std::vector<Disk>& disks, const std::vector<int>& seq, bool closed, TouchingResult& t) {
  if (seq.empty()) {
    t = TouchingResult{};
    return 0.0;
  }
  std::vector<Disk> d;
  d.reserve(seq.size());
  for (int k : seq) d.push_back(disks[k]);
  TouchingOptions to;
  to.rel_tol = 1e-9;
  return fixed_order_lower_bound(s, d, closed, to, &t);
}

}  // namespace

OrderBnbResult order_bnb(Vec2 s, const std::vector<Disk>& disks, bool closed, const OrderBnbOptions& opt) {
  OrderBnbResult res;
  const double inf = std::numeric_limits<double>::infinity();
  res.upper = opt.upper > 0 ? opt.upper : inf;
  const auto t0 = std::chrono::steady_clock::now();
  auto out_of_time = [&] {
    return opt.time_budget_s > 0 &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > opt.time_budget_s;
  };
  std::priority_queue<Node> open;
  double closed_min = inf;  // min bound over leaves
  // Evaluates a sequence: a leaf updates UB and closed_min, an inner node is queued.
  auto offer = [&](std::vector<int> seq, double parent_lb) {
    TouchingResult t;
    const double lb = std::max(parent_lb, evaluate(s, disks, seq, closed, t));
    ++res.nodes;
    std::vector<char> in(disks.size(), 0);
    for (int k : seq) in[k] = 1;
    const int k = farthest_unmet(s, disks, in, t, closed);
    if (k < 0) {
      if (t.length < res.upper) {
        res.upper = t.length;
        res.best = t;
        for (auto& o : res.best.order) o = seq[o];
      }
      closed_min = std::min(closed_min, lb);
    } else if (lb < res.upper) {
      open.push({lb, std::move(seq), k});
    }  // else pruned: certified by UB (see the header)
  };
  offer({}, 0.0);
  while (!open.empty()) {
    if (open.top().lb >= std::min(res.upper, closed_min)) break;  // nothing open can go lower
    if (res.nodes >= opt.node_budget || out_of_time() || (opt.stop && opt.stop())) break;
    const Node node = open.top();
    open.pop();
    for (std::size_t pos = 0; pos <= node.seq.size(); ++pos) {
      std::vector<int> child = node.seq;
      child.insert(child.begin() + static_cast<std::ptrdiff_t>(pos), node.next);
      offer(std::move(child), node.lb);
    }
  }
  const double open_min = open.empty() ? inf : open.top().lb;
  res.complete = open.empty() || open_min >= std::min(res.upper, closed_min);
  res.lower = std::min({res.upper, closed_min, open_min});
  if (!std::isfinite(res.lower)) res.lower = 0.0;
  return res;
}

std::vector<int> order_along(Vec2 s, const std::vector<Disk>& disks, const TouchingResult& tour, bool closed) {
  std::vector<Vec2> v{s};
  v.insert(v.end(), tour.points.begin(), tour.points.end());
  if (closed) v.push_back(s);
  std::vector<std::pair<double, int>> key;  // (polyline parameter: segment + t, disk)
  std::vector<char> in(disks.size(), 0);
  for (std::size_t j = 0; j < tour.order.size(); ++j) {
    key.push_back({static_cast<double>(j + 1), tour.order[j]});  // vertex j + 1 of the polyline
    in[tour.order[j]] = 1;
  }
  for (int k = 0; k < static_cast<int>(disks.size()); ++k) {
    if (in[k]) continue;
    const PolylinePoint at = closest_on_polyline(v, disks[k].c);
    const double where = at.segment < 0 ? 0.0 : at.segment + std::min(at.t, 1.0 - 1e-9);  // before the segment's end vertex
    key.push_back({where, k});
  }
  std::stable_sort(key.begin(), key.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<int> order;
  for (const auto& kv : key) order.push_back(kv.second);
  return order;
}

}  // namespace uavvlc::geom
