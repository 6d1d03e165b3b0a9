#pragma once
// The allocators of the registered planners, one per line of planners/planners.def. Included
// only by the files that define an allocator and by the registry, so that a new line in
// planners.def rebuilds those few files, not everything that uses the Planner interface.
#include <memory>

#include "planners/planner.hpp"

namespace uavvlc {

#define UAVVLC_PLANNER(id) std::unique_ptr<Planner> make_##id();
#include "planners/planners.def"
#undef UAVVLC_PLANNER

}  // namespace uavvlc

// Defines the allocator of planner `id` (listed as UAVVLC_PLANNER(id) in planners.def):
//   UAVVLC_PLANNER_ALLOCATOR(my_planner) { return std::make_unique<MyPlanner>(); }
// Write it at global scope or directly in namespace uavvlc. Inside an anonymous (or any other)
// namespace it does not compile ("... not in a namespace surrounding 'uavvlc'"); without its
// planners.def line neither ("... should have been declared inside 'uavvlc'").
#define UAVVLC_PLANNER_ALLOCATOR(id) std::unique_ptr<::uavvlc::Planner> uavvlc::make_##id()
