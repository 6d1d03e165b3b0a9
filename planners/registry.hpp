#pragma once
// The planner registry: name -> allocator. Adding a planner is one new source
// file defining `std::unique_ptr<Planner> make_<x>()` and one line in planners.def.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "planners/planner.hpp"

namespace uavvlc {

using PlannerAllocator = std::function<std::unique_ptr<Planner>()>;

std::vector<std::string> planner_names();
// Throws InputError naming the known planners when `name` is not registered.
std::unique_ptr<Planner> make_planner(const std::string& name);

}  // namespace uavvlc
