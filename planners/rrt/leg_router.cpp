#include "planners/rrt/leg_router.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <memory>
#include <mutex>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "util/rng.hpp"

namespace uavvlc::rrt {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// OMPL's global seed: fixed, so that even OMPL-internal draws we do not control
// (none influence a result, see leg_router.hpp) repeat from run to run.
constexpr std::uint_fast32_t kOmplGlobalSeed = 20240611u;

Vec2 get_xy(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return {v->values[0], v->values[1]};
}
void set_xy(ob::State* s, Vec2 p) {
  auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  v->values[0] = p.x;
  v->values[1] = p.y;
}

// A uniform point of the goal disk that lies in [0, D]^2 (the GU itself is in the
// area, so at least a quarter of its disk is; rejection sampling, centre as last resort).
Vec2 sample_disk(Rng& rng, Vec2 c, double r, double D) {
  for (int k = 0; k < 64; ++k) {
    const double rad = r * std::sqrt(rng.uniform()), ang = 2.0 * M_PI * rng.uniform();
    const Vec2 p{c.x + rad * std::cos(ang), c.y + rad * std::sin(ang)};
    if (p.x >= 0.0 && p.y >= 0.0 && p.x <= D && p.y <= D) return p;
  }
  return c;
}

// The next GU's (shrunk) service disk as OMPL's goal region.
class DiskGoal final : public ob::GoalSampleableRegion {
 public:
  DiskGoal(const ob::SpaceInformationPtr& si, Vec2 c, double r, double D, std::uint64_t seed)
      : ob::GoalSampleableRegion(si), c_(c), r_(r), D_(D), rng_(seed) {}
  // 0 inside the disk (GoalRegion's test is distance < threshold, threshold = DBL_EPSILON).
  double distanceGoal(const ob::State* st) const override { return std::max(0.0, dist(get_xy(st), c_) - r_); }
  void sampleGoal(ob::State* st) const override { set_xy(st, sample_disk(rng_, c_, r_, D_)); }
  unsigned int maxSampleCount() const override { return UINT_MAX; }

 private:
  Vec2 c_;
  double r_, D_;
  mutable Rng rng_;
};

// RRT's state sampler: with probability goal_bias a point of the goal disk, otherwise
// uniform in [0, D]^2. It replaces RRT's goal-bias coin (whose OMPL RNG is seeded from
// the process-wide sequence) by draws from our own seeded Rng.
class GoalBiasedSampler final : public ob::StateSampler {
 public:
  GoalBiasedSampler(const ob::StateSpace* space, Vec2 c, double r, double D, double bias, std::uint64_t seed)
      : ob::StateSampler(space), c_(c), r_(r), D_(D), bias_(bias), rng_(seed) {}
  void sampleUniform(ob::State* st) override {
    if (bias_ > 0.0 && rng_.uniform() < bias_)
      set_xy(st, sample_disk(rng_, c_, r_, D_));
    else
      set_xy(st, {rng_.uniform(0.0, D_), rng_.uniform(0.0, D_)});
  }
  void sampleUniformNear(ob::State* st, const ob::State* near, double d) override {
    const Vec2 n = get_xy(near);  // uniform in the L_inf ball, as OMPL's RealVector sampler
    set_xy(st, {clamp(rng_.uniform(n.x - d, n.x + d)), clamp(rng_.uniform(n.y - d, n.y + d))});
  }
  void sampleGaussian(ob::State* st, const ob::State* mean, double sd) override {
    const Vec2 m = get_xy(mean);
    set_xy(st, {clamp(m.x + sd * rng_.normal()), clamp(m.y + sd * rng_.normal())});
  }

 private:
  double clamp(double v) const { return std::clamp(v, 0.0, D_); }
  Vec2 c_;
  double r_, D_, bias_;
  Rng rng_;
};

// OMPL's simplifier with its RNG locally seeded (reduceVertices and shortcutPath draw from it).
class SeededSimplifier final : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, const ob::GoalPtr& goal, std::uint_fast32_t seed)
      : og::PathSimplifier(si, goal) {
    rng_.setLocalSeed(seed);
  }
};

}  // namespace

