#pragma once
// Best-first branch and bound over visiting orders of growing disk subsets, a
// certified lower bound on the Close-Enough TSP optimum (the scheme of Coutinho et al.,
// 2016, with our fixed-order dual certificate in place of an SOCP solver).
//
// A node is a sequence (d_1, ..., d_m) of distinct disks. Its set of tours: every
// feasible tour (or open path) whose first entries into d_1..d_m come in that order.
// Truncating such a tour to those first-entry points leaves a tour through d_1..d_m in
// that order, no longer (triangle inequality), so the node's fixed-order optimum F(seq)
// is a lower bound on each of its tours, and fixed_order_lower_bound certifies
// LB(seq) <= F(seq) (weak duality, touching.hpp).
// Branching: the disk k farthest from the node's fixed-order path is inserted at each of
// the m + 1 places of the sequence; every tour of the node enters k somewhere among the
// others, so the children cover the parent (a child's bound is also max'ed with its
// parent's). Leaf: the node's path already meets every other disk, so it is a feasible
// tour of length F, an upper bound.
// Pruning: a node with LB >= UB (the best tour known, from the caller or a leaf) can
// hold no shorter tour. The result is min(UB, min over open nodes and leaves of LB):
// if the optimal tour lies in an open node or leaf it is >= that node's LB; if it lies
// in a pruned node then UB <= LB(node) <= OPT, so UB = OPT.
#include <functional>
#include <vector>

#include "geom/touching.hpp"

namespace uavvlc::geom {

struct OrderBnbOptions {
  long node_budget = 2000;  // fixed-order evaluations
  double time_budget_s = 0; // wall-clock cap (0: none); when it stops the search the result depends on speed
  double upper = 0;         // a known feasible tour length for pruning (0: none)
  std::function<bool()> stop;  // asked once per node: true ends the search (the bound stays valid)
};

struct OrderBnbResult {
  double lower = 0;       // certified: OPT >= lower
  double upper = 0;       // best feasible length known (inf if none)
  TouchingResult best;    // the best leaf's tour (order in disk indices; empty if no leaf beat opt.upper)
  bool complete = false;  // the tree was exhausted: lower is OPT up to the certificates' slack
  long nodes = 0;
};

OrderBnbResult order_bnb(Vec2 start, const std::vector<Disk>& disks, bool closed, const OrderBnbOptions& opt = {});

// Every disk in the order the polyline of `tour` (start, tour.points, start if closed)
// first comes nearest to it: the disks of tour.order at their points, the others at
// their closest point on the polyline. For a tour meeting every disk (a leaf), the
// fixed-order optimum of this order is at most tour.length.
std::vector<int> order_along(Vec2 start, const std::vector<Disk>& disks, const TouchingResult& tour, bool closed);

}  // namespace uavvlc::geom
