#pragma once
// The checks every run read back (--resume, merge) passes: the same invariants a run the
// judge has just made satisfies, so that a damaged or hand-edited file can never put a
// negative distance, an impossible served count or a string into a summary.
#include <string>

#include <nlohmann/json.hpp>

namespace uavvlc {

// InputError naming `where` and the field, with its allowed values, unless `run` is a run
// object the judge could have written: its key (planner, gu_count >= 1, altitude_m > 0,
// seed >= 1), status one of the planners' statuses, served_count in [0, gu_count],
// served_all == (served_count == gu_count), distances and times finite and >= 0, counts
// non-negative integers, bounds and gaps numbers or null, served_order distinct GU indices.
void check_run(const nlohmann::json& run, const std::string& where);

}  // namespace uavvlc
