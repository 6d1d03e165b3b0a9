#pragma once
// Command-line checks shared by bench_all's commands: an option given with an empty value
// ("--planners ''" from an unset shell variable) is a mistake, never "not given", which
// would silently run the defaults (every planner, every GU count).
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "util/errors.hpp"

namespace uavvlc {

// InputError naming the first option (or positional argument) of `app` that was given an
// empty value, with the option's help text as the allowed values.
inline void refuse_empty_values(const CLI::App& app) {
  for (const CLI::Option* opt : app.get_options()) {
    if (opt->count() == 0) continue;
    for (const std::string& value : opt->results()) {
      if (!value.empty()) continue;
      throw InputError(opt->get_name() + ": an empty value is not allowed; expected " + opt->get_type_name() + ": " +
                       opt->get_description());
    }
  }
}

// InputError naming every option of `names` that was given although `mode` ignores it: an
// ignored option is a result the user believes in and does not get.
inline void refuse_options_outside(const CLI::App& app, const std::vector<std::string>& names, const std::string& mode) {
  std::string given;
  for (const auto& n : names)
    if (app.count(n) > 0) given += (given.empty() ? "" : ", ") + n;
  if (!given.empty()) throw InputError(given + ": does not apply to " + mode + "; leave it out");
}

}  // namespace uavvlc
