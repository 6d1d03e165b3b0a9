#pragma once
// Ant Colony System (Dorigo & Gambardella, IEEE TEVC 1997) for the visiting order
// of ACO-RRT: an open path that starts at node 0 (the UAV's start position) and
// visits every other node (the GUs) once, with no return.
//
// Standard ACS:
//  - state transition (pseudo-random proportional rule): with probability q0 the
//    ant moves to argmax_j tau_ij^alpha eta_ij^beta, otherwise it draws j with
//    probability proportional to tau_ij^alpha eta_ij^beta (eta_ij = 1 / cost_ij);
//  - local update on every edge an ant crosses: tau <- (1 - xi) tau + xi tau0;
//  - global update, once per iteration, on the edges of the best-so-far path only:
//    tau <- (1 - rho) tau + rho / L_best;
//  - tau0 = 1 / (n L_nn), n the number of nodes (start and GUs), L_nn the length of
//    the nearest-neighbour path.
// Every ant starts at node 0 (the path's start is fixed), and the ants build their
// paths step by step in lockstep, as in the original ACS. The best-so-far path is
// initialised with the nearest-neighbour path, so ACS never returns a path longer
// than nearest neighbour under the same cost.
#include <cstdint>
#include <vector>

namespace uavvlc::aco {

// Symmetric cost matrix, cost[i][j] >= 0, node 0 is the fixed start.
using CostMatrix = std::vector<std::vector<double>>;

struct AcsParams {
  int ants = 10;          // m
  int iterations = 300;   // colony iterations (each: every ant builds one path)
  double alpha = 1.0;     // pheromone exponent
  double beta = 2.0;      // heuristic exponent
  double rho = 0.1;       // global evaporation
  double xi = 0.1;        // local evaporation
  double q0 = 0.9;        // exploitation probability
  // eta_ij = 1 / (cost_ij + eta_floor): keeps zero-cost edges (possible with the
  // "reduced" edge cost) finite.
  double eta_floor = 1e-3;
};

struct AcsResult {
  std::vector<int> order;      // node sequence, order[0] == 0, every node once
  double length = 0.0;         // its cost
  double nn_length = 0.0;      // cost of the nearest-neighbour path (L_nn)
  double tau0 = 0.0;
  int best_iteration = -1;     // iteration that found `order` (-1: nearest neighbour kept)
};

// Open path cost of `order` under `cost`.
double path_cost(const CostMatrix& cost, const std::vector<int>& order);

// Nearest-neighbour open path from node 0 (ties to the lower index).
std::vector<int> nearest_neighbour_path(const CostMatrix& cost);

// Deterministic: the same (cost, params, seed) gives the same result.
AcsResult solve_acs(const CostMatrix& cost, const AcsParams& p, std::uint64_t seed);

}  // namespace uavvlc::aco