void init_ompl_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(kOmplGlobalSeed);
  });
}

LegRouter::LegRouter(const Scenario& s, const LegRouterOptions& o)
    : area_m_(s.area_m), goal_radius_(s.service_radius_m - o.disk_margin_m), o_(o) {
  init_ompl_once();
}

namespace {

// The leg's space: the area [0, D]^2, every state valid (the boundary rule is the only
// constraint), sampled by GoalBiasedSampler towards the goal disk B(gu, r).
ob::SpaceInformationPtr leg_space(double D, Vec2 gu, double r, double bias, std::uint64_t sampler_seed) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, D);
  space->setStateSamplerAllocator([=](const ob::StateSpace* sp) -> ob::StateSamplerPtr {
    return std::make_shared<GoalBiasedSampler>(sp, gu, r, D, bias, sampler_seed);
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  const ob::StateSpace* raw_space = space.get();
  si->setStateValidityChecker([raw_space](const ob::State* st) { return raw_space->satisfiesBounds(st); });
  si->setup();
  return si;
}

// The leg's waypoints (goal disk B(gu, r)) from the planner's states: without the first (it is `from`) and any
// repeated point. Fallback (budget exhausted, or a simplifier end moved out): straight to
// the nearest point of the goal disk; that segment stays in the (convex) area.
void finish_leg(Vec2 from, Vec2 gu, double r, const Path& states, LegResult& out) {
  Vec2 last = from;
  for (std::size_t k = 0; k < states.size(); ++k) {
    if (k == 0 || states[k] == last) continue;
    out.waypoints.push_back(states[k]);
    last = states[k];
  }
  if (!(dist(last, gu) <= r)) {  // LegRouter::in_goal
    out.reached = false;
    out.waypoints.push_back(geom::project_to_disk(last, {gu, r}));
  }
}

}  // namespace

LegResult LegRouter::route(Vec2 from, Vec2 gu, std::uint64_t leg_seed, const TerminationCondition& stop) const {
  LegResult out;
  if (in_goal(from, gu)) return out;
  const double D = area_m_, r = goal_radius_;
  const auto si = leg_space(D, gu, r, o_.goal_bias, mix_seed(leg_seed, 1));
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::RealVectorStateSpace> start(si->getStateSpace());
  start[0] = from.x;
  start[1] = from.y;
  pdef->addStartState(start);
  auto goal = std::make_shared<DiskGoal>(si, gu, r, D, mix_seed(leg_seed, 2));
  pdef->setGoal(goal);

  og::RRT rrt(si);
  rrt.setRange(o_.range_m);
  rrt.setGoalBias(0.0);  // goal biasing is done by GoalBiasedSampler
  rrt.setProblemDefinition(pdef);
  rrt.setNearestNeighbors<ompl::NearestNeighborsLinear>();
  rrt.setup();

  // Iteration budget: RRT evaluates the condition once per iteration.
  long evaluations = 0;
  const long budget = o_.max_iterations;
  ob::PlannerTerminationCondition ptc([&] {
    if (stop()) {
      out.interrupted = true;
      return true;
    }
    return evaluations++ >= budget;
  });
  const ob::PlannerStatus status = rrt.solve(ptc);
  out.iterations = std::min(evaluations, budget);
  out.reached = status == ob::PlannerStatus::EXACT_SOLUTION;

  Path states;
  if (status == ob::PlannerStatus::EXACT_SOLUTION || status == ob::PlannerStatus::APPROXIMATE_SOLUTION) {
    og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
    if (o_.simplify && out.reached) {
      SeededSimplifier simplifier(si, goal, static_cast<std::uint_fast32_t>(mix_seed(leg_seed, 3) >> 32));
      simplifier.simplifyMax(path);
    }
    for (std::size_t k = 0; k < path.getStateCount(); ++k) states.push_back(get_xy(path.getState(k)));
  }
  finish_leg(from, gu, r, states, out);
  return out;
}

}  // namespace uavvlc::rrt
