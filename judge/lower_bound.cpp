#include "judge/lower_bound.hpp"

#include <algorithm>
#include <cmath>

#include "util/rng.hpp"
#include "geom/exact.hpp"
#include "geom/ils.hpp"
#include "geom/order_bnb.hpp"
#include "geom/order.hpp"

namespace uavvlc::judge {
using namespace geom;
namespace {

double pos(double x) { return x > 0 ? x : 0.0; }

// Farthest-point subset: starts from the disk `first`, then repeatedly adds the disk
// whose centre is farthest from the start and every chosen centre.
std::vector<int> spread_subset(Vec2 s, const std::vector<Disk>& d, int first, int size) {
  const int n = static_cast<int>(d.size());
  std::vector<int> pick{first};
  std::vector<double> gap(n);
  for (int i = 0; i < n; ++i) gap[i] = std::min(dist(s, d[i].c), dist(d[first].c, d[i].c));
  gap[first] = -1;
  while (static_cast<int>(pick.size()) < std::min(size, n)) {
    const int k = static_cast<int>(std::max_element(gap.begin(), gap.end()) - gap.begin());
    pick.push_back(k);
    for (int i = 0; i < n; ++i)
      if (gap[i] >= 0) gap[i] = std::min(gap[i], dist(d[k].c, d[i].c));
    gap[k] = -1;
  }
  return pick;
}

double reduced_held_karp(Vec2 s, const std::vector<Disk>& d, const std::vector<int>& sub, bool closed) {
  const int m = static_cast<int>(sub.size());
  std::vector<double> fs(m), ts, c(static_cast<std::size_t>(m) * m);
  for (int i = 0; i < m; ++i) {
    const Disk& a = d[sub[i]];
    fs[i] = pos(dist(s, a.c) - a.r);
    for (int j = 0; j < m; ++j) {
      const Disk& b = d[sub[j]];
      c[static_cast<std::size_t>(i) * m + j] = i == j ? 0.0 : pos(dist(a.c, b.c) - a.r - b.r);
    }
  }
  if (closed) ts = fs;
  return held_karp(fs, c, ts, nullptr);
}

// A good feasible tour of the disks (for pruning only): centres' order, touching
// points, a short iterated local search. Deterministic.
double heuristic_upper(Vec2 s, const std::vector<Disk>& d, bool closed) {
  const int n = static_cast<int>(d.size());
  std::vector<Vec2> c(n);
  for (int i = 0; i < n; ++i) c[i] = d[i].c;
  std::vector<int> order = n <= 12 ? held_karp_order(s, c, closed) : nearest_neighbour_order(s, c);
  improve_order(s, c, order, closed);
  const TouchingResult t = touch_in_order(s, d, order, closed);
  IlsOptions io;
  io.kicks = 100;
  Rng rng(1);
  return iterated_local_search(s, d, t, closed, io, rng, [] { return false; }).length;
}

void add_order_bnb(Vec2 s, const std::vector<Disk>& d, bool closed, const LowerBoundOptions& opt, LowerBound& lb) {
  if (opt.bnb_nodes <= 0) return;
  lb.upper = heuristic_upper(s, d, closed);
  OrderBnbOptions bo;
  bo.node_budget = opt.bnb_nodes;
  bo.time_budget_s = opt.bnb_time_s;
  bo.upper = lb.upper;
  const OrderBnbResult r = order_bnb(s, d, closed, bo);
  lb.order_bnb = r.lower;
  lb.bnb_complete = r.complete;
  lb.bnb_nodes = r.nodes;
}

}  // namespace

LowerBound cetsp_lower_bound(Vec2 s, const std::vector<Disk>& all, bool closed, const LowerBoundOptions& opt) {
  std::vector<Disk> d;
  for (const auto& k : all)
    if (dist2(s, k.c) > k.r * k.r) d.push_back(k);
  LowerBound lb;
  lb.disks = static_cast<int>(d.size());
  const int n = lb.disks;
  if (n == 0) return lb;
  for (const auto& k : d) lb.farthest = std::max(lb.farthest, (closed ? 2.0 : 1.0) * pos(dist(s, k.c) - k.r));

  // Disks by decreasing distance from the start: subsets begin at the farthest ones.
  std::vector<int> by_far(n);
  for (int i = 0; i < n; ++i) by_far[i] = i;
  std::sort(by_far.begin(), by_far.end(), [&](int a, int b) {
    const double da = dist2(s, d[a].c), db = dist2(s, d[b].c);
    return da > db || (da == db && a < b);
  });
  const int hk_m = std::clamp(opt.hk_subset_max, 1, kHeldKarpMax);
  const int hk_tries = n <= hk_m ? 1 : std::max(1, opt.hk_subsets);
  for (int t = 0; t < hk_tries && t < n; ++t)
    lb.reduced_hk = std::max(lb.reduced_hk, reduced_held_karp(s, d, spread_subset(s, d, by_far[t], hk_m), closed));

  if (opt.exact_subset > 0) {
    const int ex_m = std::min(opt.exact_subset, n);
    const int ex_tries = n <= ex_m ? 1 : std::max(1, opt.exact_subsets);
    ExactOptions eo;
    eo.node_budget = opt.exact_node_budget;
    eo.touching.rel_tol = 1e-9;
    for (int t = 0; t < ex_tries && t < n; ++t) {
      std::vector<Disk> sub;
      for (int i : spread_subset(s, d, by_far[t], ex_m)) sub.push_back(d[i]);
      lb.exact_subset = std::max(lb.exact_subset, exact_cetsp(s, sub, closed, eo).lower);
    }
  }
  add_order_bnb(s, d, closed, opt, lb);
  const double best = std::max({lb.farthest, lb.reduced_hk, lb.exact_subset, lb.order_bnb});
  lb.value = std::max(0.0, best * (1.0 - 1e-9) - 1e-9);
  return lb;
}

LowerBound cetsp_lower_bound(const Scenario& sc, const LowerBoundOptions& opt) {
  return cetsp_lower_bound(sc.start, sc.service_disks(), sc.closed_tour, opt);
}

nlohmann::json to_json(const LowerBound& lb) {
  return {{"value_m", lb.value},
          {"farthest_disk_m", lb.farthest},
          {"reduced_held_karp_m", lb.reduced_hk},
          {"exact_subset_m", lb.exact_subset},
          {"order_bnb_m", lb.order_bnb},
          {"order_bnb_complete", lb.bnb_complete},
          {"order_bnb_nodes", lb.bnb_nodes},
          {"upper_m", lb.upper},
          {"disks", lb.disks}};
}

}  // namespace uavvlc::judge
