#pragma once
// A scenario: I GUs uniform in [0, D]^2 drawn from a seed, a start position and
// an altitude, with the service and reception radii that altitude gives.
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "env/channel.hpp"
#include "geom/geometry.hpp"

namespace uavvlc {

struct Scenario {
  double area_m = 100.0;            // D
  double altitude_m = 13.0;         // h (fixed during the mission)
  Vec2 start;                       // initial horizontal position w_0
  std::vector<Vec2> gus;            // w_i, i = 1..I
  double service_radius_m = 0.0;    // d^{xy,th}: served iff d_xy <= this (H >= H_th)
  double reception_radius_m = 0.0;  // d^{xy,max} = h tan(Psi_c)
  double d_max_m = 2.0;             // max flight per slot
  int K_up = 1;                     // max GUs served per slot
  bool closed_tour = false;         // mission also ends back at the start (CETSP closed mode)
  std::uint64_t seed = 0;           // the seed the GUs were drawn from (0 for imported instances)

  int gu_count() const { return static_cast<int>(gus.size()); }
  // GU i's service disk (Eq. 3), its radius scaled by `scale` (below 1: a margin that keeps
  // touching points strictly inside).
  geom::Disk service_disk(int i, double scale = 1.0) const { return {gus[i], service_radius_m * scale}; }
  // The service disks of the GUs `which`, in that order.
  std::vector<geom::Disk> service_disks(const std::vector<int>& which, double scale = 1.0) const;
  // Every GU's service disk, in index order.
  std::vector<geom::Disk> service_disks(double scale = 1.0) const;
};

// Largest GU count accepted.
inline constexpr int kMaxGuCount = 10000;

// GUs depend on (seed, gu_count) only, not on the altitude, so an altitude sweep
// flies over the same layout. Checks gu_count and feasibility (check_feasible).
Scenario make_scenario(const Channel& ch, int gu_count, double altitude_m, std::uint64_t seed);

void to_json(nlohmann::json& j, const Scenario& s);

}  // namespace uavvlc
