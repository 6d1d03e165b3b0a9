#pragma once
// The fixed-order Close-Enough TSP: given a visiting order of service disks,
// place one touching point in each disk so that the polyline start -> p_1 -> ...
// -> p_n (-> start in closed-tour mode) is shortest. The problem is convex
// (a sum of norms over a product of disks).
//
// Primal: block coordinate descent with the exact two-neighbour step (the point of
// a disk minimising |a - p| + |p - b|: on the segment ab if it meets the disk, else
// the reflection point on the circle, Alhazen's condition, found by a safeguarded
// root search on the arc between a and b). Coordinate descent can stall where two
// consecutive touching points coincide in a lens of overlapping disks, so disks the
// path crosses anyway are made passive (dropped) and the rest re-optimised; a dropped
// disk the new path no longer crosses is reinstated.
//
// Dual: for any unit-ball vectors u_k (one per leg), |x| >= u_k . x gives the
// certified lower bound L(u) of the fixed-order optimum (order_dual_bound).
#include <vector>

#include "geom/geometry.hpp"

namespace uavvlc::geom {

struct TouchingOptions {
  int max_sweeps = 4000;       // coordinate-descent sweeps per round
  double rel_tol = 1e-11;      // stop when a sweep gains less than rel_tol * length
  int max_drop_rounds = 8;     // drop / reinstate rounds
  int primal_dual_iters = 400; // Chambolle-Pock iterations before the descent (0: none)
};

struct TouchingResult {
  // Disk indices (into the input list) in the order the path visits them; passive
  // disks are placed where the path crosses them. Same size as the input.
  std::vector<int> order;
  std::vector<Vec2> points;  // points[k] lies in disk order[k]
  double length = 0.0;       // start -> points (-> start if closed)
  int active = 0;            // disks whose touching point is a true turning point
};

// `disks` are visited in the given order. Every returned point lies in its disk
// (up to rounding: callers shrink radii by a margin).
TouchingResult optimise_touching(Vec2 start, const std::vector<Disk>& disks, bool closed,
                                 const TouchingOptions& opt = {});

// optimise_touching over disks[order[0]], disks[order[1]], ...; the result's order holds
// indices into `disks`.
TouchingResult touch_in_order(Vec2 start, const std::vector<Disk>& disks, const std::vector<int>& order, bool closed,
                              const TouchingOptions& opt = {});

// Certified lower bound on the fixed-order optimum for disks visited in this order,
// from the leg directions of `points` (any points; good points give a tight bound).
double order_dual_bound(Vec2 start, const std::vector<Disk>& disks, const std::vector<Vec2>& points, bool closed);

// Certified lower bound from the dual iterate of `iters` Chambolle-Pock iterations.
double primal_dual_bound(Vec2 start, const std::vector<Disk>& disks, bool closed, int iters);

// The point of disk d minimising |a - p| + |p - b| (exact up to the root search).
Vec2 two_neighbour_step(Vec2 a, Vec2 b, const Disk& d);

}  // namespace uavvlc::geom
