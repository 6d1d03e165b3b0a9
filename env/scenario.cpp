#include "env/scenario.hpp"

#include <string>

#include "util/errors.hpp"
#include "util/rng.hpp"

namespace uavvlc {

Scenario make_scenario(const Channel& ch, int gu_count, double altitude_m, std::uint64_t seed) {
  if (gu_count < 1 || gu_count > kMaxGuCount)
    throw InputError("gu_count = " + std::to_string(gu_count) + " is out of range: must be an integer in [1, " +
                     std::to_string(kMaxGuCount) + "]");
  check_feasible(ch, altitude_m);
  const EnvParams& p = ch.params();
  Scenario s;
  s.area_m = p.D_m;
  s.altitude_m = altitude_m;
  s.start = {p.start_x_m, p.start_y_m};
  s.service_radius_m = ch.service_radius(altitude_m);
  s.reception_radius_m = ch.reception_radius(altitude_m);
  s.d_max_m = p.d_max_m;
  s.K_up = p.K_up;
  s.seed = seed;
  Rng rng(mix_seed(seed, static_cast<std::uint64_t>(gu_count), 0x5CE7A210ULL));
  s.gus.resize(gu_count);
  for (auto& g : s.gus) {
    g.x = rng.uniform(0.0, p.D_m);
    g.y = rng.uniform(0.0, p.D_m);
  }
  return s;
}

void to_json(nlohmann::json& j, const Scenario& s) {
  j = {{"area_m", s.area_m},
       {"altitude_m", s.altitude_m},
       {"start", s.start},
       {"gus", s.gus},
       {"service_radius_m", s.service_radius_m},
       {"reception_radius_m", s.reception_radius_m},
       {"d_max_m", s.d_max_m},
       {"K_up", s.K_up},
       {"closed_tour", s.closed_tour},
       {"seed", s.seed}};
}

std::vector<geom::Disk> Scenario::service_disks(const std::vector<int>& which, double scale) const {
  std::vector<geom::Disk> d;
  d.reserve(which.size());
  for (int i : which) d.push_back(service_disk(i, scale));
  return d;
}

std::vector<geom::Disk> Scenario::service_disks(double scale) const {
  std::vector<geom::Disk> d;
  d.reserve(gus.size());
  for (int i = 0; i < gu_count(); ++i) d.push_back(service_disk(i, scale));
  return d;
}

}  // namespace uavvlc
