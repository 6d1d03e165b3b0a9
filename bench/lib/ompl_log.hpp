#pragma once
// Export of a bench document in OMPL's benchmark log format (the text that
// ompl::tools::Benchmark::saveResultsToFile writes), so that OMPL's
// `ompl_benchmark_statistics` loads it into an SQLite database for Planner Arena.
//
// One experiment per (GU count, altitude); one "planner" per planner; one run per
// seed. ompl_benchmark_statistics reads exactly one experiment per log file, so a
// sweep becomes one file per experiment: PREFIX.I<gu_count>.h<altitude>.log.
// Run properties: time REAL (plan_time_s), solved BOOLEAN (served_all), solution
// length REAL (distance_m, the (P1) objective as replayed), status ENUM, seed,
// served count, slots, path length, refused moves, max slot length, and gap REAL /
// lower bound REAL for the planners whose runs carry `gap` / `lower_bound_m`.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace uavvlc {

struct OmplExperiment {
  std::string file;  // where it goes
  std::string text;  // the log
};

// The logs of `doc` (a bench document); `prefix` is the path prefix of the files.
std::vector<OmplExperiment> ompl_logs(const nlohmann::json& doc, const std::string& prefix);

// Writes every log atomically; returns the file names.
std::vector<std::string> write_ompl_logs(const nlohmann::json& doc, const std::string& prefix);

}  // namespace uavvlc
