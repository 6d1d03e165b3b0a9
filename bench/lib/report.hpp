#pragma once
// Output side: the bench JSON document (schema uavvlc.bench/1), its summary, and
// the paper-style table printed to stdout.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/lib/config.hpp"
#include "bench/lib/sweep.hpp"
#include "env/channel.hpp"
#include "util/files.hpp"  // write_file_atomic, check_writable

namespace uavvlc {

inline constexpr const char* kSchema = "uavvlc.bench/1";

nlohmann::json derived_json(const Channel& ch);
// Per planner x gu_count x altitude, in the order the runs came.
nlohmann::json summarize(const nlohmann::json& runs);
// Mean gap (distance / lower bound - 1, runs with a gap) per planner over all runs.
nlohmann::json gap_by_planner(const nlohmann::json& runs);
nlohmann::json make_document(const BenchConfig& c, const Channel& ch, const std::vector<double>& altitudes,
                             const nlohmann::json& runs);

// "mean +- std" of distance per planner (columns) and GU count (rows), one block per altitude.
std::string paper_table(const nlohmann::json& summary);

}  // namespace uavvlc
