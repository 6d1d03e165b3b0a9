#pragma once
// The planner registry: name -> allocator, from planners/planners.def. Adding a planner is one
// new source file with UAVVLC_PLANNER_ALLOCATOR(id) and one line UAVVLC_PLANNER(id) in
// planners.def (docs/planners.md, "Adding a planner").
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "planners/planner.hpp"

namespace uavvlc {

using PlannerAllocator = std::function<std::unique_ptr<Planner>()>;

std::vector<std::string> planner_names();
// A new planner whose name() is `name`; throws InputError naming the known planners when
// `name` is not registered.
std::unique_ptr<Planner> make_planner(const std::string& name);
// Adds a planner at run time, for code outside planners.def (a test's planner); not thread-safe:
// register before any sweep runs. Throws std::logic_error for a name already registered.
void register_planner(const std::string& name, PlannerAllocator make);
void unregister_planner(const std::string& name);

}  // namespace uavvlc
