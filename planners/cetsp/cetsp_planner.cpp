// cetsp: a near-optimal reference planner for the fixed-altitude problem, which is
// the Close-Enough TSP (TSP with neighbourhoods): visit the service disk B(w_i, r)
// of every GU from the start, open path (the mission ends where the last GU is
// served) or closed tour (Scenario::closed_tour).
//
// Pipeline, from several starting orders:
//  1. a visiting order on the GU positions: exact Held-Karp when I <= held_karp_max,
//     nearest neighbour + 2-opt/Or-opt, and random orders + 2-opt/Or-opt;
//  2. touching points optimised for that order (touching.hpp: exact two-neighbour
//     steps; disks the path crosses anyway are dropped and re-checked);
//  3. the order re-optimised (2-opt/Or-opt) on the touching points, then step 2
//     again, until the length stops improving.
// The best path over the starts is returned. Every touching point lies in the disk
// shrunk by the relative `margin`, so each disk strictly contains a waypoint of the
// path, and the replay puts a slot end on every waypoint: every GU is served.
// Waypoints are clamped to the area [0, D]^2: projecting onto a convex set never
// lengthens a path and keeps each point in its disk (the GU itself is in the area).
#include <algorithm>
#include <functional>
#include <cmath>
#include <numeric>

#include "util/rng.hpp"
#include "geom/exact.hpp"
#include "geom/ils.hpp"
#include "geom/order_bnb.hpp"
#include "geom/order.hpp"
#include "geom/touching.hpp"
#include "planners/planner.hpp"
#include "planners/allocators.hpp"

namespace uavvlc {
namespace {

using geom::Disk;
using geom::TouchingResult;

// Every parameter of cetsp; CetspPlanner's constructor binds each to its name.
struct CetspOptions {
  double margin = 1e-6;
  int starts = 8, held_karp_max = 12, max_rounds = 20, exact_max = 8, exact_node_budget = 40000, reinsert_max = 14,
      bnb_max = 40, bnb_nodes = 3000;
  int budget = geom::IlsOptions{}.kicks;  // the search's own default number of kicks (300)
};

/// cetsp: multi-start order and touching-point search for the Close-Enough TSP (see above).
class CetspPlanner final : public Planner {
 public:
  CetspPlanner() {
    declare_param("margin", o_.margin, {0.0, 0.1},
                  "relative shrink of each service disk for the aim points (rounding slack)");
    declare_param("starts", o_.starts, {1, 1000}, "starting orders (Held-Karp or nearest neighbour, then random)");
    declare_param("held_karp_max", o_.held_karp_max, {0, 16},
                  "exact Held-Karp order on GU positions up to this many GUs");
    declare_param("max_rounds", o_.max_rounds, {1, 1000}, "order / touching-point alternations per start");
    declare_param("exact_max", o_.exact_max, {0, 12},
                  "up to this many disks: branch and bound over all orders instead");
    declare_param("exact_node_budget", o_.exact_node_budget, {1, 100000000},
                  "prefix evaluations of that branch and bound");
    declare_param("reinsert_max", o_.reinsert_max, {0, 100},
                  "up to this many disks: finish with moves of one disk scored by re-optimised touching points");
    declare_param("bnb_max", o_.bnb_max, {0, 1000},
                  "up to this many disks: the order branch and bound (order_bnb.hpp) too");
    declare_param("bnb_nodes", o_.bnb_nodes, {1, 100000000}, "fixed-order evaluations of that branch and bound");
    declare_param("budget", o_.budget, {0, 10000000},
                  "iterated local search kicks after the starts (bench_all --instance raises the default to 2000)");
  }

  PlanOutput solve(const Scenario& sc, std::uint64_t seed, const TerminationCondition& stop) override {
    PlanOutput out;
    if (!(sc.service_radius_m > 0.0)) {
      out.info["reason"] = "empty service region";
      return out;
    }
    const std::vector<Disk> disks = disks_to_visit(sc, o_.margin);
    const int n = static_cast<int>(disks.size());
    out.info["disks_to_visit"] = n;
    if (n == 0) {
      out.path = {sc.start};
      out.status = status_from_replay(sc, out.path, false);
      return out;
    }
    Rng rng(seed);
    Search srch = multi_start(sc.start, disks, sc.closed_tour, rng, stop);
    if (n <= o_.exact_max) exact_search(sc.start, disks, sc.closed_tour, stop, srch, out);
    if (n <= o_.bnb_max) order_search(sc.start, disks, sc.closed_tour, stop, srch, out);
    geom::IlsOptions io;
    io.kicks = o_.budget;
    const double before = srch.best.length;
    srch.best = geom::iterated_local_search(sc.start, disks, srch.best, sc.closed_tour, io, rng, stop);
    out.info["ils_gain_m"] = before - srch.best.length;

    Path path{sc.start};
    for (const Vec2& p : srch.best.points)
      path.push_back({std::clamp(p.x, 0.0, sc.area_m), std::clamp(p.y, 0.0, sc.area_m)});
    if (sc.closed_tour) path.push_back(sc.start);
    const int repairs = repair(sc, path);
    out.path = std::move(path);
    out.status = status_from_replay(sc, out.path, stop());
    out.info["touching_length_m"] = srch.best.length;
    out.info["active_disks"] = srch.best.active;
    out.info["starts_run"] = srch.starts_run;
    out.info["best_start"] = srch.best_start;
    out.info["held_karp"] = n <= o_.held_karp_max;
    out.info["repairs"] = repairs;
    out.info["reinsertions"] = srch.reinsertions;
    return out;
  }

