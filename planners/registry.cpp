#include "planners/registry.hpp"

#include <map>

#include "planners/allocators.hpp"
#include "util/errors.hpp"
#include "util/params.hpp"

namespace uavvlc {
namespace {

// planners.def spells a name as a C++ identifier: every '_' of it is a '-' of the name.
std::string registered_name(std::string id) {
  for (char& ch : id)
    if (ch == '_') ch = '-';
  return id;
}

// Built on first use from planners.def (the only place the list is expanded); register_planner
// adds to it.
std::map<std::string, PlannerAllocator>& registry() {
  static std::map<std::string, PlannerAllocator> r = {
#define UAVVLC_PLANNER(id) {registered_name(#id), make_##id},
#include "planners/planners.def"
#undef UAVVLC_PLANNER
  };
  return r;
}

}  // namespace

std::vector<std::string> planner_names() {
  std::vector<std::string> out;
  for (const auto& [n, _] : registry()) out.push_back(n);
  return out;
}

std::unique_ptr<Planner> make_planner(const std::string& name) {
  const auto it = registry().find(name);
  if (it == registry().end()) {
    std::string known;
    for (const auto& n : planner_names()) known += (known.empty() ? "" : ", ") + n;
    const auto near = suggest_key(name, planner_names());
    throw InputError("planner \"" + name + "\" is unknown: must be one of " + known +
                     (near ? "; did you mean " + *near + "?" : ""));
  }
  auto planner = it->second();
  planner->name_ = name;
  return planner;
}

void register_planner(const std::string& name, PlannerAllocator make) {
  if (!registry().emplace(name, std::move(make)).second)
    throw std::logic_error("planner \"" + name + "\" is registered twice");
}

void unregister_planner(const std::string& name) { registry().erase(name); }

}  // namespace uavvlc
