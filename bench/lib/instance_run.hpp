#pragma once
// bench_all --instance FILE: the configured planners on one imported CETSP instance
// (bench/lib/cetsp_instance.hpp), each run replayed and given its lower bound and gap, and,
// when the caller knows the instance's best-known tour length L, its excess d / L - 1.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/lib/config.hpp"

namespace uavvlc {

// The output document (schema uavvlc.bench/1 with an `instance` section instead of
// `derived`); seeds 1..cfg.sweep.seeds per planner. Fills *table with a text table.
// After Ctrl-C (TerminationCondition::interrupt_flag) it stops, drops the run that was
// cut short and returns the finished runs with "complete": false.
// cetsp's `budget` defaults to kInstanceCetspBudget here unless the config sets it.
nlohmann::json run_instance(const BenchConfig& cfg, const std::string& file, std::string* table, bool quiet,
                            std::optional<double> best_known = std::nullopt);

inline constexpr int kInstanceCetspBudget = 2000;

// --best-known "L1,L2,...": one finite L > 0 per file, or empty (none known).
// Anything else -> InputError naming --best-known and the allowed values.
std::vector<std::optional<double>> parse_best_known(const std::string& text, std::size_t files);

// The output path of each file: `out` itself for one file, else out with ".<file stem>"
// before its extension (bench.json -> bench.bubbles3.json). Each is checked writable;
// two files of one stem -> InputError.
std::vector<std::string> instance_out_paths(const std::string& out, const std::vector<std::string>& files);

}  // namespace uavvlc
