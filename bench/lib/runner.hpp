#pragma once
// Sweep orchestration: which cells this process runs (shard, resume), running them
// on threads, and the document that records them (complete or interrupted).
//
// The unit of work stays run_cell(config, channel, cell) -> RunRecord (sweep.hpp).
// A cell's result never depends on other cells (the planners' contract), so the
// runner only has to place every result by its cell index, never by completion
// order: the `runs` of a document are the same whatever the thread count, the
// sharding or the number of resumes, apart from the wall-clock timings below.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/lib/config.hpp"
#include "bench/lib/sweep.hpp"
#include "env/channel.hpp"

namespace uavvlc {

// Exit code of an interrupted sweep (SIGINT, 128 + 2, as a shell reports it).
inline constexpr int kExitInterrupted = 130;

// --shard K/N: this process runs the cells k (0-based, in make_cells order) with
// k % N == K - 1. Round-robin, so every shard gets a share of every planner.
struct ShardSpec {
  int index = 1;  // K, 1-based
  int count = 1;  // N
  bool active = false;
};
ShardSpec parse_shard(const std::string& text);  // InputError naming --shard
bool in_shard(const ShardSpec& s, std::size_t cell_index);
nlohmann::json to_json(const ShardSpec& s);  // {"index", "count"} or null

// The identity of a run inside a sweep: [planner, gu_count, altitude_m, seed].
std::string cell_key(const Cell& c);
// Same for a run object of a document; InputError (naming `where`) if malformed.
std::string run_key(const nlohmann::json& run, const std::string& where);

// InputError (naming `where`) unless `run` has its key and the fields the summary reads
// (distance_m, plan_time_s, served_all, gap): a damaged --resume or shard file.
void check_run_fields(const nlohmann::json& run, const std::string& where);

// Wall-clock figures are the only fields allowed to differ between two runs of the
// same cell: every key that contains "time" and ends in "_s" (runs[].plan_time_s,
// summary[].plan_time_mean_s, and any planner `info` figure such as train_time_s).
bool is_timing_key(const std::string& key);
// A copy of `j` without timing keys, at any depth.
nlohmann::json strip_timings(const nlohmann::json& j);

// One slot per cell: the run's JSON once finished.
using Results = std::vector<std::optional<nlohmann::json>>;

// Reads a --resume document and places its runs into `results` (sized to `cells`).
// InputError when the file cannot be read, is not a bench document, was written with
// another config (`config` of this sweep, compared without `build`), or holds a run
// that is not one of `cells` / not in `shard`.
void load_resume(const std::string& path, const nlohmann::json& config, const std::vector<Cell>& cells,
                 const ShardSpec& shard, Results& results);

struct RunnerOptions {
  int threads = 1;
  double checkpoint_s = 0.0;  // > 0: call on_checkpoint at most this often while running
  bool quiet = false;
  // Non-empty (with checkpoint_s > 0): each running cell's planner may keep its progress in
  // this folder, written every checkpoint_s (progress_file_of); the tag tells sweeps apart.
  std::string progress_dir, progress_tag;
  // false (a sweep without --resume): progress files are written but never read.
  bool resume = true;
};

// The progress file of `cell` under `opt` (none when opt.progress_dir is empty or
// opt.checkpoint_s is 0): PROGRESS_DIR/<planner>.I<I>.h<h>.s<seed>.<tag>.json.
ProgressFile progress_file_of(const RunnerOptions& opt, const Cell& cell);
// A short tag of a sweep's config (a hash of its comparable_config), for progress_tag.
std::string progress_tag_of(const nlohmann::json& config);
// Removes the progress files (PATH and PATH.*) of the cells whose results are stored, once a
// document holding them is written; and the folder itself when it is left empty.
void remove_progress_files(const RunnerOptions& opt, const std::vector<Cell>& cells, const Results& results);

// Runs every cell whose slot is empty and that lies in `shard`, on `threads` threads.
// Stops picking cells when TerminationCondition::interrupt_flag() is set; a cell that
// was running then is discarded (the planner may have been cut short), so every
// stored result is a full one. Returns true when all selected cells are finished.
// The first exception of a worker is rethrown after every thread has stopped.
bool run_cells(const BenchConfig& c, const Channel& ch, const std::vector<Cell>& cells, const ShardSpec& shard,
               const RunnerOptions& opt, Results& results,
               const std::function<void(const Results&)>& on_checkpoint = {});

// The bench document of this process: make_document over the finished runs in cell
// order, plus "complete" (every selected cell finished), "shard" and "cells".
nlohmann::json sweep_document(const BenchConfig& c, const Channel& ch, const std::vector<double>& altitudes,
                              const std::vector<Cell>& cells, const ShardSpec& shard, const Results& results);

// Reads a JSON file; InputError "<flag> <path>: cannot be read / malformed JSON".
nlohmann::json read_json_file(const std::string& path, const std::string& flag);

// The first field where two configs differ, e.g. "config.sweep.seeds is 2 in the file but
// 3 in this sweep"; empty when they are equal. `where` names the root.
std::string config_difference(const nlohmann::json& mine, const nlohmann::json& theirs, const std::string& where,
                              const std::string& my_name, const std::string& their_name);

// The config part of a document as resume and merge compare it (without `build`).
nlohmann::json comparable_config(const nlohmann::json& config);

}  // namespace uavvlc
