#pragma once
// A certified lower bound on the optimal (P1) distance of a scenario at its fixed
// altitude: any flown path serves GU i only at a slot end within distance r of it,
// so it is a continuous path from the start entering every closed disk B(c_i, r)
// (and returning to the start in closed-tour mode), hence at least as long as the
// Close-Enough TSP optimum. Every bound below is a bound on that optimum:
//  - farthest disk: the path reaches each disk, so length >= max_i (|s - c_i| - r)^+
//    (twice that for a closed tour);
//  - reduced Held-Karp: for any subset S of disks, let q_i be the first point where
//    the optimal path enters disk i; visiting S in that order, consecutive legs satisfy
//    |q_i - q_j| >= (|c_i - c_j| - 2r)^+ and the first |s - q_i| >= (|s - c_i| - r)^+,
//    so length >= the shortest Hamiltonian path from s over S with those costs,
//    computed exactly by Held-Karp (subsets of up to 16 disks, the best kept);
//  - exact subset: for a small subset S, the certified lower bound of the branch and
//    bound of exact.hpp on S alone (the full path also visits S);
//  - order branch and bound over all disks (order_bnb.hpp), pruned with a heuristic
//    tour of the same disks (ils.hpp) as upper bound, within a node budget.
// The result is the largest of these, shrunk by a relative 1e-9 against rounding.
#include <string>

#include <nlohmann/json.hpp>

#include "env/scenario.hpp"
#include "geom/touching.hpp"

namespace uavvlc::judge {

using geom::Disk;

struct LowerBoundOptions {
  int hk_subset_max = 16;        // disks per reduced Held-Karp subset
  int hk_subsets = 3;            // farthest-point subsets tried (from the 1st, 2nd, ... farthest disk)
  int exact_subset = 7;          // disks per exact branch-and-bound subset
  int exact_subsets = 2;
  long exact_node_budget = 3000;
  long bnb_nodes = 3000;      // order branch and bound: fixed-order evaluations (0: off)
  double bnb_time_s = 0;      // and its wall-clock cap (0: none)
};

struct LowerBound {
  double value = 0.0;  // max of the four, safety-shrunk
  double farthest = 0.0;
  double reduced_hk = 0.0;
  double exact_subset = 0.0;
  double order_bnb = 0.0;
  bool bnb_complete = false;  // the order branch and bound was exhausted
  long bnb_nodes = 0;
  double upper = 0.0;         // the heuristic tour used for pruning (0: not computed)
  int disks = 0;  // disks not containing the start
};

// From start s, disks of one radius (those containing s are ignored: no constraint).
LowerBound cetsp_lower_bound(Vec2 s, const std::vector<Disk>& disks, bool closed, const LowerBoundOptions& opt = {});
LowerBound cetsp_lower_bound(const Scenario& sc, const LowerBoundOptions& opt = {});

nlohmann::json to_json(const LowerBound& lb);

}  // namespace uavvlc::judge
