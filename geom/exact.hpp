#pragma once
// Exact Close-Enough TSP over a small set of disks: depth-first branch and bound
// over visiting orders. A node is an order prefix P; every order extending P costs
// at least the open fixed-order optimum of P (truncating a path to the first visits
// of P's disks leaves a path visiting P in that order), and that optimum is bounded
// from below by the dual certificate of touching.hpp. So the search yields both the
// best path it found (`upper`) and a certified lower bound on the set's optimum
// (`lower` = min over the search's leaves and pruned nodes of their certificates),
// also when the node budget stops it early.
#include <functional>
#include <vector>

#include "geom/touching.hpp"

namespace uavvlc::geom {

struct ExactOptions {
  long node_budget = 200000;  // prefix evaluations
  std::function<bool()> stop;  // asked once per node: true ends the search like the budget
  TouchingOptions touching{};
};

struct ExactResult {
  double upper = 0.0;        // length of the best path found (visits every disk)
  TouchingResult best;       // that path
  double lower = 0.0;        // certified: the set's optimum is >= lower
  bool complete = false;     // the search finished within the budget
  long nodes = 0;
};

ExactResult exact_cetsp(Vec2 start, const std::vector<Disk>& disks, bool closed, const ExactOptions& opt = {});

// The certified dual bound of the fixed order `disks` (in that order), from the
// better of a pure fixed-order descent and the drop/reinstate optimiser.
double fixed_order_lower_bound(Vec2 start, const std::vector<Disk>& disks, bool closed, const TouchingOptions& opt,
                               TouchingResult* primal = nullptr);

}  // namespace uavvlc::geom
