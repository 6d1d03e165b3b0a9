#pragma once
// Visiting orders for the (close-enough) TSP from a fixed start: exact Held-Karp
// dynamic programming for small sets, 2-opt and Or-opt local search otherwise.
// Open path (ends anywhere) or closed tour (returns to the start).
#include <functional>
#include <vector>

#include "geom/geometry.hpp"

namespace uavvlc::geom {

// Largest set Held-Karp accepts (2^n * n doubles of memory).
inline constexpr int kHeldKarpMax = 20;

// Exact shortest Hamiltonian path from the start over n nodes: cost of start -> i is
// from_start[i], of i -> j is cost[i * n + j], and (closed tour only, to_start non-empty)
// of i -> start is to_start[i]. Returns the optimal value; fills *order if given.
double held_karp(const std::vector<double>& from_start, const std::vector<double>& cost,
                 const std::vector<double>& to_start, std::vector<int>* order);

// Euclidean Held-Karp over points (order = indices into pts).
std::vector<int> held_karp_order(Vec2 start, const std::vector<Vec2>& pts, bool closed);

// Length of start -> pts[order[0]] -> ... (-> start if closed).
double order_length(Vec2 start, const std::vector<Vec2>& pts, const std::vector<int>& order, bool closed);

// 2-opt and Or-opt (segments of 1..3, both orientations) to a local optimum; returns
// true if the order changed. Gives up early (order still valid) once `stop` says so,
// checked once per outer position, so Ctrl-C is not kept waiting on thousands of disks.
bool improve_order(Vec2 start, const std::vector<Vec2>& pts, std::vector<int>& order, bool closed,
                   const std::function<bool()>& stop = {});

std::vector<int> nearest_neighbour_order(Vec2 start, const std::vector<Vec2>& pts);

}  // namespace uavvlc::geom
