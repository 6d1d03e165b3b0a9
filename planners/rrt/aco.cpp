#include "planners/rrt/aco.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "env/rng.hpp"

namespace uavvlc::aco {

double path_cost(const CostMatrix& cost, const std::vector<int>& order) {
  double L = 0.0;
  for (std::size_t k = 1; k < order.size(); ++k) L += cost[order[k - 1]][order[k]];
  return L;
}

std::vector<int> nearest_neighbour_path(const CostMatrix& cost) {
  const int n = static_cast<int>(cost.size());
  std::vector<int> order{0};
  std::vector<char> visited(n, 0);
  visited[0] = 1;
  int cur = 0;
  for (int step = 1; step < n; ++step) {
    int best = -1;
    for (int j = 0; j < n; ++j)
      if (!visited[j] && (best < 0 || cost[cur][j] < cost[cur][best])) best = j;
    visited[best] = 1;
    order.push_back(best);
    cur = best;
  }
  return order;
}

AcsResult solve_acs(const CostMatrix& cost, const AcsParams& p, std::uint64_t seed) {
  const int n = static_cast<int>(cost.size());
  AcsResult res;
  res.order = nearest_neighbour_path(cost);
  res.nn_length = res.length = path_cost(cost, res.order);
  if (n <= 2) return res;  // a single GU: nothing to order

  // Guard for a zero-length nearest-neighbour path (all costs 0 with "reduced").
  const double tiny = 1e-9;
  const double tau0 = 1.0 / (n * std::max(res.nn_length, tiny));
  res.tau0 = tau0;
  std::vector<double> tau(static_cast<std::size_t>(n) * n, tau0);
  std::vector<double> eta_b(static_cast<std::size_t>(n) * n, 0.0);  // eta^beta, fixed
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j) eta_b[i * n + j] = std::pow(1.0 / (cost[i][j] + p.eta_floor), p.beta);
  auto attractiveness = [&](int i, int j) {
    const double t = tau[i * n + j];
    return (p.alpha == 1.0 ? t : std::pow(t, p.alpha)) * eta_b[i * n + j];
  };
  auto local_update = [&](int i, int j) {  // symmetric edge
    const double t = (1.0 - p.xi) * tau[i * n + j] + p.xi * tau0;
    tau[i * n + j] = tau[j * n + i] = t;
  };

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
        const int i = paths[k].back();
        int next = -1;
        if (rng.uniform() < p.q0) {  // exploitation
          double best = -1.0;
          for (int j = 0; j < n; ++j)
            if (!visited[k][j]) {
              const double a = attractiveness(i, j);
              if (a > best) best = a, next = j;
            }
        } else {  // biased exploration
          double sum = 0.0;
          for (int j = 0; j < n; ++j) {
            w[j] = visited[k][j] ? 0.0 : attractiveness(i, j);
            sum += w[j];
          }
          double r = rng.uniform() * sum;
          for (int j = 0; j < n; ++j)
            if (!visited[k][j]) {
              next = j;  // the last unvisited node absorbs rounding
              r -= w[j];
              if (r < 0.0) break;
            }
        }
        visited[k][next] = 1;
        paths[k].push_back(next);
        local_update(i, next);
      }
    for (int k = 0; k < m; ++k) {
      const double L = path_cost(cost, paths[k]);
      if (L < res.length) {  // strict: the earlier (or the nearest-neighbour) path wins ties
        res.length = L;
        res.order = paths[k];
        res.best_iteration = it;
      }
    }
    // Global update on the best-so-far path.
    const double deposit = 1.0 / std::max(res.length, tiny);
    for (std::size_t e = 1; e < res.order.size(); ++e) {
      const int i = res.order[e - 1], j = res.order[e];
      const double t = (1.0 - p.rho) * tau[i * n + j] + p.rho * deposit;
      tau[i * n + j] = tau[j * n + i] = t;
    }
  }
  return res;
}

}  // namespace uavvlc::aco
