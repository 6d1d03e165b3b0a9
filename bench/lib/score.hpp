#pragma once
// `bench_all score PATHS.json`: paths produced outside the suite (a Python agent, MATLAB,
// another code base) judged by the same mission replay as the built-in planners.
//
// PATHS.json (schema uavvlc.paths/1):
//   {"schema": "uavvlc.paths/1",
//    "config": {"preset": ..., "env": {...}, "closed_tour": false, "lower_bound": true},  (optional)
//    "paths": [{"planner": "td3-torch", "gu_count": 10, "altitude": "opt" | metres, "seed": 1,
//               "waypoints": [[x, y], ...],            first = the scenario's start
//               "plan_time_s": 12.3, "status": "exact", "info": {...}}, ...]}   (last three optional)
// Each entry's scenario is rebuilt from (seed, gu_count, altitude, env config) exactly as a
// sweep builds it, so an entry flies over the layout bench_all flies for that cell.
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace uavvlc {

inline constexpr const char* kPathsSchema = "uavvlc.paths/1";

// The uavvlc.bench/1 document of the scored paths: config (with the sweep the entries
// span), derived, runs (lower bound and gap), summary, gap_by_planner. Validates the whole
// file first: InputError naming the entry and the field ("paths[3].waypoints[0]: ...").
nlohmann::json score_paths(const nlohmann::json& paths_doc, bool record_paths);

// Everything score_paths checks before replaying, without replaying: the number of entries.
std::size_t check_paths(const nlohmann::json& paths_doc);

// A paths file's text as JSON. Strict JSON, except that the NaN, Infinity and -Infinity that
// Python's json.dump writes by default are read as numbers, so that validation refuses them
// naming the entry and field ("paths[3].waypoints[7][0]: NaN is not a number; ...").
// InputError "<name>: malformed JSON: ..." for anything else that is not JSON.
nlohmann::json parse_paths_text(const std::string& text, const std::string& name);
// The file `path` read by parse_paths_text; InputError "score PATHS <path>: cannot be read".
nlohmann::json read_paths_file(const std::string& path);

}  // namespace uavvlc