 private:
  CetspOptions o_;

  // The best tour of the search so far and how it was found.
  struct Search {
    TouchingResult best;
    int best_start = -1, starts_run = 0, reinsertions = 0;
  };

  // The service disks (shrunk by the relative margin) of the GUs the start does not
  // already serve (slot 0, the mission's own test): those need no visit.
  static std::vector<Disk> disks_to_visit(const Scenario& sc, double margin) {
    const double r = sc.service_radius_m;
    std::vector<int> far;
    for (int i = 0; i < sc.gu_count(); ++i)
      if (dist2(sc.gus[i], sc.start) > r * r) far.push_back(i);
    return sc.service_disks(far, 1.0 - margin);
  }

  // Starting order `st`: Held-Karp on the centres (small sets), nearest neighbour,
  // then random orders, each improved by 2-opt/Or-opt on the centres.
  std::vector<int> start_order(Vec2 s, const std::vector<Vec2>& centres, bool closed, int st, Rng& rng,
                               const std::function<bool()>& stop) const {
    const int n = static_cast<int>(centres.size()), hk_max = o_.held_karp_max;
    std::vector<int> order;
    if (st == 0 && n <= hk_max) return geom::held_karp_order(s, centres, closed);
    if (st == 0 || (st == 1 && n <= hk_max)) {
      order = geom::nearest_neighbour_order(s, centres);
    } else {
      order.resize(n);
      std::iota(order.begin(), order.end(), 0);
      for (int k = n - 1; k > 0; --k) std::swap(order[k], order[rng.below(static_cast<std::uint64_t>(k) + 1)]);
    }
    geom::improve_order(s, centres, order, closed, stop);
    return order;
  }

  // Alternates order improvement on the touching points with re-optimised touching
  // points until the length stops improving (at most max_rounds).
  TouchingResult alternate(Vec2 s, const std::vector<Disk>& disks, const std::vector<int>& order, bool closed,
                           const std::function<bool()>& stop) const {
    const int n = static_cast<int>(disks.size());
    TouchingResult t = touch(s, disks, order, closed);
    for (int round = 0; round < o_.max_rounds; ++round) {
      std::vector<Vec2> pts(n);
      for (int k = 0; k < n; ++k) pts[t.order[k]] = t.points[k];
      std::vector<int> ord = t.order;
      if (stop() || !geom::improve_order(s, pts, ord, closed, stop)) break;
      TouchingResult t2 = touch(s, disks, ord, closed);
      if (!(t2.length < t.length * (1 - 1e-12))) break;
      t = std::move(t2);
    }
    return t;
  }

  // Step 1-3 of the pipeline from every starting order; the best tour is kept.
  Search multi_start(Vec2 s, const std::vector<Disk>& disks, bool closed, Rng& rng,
                     const TerminationCondition& stop) const {
    const int n = static_cast<int>(disks.size());
    std::vector<Vec2> centres(n);
    for (int k = 0; k < n; ++k) centres[k] = disks[k].c;
    const bool reinsert_here = n <= o_.reinsert_max && n > o_.exact_max;
    const std::function<bool()> stop_fn = [&stop] { return stop(); };
    Search srch;
    srch.best.length = INFINITY;
    for (int st = 0; st < o_.starts; ++st) {
      if (st > 0 && stop()) break;
      TouchingResult t = alternate(s, disks, start_order(s, centres, closed, st, rng, stop_fn), closed, stop_fn);
      if (reinsert_here) srch.reinsertions += reinsert(s, disks, t, closed, stop);
      ++srch.starts_run;
      if (t.length < srch.best.length) {
        srch.best = std::move(t);
        srch.best_start = st;
      }
    }
    return srch;
  }

