// The two order-then-optimal-route hybrids (route_order.hpp): ACO-RRT's order and the
// TD3 greedy roll-out's order, each flown by the optimal touching path for that order.
#include "planners/hybrid/route_order.hpp"
#include "planners/allocators.hpp"

UAVVLC_PLANNER_ALLOCATOR(aco_route) { return std::make_unique<uavvlc::hybrid::RouteOrderPlanner>("aco-rrt"); }
UAVVLC_PLANNER_ALLOCATOR(td3_route) { return std::make_unique<uavvlc::hybrid::RouteOrderPlanner>("td3"); }
