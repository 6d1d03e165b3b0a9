#pragma once
// Visiting orders for the (close-enough) TSP from a fixed start: exact Held-Karp
// dynamic programming for small sets, 2-opt and Or-opt local search otherwise.
// Open path (ends anywhere) or closed tour (returns to the start).
#include <algorithm>
#include <cstddef>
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

// Greedy nearest-neighbour chain over nodes 0..n-1 from `from` (-1: a start outside the
// nodes): each step goes to the open node j of least cost(current, j), ties to the lower
// index; every node is open when `open` is empty. The one nearest-neighbour rule of the suite.
// One step of it: the open node of least cost_to(j), ties to the lower index; -1 if none.
template <class CostTo>
int nearest_step(int n, CostTo cost_to, const std::vector<char>& open) {
  int best = -1;
  double best_cost = 0.0;
  for (int j = 0; j < n; ++j) {
    if (!open[j]) continue;
    const double c = cost_to(j);
    if (best < 0 || c < best_cost) best = j, best_cost = c;
  }
  return best;
}
template <class Cost>
std::vector<int> nearest_neighbour_chain(int n, int from, Cost cost, std::vector<char> open = {}) {
  if (open.empty()) open.assign(static_cast<std::size_t>(n), 1);
  std::vector<int> chain;
  for (int cur = from;;) {
    const int next = nearest_step(n, [&](int j) { return cost(cur, j); }, open);
    if (next < 0) return chain;
    open[next] = 0;
    chain.push_back(next);
    cur = next;
  }
}

// The open point nearest to p (squared distance, ties to the lower index); -1 if none is open.
int nearest_open(Vec2 p, const std::vector<Vec2>& pts, const std::vector<char>& open);

// The nearest-neighbour order of pts from `from` (over the open ones only, if given).
std::vector<int> nearest_neighbour_order(Vec2 from, const std::vector<Vec2>& pts, std::vector<char> open = {});

// Reorders idx so that its first k entries (k clamped to its size) are the ones of least
// key, ascending, ties to the lower index; the rest in no given order.
template <class Key>
void nearest_first(std::vector<int>& idx, std::size_t k, Key key) {
  k = std::min(k, idx.size());
  std::partial_sort(idx.begin(), idx.begin() + static_cast<std::ptrdiff_t>(k), idx.end(), [&](int a, int b) {
    const double ka = key(a), kb = key(b);
    return ka < kb || (ka == kb && a < b);
  });
}

}  // namespace uavvlc::geom
