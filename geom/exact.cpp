#include "geom/exact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom/order.hpp"

namespace uavvlc::geom {

double fixed_order_lower_bound(Vec2 s, const std::vector<Disk>& disks, bool closed, const TouchingOptions& opt,
                               TouchingResult* primal) {
  const TouchingResult t = optimise_touching(s, disks, closed, opt);
  double lb = -std::numeric_limits<double>::infinity();
  bool same_order = true;
  for (std::size_t k = 0; k < t.order.size(); ++k) same_order = same_order && t.order[k] == static_cast<int>(k);
  if (same_order) lb = order_dual_bound(s, disks, t.points, closed);
  if (!same_order || lb < t.length * (1 - 1e-6)) {
    // The dropped disks were crossed out of order (or the certificate is loose): certify
    // the given order from a pure fixed-order descent (no drops).
    TouchingOptions pure = opt;
    pure.max_drop_rounds = 0;
    const TouchingResult q = optimise_touching(s, disks, closed, pure);
    std::vector<Vec2> pts(disks.size());
    for (std::size_t k = 0; k < q.order.size(); ++k) pts[q.order[k]] = q.points[k];
    lb = std::max(lb, order_dual_bound(s, disks, pts, closed));
  }
  if (lb < t.length * (1 - 1e-6)) lb = std::max(lb, primal_dual_bound(s, disks, closed, opt.primal_dual_iters * 5));
  if (primal) *primal = t;
  return std::max(0.0, lb);
}

ExactResult exact_cetsp(Vec2 s, const std::vector<Disk>& disks, bool closed, const ExactOptions& opt) {
  const int n = static_cast<int>(disks.size());
  ExactResult res;
  res.upper = std::numeric_limits<double>::infinity();
  if (n == 0) {
    res.upper = res.lower = 0;
    res.complete = true;
    return res;
  }
  std::vector<int> prefix;
  std::vector<char> used(n, 0);
  bool budget_hit = false;
  // Returns the certified minimum over the subtree below `prefix` (whose own bound is lb).
  auto dfs = [&](auto&& self, double lb) -> double {
    double sub_min = std::numeric_limits<double>::infinity();
    // Children, nearest centre to the last disk first (good leaves early).
    const Vec2 from = prefix.empty() ? s : disks[prefix.back()].c;
    std::vector<int> kids;
    for (int k = 0; k < n; ++k)
      if (!used[k]) kids.push_back(k);
    nearest_first(kids, kids.size(), [&](int k) { return dist2(from, disks[k].c); });
    for (int k : kids) {
      if (res.nodes >= opt.node_budget || (opt.stop && opt.stop())) {
        budget_hit = true;
        sub_min = std::min(sub_min, lb);  // unexplored: the parent's bound holds
        break;
      }
      ++res.nodes;
      prefix.push_back(k);
      used[k] = 1;
      std::vector<Disk> d;
      for (int i : prefix) d.push_back(disks[i]);
      const bool leaf = static_cast<int>(prefix.size()) == n;
      TouchingResult t;
      const double child_lb = std::max(lb, fixed_order_lower_bound(s, d, leaf && closed, opt.touching, &t));
      if (leaf) {
        if (t.length < res.upper) {
          res.upper = t.length;
          res.best = t;
          for (auto& o : res.best.order) o = prefix[o];
        }
        sub_min = std::min(sub_min, child_lb);
      } else if (child_lb >= res.upper) {
        sub_min = std::min(sub_min, child_lb);  // pruned
      } else {
        sub_min = std::min(sub_min, self(self, child_lb));
      }
      prefix.pop_back();
      used[k] = 0;
    }
    return sub_min;
  };
  res.lower = std::max(0.0, dfs(dfs, 0.0));
  res.lower = std::min(res.lower, res.upper);
  res.complete = !budget_hit;
  return res;
}

}  // namespace uavvlc::geom
