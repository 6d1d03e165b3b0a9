#pragma once
// Iterated local search over visiting orders for the Close-Enough TSP, with the
// touching points carried along (an incremental evaluation: a move is scored with the
// other points fixed, so it costs O(1) or one two-neighbour step, not a re-solve).
//
// Local search, to a local optimum of all three neighbourhoods:
//  - point sweeps: each touching point moved to its exact two-neighbour optimum
//    (touching.hpp's two_neighbour_step), a Gauss-Seidel step of the convex
//    fixed-order problem;
//  - disk relocation: disk k leaves its place (gain |a-p|+|p-b|-|a-b|, a and b its
//    neighbours' points) and enters the leg (u, v) where its insertion cost
//    min_{q in D_k} |u-q|+|q-v|-|u-v| is least; that cost is zero on a leg already
//    crossing the disk, which is how a tour learns to serve overlapping disks at once;
//  - 2-opt on the fixed points (reversing a stretch keeps every point in its disk).
// Perturbation (ruin and recreate): a random disk and its nearest neighbours (by
// centre) are removed and re-inserted one by one at their cheapest leg. The new local
// optimum replaces the current one when it is shorter (or within a small threshold
// that lets the search drift across plateaus); the best one is kept and finally
// polished with optimise_touching (exact fixed-order optimum with drops).
// Deterministic for a given Rng state; `stop` is checked between kicks.
#include <functional>
#include <vector>

#include "util/rng.hpp"
#include "geom/touching.hpp"

namespace uavvlc::geom {

struct IlsOptions {
  int kicks = 300;          // perturbation + local search rounds
  int ruin_min = 2;         // disks removed per kick: uniform in [ruin_min, ruin_max]
  int ruin_max = 8;
  double accept_worse = 2e-4;  // accept a local optimum up to this relative length above the current
};

// Improves `start` (order in disk indices, points in that order). Returns the best
// tour found; its length is never above start's.
TouchingResult iterated_local_search(Vec2 s, const std::vector<Disk>& disks, const TouchingResult& start, bool closed,
                                     const IlsOptions& opt, Rng& rng, const std::function<bool()>& stop);

}  // namespace uavvlc::geom