  // The order branch and bound (order_bnb.hpp) pruned by the best tour so far; its best
  // leaf, with the disks it crosses put in place, replaces that tour when shorter.
  void order_search(Vec2 s, const std::vector<Disk>& disks, bool closed, const TerminationCondition& stop,
                    Search& srch, PlanOutput& out) const {
    geom::OrderBnbOptions bo;
    bo.node_budget = o_.bnb_nodes;
    bo.upper = srch.best.length;
    bo.stop = [&stop] { return stop(); };
    const auto r = geom::order_bnb(s, disks, closed, bo);
    out.info["bnb_complete"] = r.complete;
    out.info["bnb_nodes"] = r.nodes;
    if (r.best.order.empty()) return;
    TouchingResult t = touch(s, disks, geom::order_along(s, disks, r.best, closed), closed);
    if (t.length < srch.best.length) {
      srch.best = std::move(t);
      srch.best_start = -3;
    }
  }

  // Small sets: the branch and bound over all orders (exact.hpp), then (if it did not
  // complete) moves scored by re-optimised touching points.
  void exact_search(Vec2 s, const std::vector<Disk>& disks, bool closed, const TerminationCondition& stop,
                    Search& srch, PlanOutput& out) const {
    geom::ExactOptions eo;
    eo.node_budget = o_.exact_node_budget;
    eo.stop = [&stop] { return stop(); };
    const auto ex = geom::exact_cetsp(s, disks, closed, eo);
    out.info["exact_complete"] = ex.complete;
    out.info["exact_lower_m"] = ex.lower;
    if (ex.upper < srch.best.length) {
      srch.best = ex.best;
      srch.best_start = -2;
    }
    if (!ex.complete && static_cast<int>(disks.size()) <= o_.reinsert_max)
      srch.reinsertions += reinsert(s, disks, srch.best, closed, stop);
  }

  // Touching points for `order` (indices into disks); the result's order is in disk indices.
  static TouchingResult touch(Vec2 s, const std::vector<Disk>& disks, const std::vector<int>& order, bool closed) {
    return geom::touch_in_order(s, disks, order, closed);
  }

  // Moves one disk to another place in the order, or reverses a stretch, each move scored by the length of
  // its re-optimised touching points; first improvement, until none (or 6 passes).
  static int reinsert(Vec2 s, const std::vector<Disk>& disks, TouchingResult& best, bool closed,
                      const TerminationCondition& stop) {
    const int n = static_cast<int>(best.order.size());
    int moves = 0;
    for (int pass = 0; pass < 6 && !stop(); ++pass) {
      bool improved = false;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          if (j == i) continue;
          std::vector<int> ord = best.order;
          const int k = ord[i];
          ord.erase(ord.begin() + i);
          ord.insert(ord.begin() + j, k);
          TouchingResult t = touch(s, disks, ord, closed);
          if (t.length < best.length * (1 - 1e-9)) {
            best = std::move(t);
            improved = true;
            ++moves;
          }
        }
      // Segment reversals (2-opt) scored the same way.
      for (int i = 0; i + 1 < n; ++i)
        for (int j = i + 1; j < n; ++j) {
          std::vector<int> ord = best.order;
          std::reverse(ord.begin() + i, ord.begin() + j + 1);
          TouchingResult t = touch(s, disks, ord, closed);
          if (t.length < best.length * (1 - 1e-9)) {
            best = std::move(t);
            improved = true;
            ++moves;
          }
        }
      if (!improved) break;
    }
    return moves;
  }

  // Safety net: a GU whose disk holds no waypoint gets one (on the path if the path
  // crosses its disk, else a there-and-back detour). Returns how many were needed;
  // by construction 0.
  static int repair(const Scenario& sc, Path& path) {
    const double r = sc.service_radius_m, r2 = r * r;
    int repairs = 0;
    for (const Vec2& g : sc.gus) {
      bool has = false;
      for (const Vec2& w : path) {
        const double dx = g.x - w.x, dy = g.y - w.y;
        has = has || dx * dx + dy * dy <= r2;
      }
      if (has) continue;
      ++repairs;
      const geom::PolylinePoint at = geom::closest_on_polyline(path, g);
      const std::size_t be = at.segment < 0 ? 0 : static_cast<std::size_t>(at.segment);
      const Vec2 bq = at.segment < 0 ? path[0] : at.point;
      const Vec2 p = geom::project_to_disk(bq, {g, 0.5 * r});
      std::vector<Vec2> ins{bq, p, bq};
      if (path.size() == 1) ins = {p};
      path.insert(path.begin() + static_cast<std::ptrdiff_t>(be) + 1, ins.begin(), ins.end());
    }
    return repairs;
  }
};

}  // namespace

}  // namespace uavvlc

UAVVLC_PLANNER_ALLOCATOR(cetsp) { return std::make_unique<uavvlc::CetspPlanner>(); }
