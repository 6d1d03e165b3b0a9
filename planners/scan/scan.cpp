// SCAN (paper Sec. IV): a boustrophedon over the D x D area whose lane spacing
// follows from the service radius r and the slot length, so that it provably
// serves every GU.
//
// Why it works: along a lane the waypoints are spaced s = D / ceil(D / min(d_max, r))
// apart (s <= d_max, so each is one slot end). A GU at vertical offset e from a lane
// sees the chord |x - x_i| <= sqrt(r^2 - e^2) of its service disk on that lane. If
// e <= sqrt(r^2 - (s/2)^2) the chord is at least s long, so it contains a waypoint
// (or it reaches past the area's edge, where the lane's end is a waypoint). Lanes
// spaced at most 2 sqrt(r^2 - (s/2)^2) apart leave no GU farther than that from a
// lane. The replay hovers while a covered GU waits for K_up, so every GU is served.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "util/errors.hpp"
#include "planners/planner.hpp"
#include "planners/allocators.hpp"

namespace uavvlc {
namespace {

// 2e6 waypoints are 32 MB per candidate path; paper-sized areas need a few hundred.
constexpr double kMaxWaypoints = 2e6;

/// SCAN: a boustrophedon whose lanes provably put a waypoint in every service disk.
class Scan final : public Planner {
 public:
  Scan() {
    declare_param("margin", margin_, {0.0, 0.5}, "relative shrink of the covered lane half-width, against rounding");
  }

  PlanOutput solve(const Scenario& sc, std::uint64_t, const TerminationCondition&) override {
    // The sweep is one closed-form construction: nothing to stop, and no seed to draw from.
    PlanOutput out;
    const double D = sc.area_m, r = sc.service_radius_m;
    if (!(r > 0.0)) {
      out.info["reason"] = "empty service region";
      return out;
    }
    const double step_target = std::min(sc.d_max_m, r);
    const double steps = std::max(1.0, std::ceil(D / step_target));
    const double s = D / steps;  // waypoint spacing along a lane
    const double half_width = std::sqrt(r * r - 0.25 * s * s) * (1.0 - margin_);
    const double lanes = std::max(1.0, std::ceil(D / (2.0 * half_width)));
    // The path grows with (D / r)^2: refuse before allocating rather than exhaust memory.
    if (!((steps + 1) * lanes <= kMaxWaypoints)) {
      char msg[256];
      std::snprintf(msg, sizeof msg,
                    "env.D_m = %g: scan would need %.3g waypoints at service radius %.3g m, more than its limit of "
                    "%.0f; lower env.D_m or drop scan",
                    D, (steps + 1) * lanes, r, kMaxWaypoints);
      throw InputError(msg);
    }
    const int n_steps = static_cast<int>(steps), n_lanes = static_cast<int>(lanes);
    const double w = D / n_lanes;  // lane spacing <= 2 * half_width

    // Four orientations (bottom-up or top-down, first lane left-to-right or back);
    // keep the one whose first waypoint is nearest to the start.
    Path best;
    double best_d = INFINITY;
    for (int flip_y = 0; flip_y < 2; ++flip_y)
      for (int flip_x = 0; flip_x < 2; ++flip_x) {
        Path p{sc.start};
        for (int k = 0; k < n_lanes; ++k) {
          const double y = flip_y ? D - (k + 0.5) * w : (k + 0.5) * w;
          const bool rightward = (k % 2 == 0) != static_cast<bool>(flip_x);
          for (int j = 0; j <= n_steps; ++j) {
            const double x = rightward ? j * s : D - j * s;
            p.push_back({std::clamp(x, 0.0, D), y});
          }
        }
        const double d = dist(sc.start, p[1]);
        if (d < best_d) {
          best_d = d;
          best = std::move(p);
        }
      }
    out.path = std::move(best);
    out.status = status_from_replay(sc, out.path, false);
    out.info["lanes"] = n_lanes;
    out.info["lane_spacing_m"] = w;
    out.info["waypoint_spacing_m"] = s;
    return out;
  }

 private:
  double margin_ = 1e-6;
};

}  // namespace
}  // namespace uavvlc

UAVVLC_PLANNER_ALLOCATOR(scan) { return std::make_unique<uavvlc::Scan>(); }
