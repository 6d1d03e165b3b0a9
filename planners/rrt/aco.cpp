#include "planners/rrt/aco.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom/order.hpp"
#include "util/rng.hpp"

namespace uavvlc::aco {

double path_cost(const CostMatrix& cost, const std::vector<int>& order) {
  double L = 0.0;
  for (std::size_t k = 1; k < order.size(); ++k) L += cost[order[k - 1]][order[k]];
  return L;
}

std::vector<int> nearest_neighbour_path(const CostMatrix& cost) {
  const int n = static_cast<int>(cost.size());
  std::vector<char> open(n, 1);
  open[0] = 0;
  std::vector<int> order{0};
  const std::vector<int> rest = geom::nearest_neighbour_chain(n, 0, [&](int i, int j) { return cost[i][j]; }, open);
  order.insert(order.end(), rest.begin(), rest.end());
  return order;
}

namespace {

// Guard for a zero-length path (all costs 0 with the "reduced" edge cost).
constexpr double kTiny = 1e-9;

/// ACS's memory: the symmetric pheromone matrix tau and the fixed heuristic eta^beta.
class Pheromone {
 public:
  Pheromone(const CostMatrix& cost, const AcsParams& p, double tau0)
      : n_(static_cast<int>(cost.size())), p_(p), tau0_(tau0),
        tau_(static_cast<std::size_t>(n_) * n_, tau0), eta_b_(static_cast<std::size_t>(n_) * n_, 0.0) {
    for (int i = 0; i < n_; ++i)
      for (int j = 0; j < n_; ++j)
        if (i != j) eta_b_[i * n_ + j] = std::pow(1.0 / (cost[i][j] + p.eta_floor), p.beta);
  }
  double attractiveness(int i, int j) const {
    const double t = tau_[i * n_ + j];
    return (p_.alpha == 1.0 ? t : std::pow(t, p_.alpha)) * eta_b_[i * n_ + j];
  }
  // Local update on the edge an ant just took (symmetric).
  void local_update(int i, int j) { set(i, j, (1.0 - p_.xi) * tau_[i * n_ + j] + p_.xi * tau0_); }
  // Global update on the best-so-far path.
  void global_update(const std::vector<int>& order, double length) {
    const double deposit = 1.0 / std::max(length, kTiny);
    for (std::size_t e = 1; e < order.size(); ++e) {
      const int i = order[e - 1], j = order[e];
      set(i, j, (1.0 - p_.rho) * tau_[i * n_ + j] + p_.rho * deposit);
    }
  }

 private:
  void set(int i, int j, double t) { tau_[i * n_ + j] = tau_[j * n_ + i] = t; }

  int n_;
  const AcsParams& p_;
  double tau0_;
  std::vector<double> tau_, eta_b_;  // n x n, row-major
};

// The next node of an ant at i (ACS's pseudo-random proportional rule): the most attractive
// unvisited node with probability q0, else one drawn in proportion to attractiveness.
// `w` is scratch space of n entries.
int choose_next(const Pheromone& ph, int i, const std::vector<char>& visited, const AcsParams& p, Rng& rng,
                std::vector<double>& w) {
  const int n = static_cast<int>(visited.size());
  int next = -1;
  if (rng.uniform() < p.q0) {  // exploitation
    double best = -1.0;
    for (int j = 0; j < n; ++j)
      if (!visited[j]) {
        const double a = ph.attractiveness(i, j);
        if (a > best) best = a, next = j;
      }
    return next;
  }
  double sum = 0.0;  // biased exploration
  for (int j = 0; j < n; ++j) {
    w[j] = visited[j] ? 0.0 : ph.attractiveness(i, j);
    sum += w[j];
  }
  double r = rng.uniform() * sum;
  for (int j = 0; j < n; ++j)
    if (!visited[j]) {
      next = j;  // the last unvisited node absorbs rounding
      r -= w[j];
      if (r < 0.0) break;
    }
  return next;
}

}  // namespace

AcsResult solve_acs(const CostMatrix& cost, const AcsParams& p, std::uint64_t seed) {
  const int n = static_cast<int>(cost.size());
  AcsResult res;
  res.order = nearest_neighbour_path(cost);
  res.nn_length = res.length = path_cost(cost, res.order);
  if (n <= 2) return res;  // a single GU: nothing to order

  res.tau0 = 1.0 / (n * std::max(res.nn_length, kTiny));
  Pheromone ph(cost, p, res.tau0);
  Rng rng(seed);
  const int m = p.ants;
  std::vector<std::vector<int>> paths(m);
  std::vector<std::vector<char>> visited(m);
  std::vector<double> w(n);
  for (int it = 0; it < p.iterations; ++it) {
    for (int k = 0; k < m; ++k) {
      paths[k].assign(1, 0);
      visited[k].assign(n, 0);
      visited[k][0] = 1;
    }
    // Lockstep construction: every ant makes step s before any makes step s + 1.
    for (int s = 1; s < n; ++s)
      for (int k = 0; k < m; ++k) {
        const int i = paths[k].back(), next = choose_next(ph, i, visited[k], p, rng, w);
        visited[k][next] = 1;
        paths[k].push_back(next);
        ph.local_update(i, next);
      }
    for (int k = 0; k < m; ++k) {
      const double L = path_cost(cost, paths[k]);
      if (L < res.length) {  // strict: the earlier (or the nearest-neighbour) path wins ties
        res.length = L;
        res.order = paths[k];
        res.best_iteration = it;
      }
    }
    ph.global_update(res.order, res.length);
  }
  return res;
}

}  // namespace uavvlc::aco
