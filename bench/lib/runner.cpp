#include "bench/lib/runner.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <regex>
#include <set>
#include <sstream>
#include <thread>
#include <unordered_map>

#include "bench/lib/report.hpp"
#include "bench/lib/run_check.hpp"
#include "util/errors.hpp"
#include "util/files.hpp"
#include "planners/planner.hpp"

namespace uavvlc {

ShardSpec parse_shard(const std::string& text) {
  static const std::regex form("([0-9]{1,6})/([0-9]{1,6})");
  std::smatch m;
  if (!std::regex_match(text, m, form))
    throw InputError("--shard " + text + ": must be K/N with integers 1 <= K <= N, e.g. 2/8");
  ShardSpec s;
  s.index = std::stoi(m[1].str());
  s.count = std::stoi(m[2].str());
  s.active = true;
  if (s.count < 1 || s.index < 1 || s.index > s.count)
    throw InputError("--shard " + text + ": must be K/N with integers 1 <= K <= N, e.g. 2/8");
  return s;
}

bool in_shard(const ShardSpec& s, std::size_t cell_index) {
  return !s.active || cell_index % static_cast<std::size_t>(s.count) == static_cast<std::size_t>(s.index - 1);
}

nlohmann::json to_json(const ShardSpec& s) {
  if (!s.active) return nullptr;
  return {{"index", s.index}, {"count", s.count}};
}

std::string cell_key(const Cell& c) { return nlohmann::json({c.planner, c.gu_count, c.altitude_m, c.seed}).dump(); }

std::string run_key(const nlohmann::json& run, const std::string& where) {
  if (!run.is_object() || !run.contains("planner") || !run["planner"].is_string() || !run.contains("gu_count") ||
      !run["gu_count"].is_number_integer() || !run.contains("altitude_m") || !run["altitude_m"].is_number() ||
      !run.contains("seed") || !run["seed"].is_number_integer())
    throw InputError(where + ": must be a run object with planner, gu_count, altitude_m and seed");
  return nlohmann::json({run["planner"], run["gu_count"], run["altitude_m"].get<double>(), run["seed"]}).dump();
}

void check_run_fields(const nlohmann::json& run, const std::string& where) {
  (void)run_key(run, where);
  check_run(run, where);  // bench/lib/run_check.hpp: every field a summary could read
}

bool is_timing_key(const std::string& k) {
  return k.size() > 2 && k.compare(k.size() - 2, 2, "_s") == 0 && k.find("time") != std::string::npos;
}

nlohmann::json strip_timings(const nlohmann::json& j) {
  if (j.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& x : j) out.push_back(strip_timings(x));
    return out;
  }
  if (!j.is_object()) return j;
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [k, v] : j.items()) {
    if (is_timing_key(k)) continue;
    out[k] = strip_timings(v);
  }
  return out;
}

nlohmann::json comparable_config(const nlohmann::json& config) {
  nlohmann::json c = config;
  if (c.is_object()) c.erase("build");
  return c;
}

std::string config_difference(const nlohmann::json& mine, const nlohmann::json& theirs, const std::string& where,
                              const std::string& my_name, const std::string& their_name) {
  if (mine.is_object() && theirs.is_object()) {
    for (const auto& [k, v] : mine.items()) {
      if (!theirs.contains(k)) return where + "." + k + " is missing in " + their_name;
      if (auto d = config_difference(v, theirs.at(k), where + "." + k, my_name, their_name); !d.empty()) return d;
    }
    for (const auto& [k, v] : theirs.items())
      if (!mine.contains(k)) return where + "." + k + " is in " + their_name + " but not in " + my_name;
    return "";
  }
  if (mine == theirs) return "";
  auto shorten = [](const nlohmann::json& j) {
    std::string t = j.dump();
    return t.size() > 80 ? t.substr(0, 77) + "..." : t;
  };
  return where + " is " + shorten(theirs) + " in " + their_name + " but " + shorten(mine) + " in " + my_name;
}

// Documents the suite reads stay shallow: copies, comparisons and the writer recurse once per
// level, so a crafted file nested thousands deep would overflow the stack (a bench document
// is about 6 levels deep).
constexpr int kMaxJsonDepth = 64;

nlohmann::json read_json_file(const std::string& path, const std::string& flag) {
  const std::string text = read_text_capped(path, flag);  // util/files.hpp: bounded, plain or gzip
  const auto shallow = [&](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
    if (depth > kMaxJsonDepth)
      throw InputError(flag + " " + path + ": nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    return true;
  };
  try {
    return nlohmann::json::parse(text, shallow);
  } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range for 1e999
    throw InputError(flag + " " + path + ": malformed JSON: " + e.what());
  }
}

void load_resume(const std::string& path, const nlohmann::json& config, const std::vector<Cell>& cells,
                 const ShardSpec& shard, Results& results) {
  const std::string where = "--resume " + path;
  const nlohmann::json doc = read_json_file(path, "--resume");
  if (!doc.is_object() || doc.value("schema", "") != kSchema || !doc.contains("runs") || !doc["runs"].is_array() ||
      !doc.contains("config"))
    throw InputError(where + ": is not a bench_all document (schema " + std::string(kSchema) + " with config, runs)");
  const std::string diff = config_difference(comparable_config(config), comparable_config(doc["config"]), "config",
                                            "this sweep", "the file");
  if (!diff.empty())
    throw InputError(where + ": was written by another sweep: " + diff +
                     " (resume needs the same profile, preset, env, planners, sweep and record_paths)");
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t k = 0; k < cells.size(); ++k) index[cell_key(cells[k])] = k;
  results.resize(cells.size());
  const auto& runs = doc["runs"];
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string w = where + ": runs[" + std::to_string(i) + "]";
    check_run_fields(runs[i], w);
    const auto it = index.find(run_key(runs[i], w));
    if (it == index.end()) throw InputError(w + " is not a cell of this sweep");
    if (!in_shard(shard, it->second))
      throw InputError(w + " is not in --shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count));
    if (results[it->second]) throw InputError(w + " repeats an earlier run of the same cell");
    results[it->second] = runs[i];
  }
}

ProgressFile progress_file_of(const RunnerOptions& opt, const Cell& cell) {
  if (opt.progress_dir.empty() || !(opt.checkpoint_s > 0)) return {};
  std::ostringstream name;
  name << cell.planner << ".I" << cell.gu_count << ".h" << nlohmann::json(cell.altitude_m).dump() << ".s" << cell.seed
       << "." << opt.progress_tag << ".json";
  return {(std::filesystem::path(opt.progress_dir) / name.str()).string(), opt.checkpoint_s, opt.resume,
          opt.progress_tag};
}

std::string progress_tag_of(const nlohmann::json& config) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a, 64 bit
  for (const unsigned char ch : comparable_config(config).dump()) h = (h ^ ch) * 1099511628211ULL;
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(h));
  return text;
}

void remove_progress_files(const RunnerOptions& opt, const std::vector<Cell>& cells, const Results& results) {
  namespace fs = std::filesystem;
  if (opt.progress_dir.empty()) return;
  std::error_code ec;
  if (!fs::is_directory(opt.progress_dir, ec)) return;
  std::set<std::string> done;
  for (std::size_t k = 0; k < cells.size() && k < results.size(); ++k)
    if (results[k]) done.insert(fs::path(progress_file_of(opt, cells[k]).path).filename().string());
  for (const auto& e : fs::directory_iterator(opt.progress_dir, ec)) {
    const std::string name = e.path().filename().string();
    const auto json_end = name.find(".json");
    if (json_end != std::string::npos && done.count(name.substr(0, json_end + 5))) fs::remove(e.path(), ec);
  }
  fs::remove(opt.progress_dir, ec);  // only if empty: another sweep's files stay
}

namespace {

// "[k/n] planner I=.. h=13.00 seed=..: ..." with the altitude as the tables print it.
void print_progress(std::size_t k, std::size_t n, const RunRecord& r) {
  std::ostringstream o;
  o << "[" << k << "/" << n << "] " << r.cell.planner << " I=" << r.cell.gu_count << " h=" << std::fixed
    << std::setprecision(2) << r.cell.altitude_m << " seed=" << r.cell.seed << ": " << std::setprecision(1)
    << r.replay.distance_m << " m, served " << r.replay.served_count << "/" << r.cell.gu_count << ", "
    << std::setprecision(2) << r.plan_time_s << " s\n";
  std::cerr << o.str();
}

/// The worker pool of run_cells: threads take cells from `todo` in order and place each
/// result by its cell index; the calling thread waits, writing checkpoints on a timer.
class CellPool {
 public:
  CellPool(const BenchConfig& c, const Channel& ch, const std::vector<Cell>& cells, const RunnerOptions& opt,
           Results& results, std::vector<std::size_t> todo, std::size_t already, std::size_t selected)
      : c_(c), ch_(ch), cells_(cells), opt_(opt), results_(results), todo_(std::move(todo)), already_(already),
        selected_(selected) {}

  void run(const std::function<void(const Results&)>& on_checkpoint) {
    const int n = std::max(1, std::min<int>(opt_.threads, static_cast<int>(std::max<std::size_t>(todo_.size(), 1))));
    running_ = n;
    std::vector<std::thread> pool;
    for (int i = 0; i < n; ++i) pool.emplace_back([this] { work(); });
    wait_and_checkpoint(on_checkpoint);
    for (auto& t : pool) t.join();
    if (first_error_) std::rethrow_exception(first_error_);
  }

 private:
  void work() {
    auto& interrupted = TerminationCondition::interrupt_flag();
    for (;;) {
      if (interrupted.load() || failed_.load()) break;
      const std::size_t t = next_.fetch_add(1);
      if (t >= todo_.size()) break;
      const std::size_t k = todo_[t];
      try {
        const RunRecord r = run_cell(c_, ch_, cells_[k], progress_file_of(opt_, cells_[k]));
        if (interrupted.load()) break;  // possibly cut short by stop(): discard
        nlohmann::json j = to_json(r, c_.record_paths);
        const std::lock_guard<std::mutex> lock(mu_);
        results_[k] = std::move(j);
        ++done_;
        if (!opt_.quiet) print_progress(already_ + done_, selected_, r);
      } catch (...) {
        fail(std::current_exception());
        break;
      }
    }
    const std::lock_guard<std::mutex> lock(mu_);
    --running_;
    cv_.notify_all();
  }

  void fail(std::exception_ptr e) {  // callers must not hold mu_
    const std::lock_guard<std::mutex> lock(mu_);
    if (!first_error_) first_error_ = e;
    failed_ = true;
  }

  // Waits in slices of at most 0.5 s, timed in double seconds: a huge --checkpoint
  // must neither overflow the clock's integer ticks nor keep Ctrl-C waiting.
  void wait_and_checkpoint(const std::function<void(const Results&)>& on_checkpoint) {
    using seconds = std::chrono::duration<double>;
    const bool timed = opt_.checkpoint_s > 0 && on_checkpoint;
    std::unique_lock<std::mutex> lock(mu_);
    auto last = std::chrono::steady_clock::now();
    while (running_ > 0) {
      cv_.wait_for(lock, std::chrono::milliseconds(500), [&] { return running_ == 0; });
      if (running_ == 0 || !timed) continue;
      if (seconds(std::chrono::steady_clock::now() - last).count() < opt_.checkpoint_s) continue;
      const Results snapshot = results_;  // written outside the lock
      lock.unlock();
      try {
        on_checkpoint(snapshot);
      } catch (...) {  // e.g. disk full: stop like a failed cell, never leave threads joinable
        fail(std::current_exception());
      }
      lock.lock();
      last = std::chrono::steady_clock::now();
    }
  }

  const BenchConfig& c_;
  const Channel& ch_;
  const std::vector<Cell>& cells_;
  const RunnerOptions& opt_;
  Results& results_;
  const std::vector<std::size_t> todo_;
  const std::size_t already_, selected_;
  std::mutex mu_;  // guards results_, done_, running_, first_error_, stderr
  std::condition_variable cv_;
  std::size_t done_ = 0;
  int running_ = 0;
  std::exception_ptr first_error_;
  std::atomic<std::size_t> next_{0};
  std::atomic<bool> failed_{false};
};

}  // namespace

bool run_cells(const BenchConfig& c, const Channel& ch, const std::vector<Cell>& cells, const ShardSpec& shard,
               const RunnerOptions& opt, Results& results,
               const std::function<void(const Results&)>& on_checkpoint) {
  results.resize(cells.size());
  std::vector<std::size_t> todo;
  std::size_t selected = 0;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (!in_shard(shard, k)) continue;
    ++selected;
    if (!results[k]) todo.push_back(k);
  }
  const std::size_t already = selected - todo.size();
  CellPool(c, ch, cells, opt, results, std::move(todo), already, selected).run(on_checkpoint);
  for (std::size_t k = 0; k < cells.size(); ++k)
    if (in_shard(shard, k) && !results[k]) return false;
  return true;
}

nlohmann::json sweep_document(const BenchConfig& c, const Channel& ch, const std::vector<double>& altitudes,
                              const std::vector<Cell>& cells, const ShardSpec& shard, const Results& results) {
  nlohmann::json runs = nlohmann::json::array();
  std::size_t selected = 0;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (!in_shard(shard, k)) continue;
    ++selected;
    if (k < results.size() && results[k]) runs.push_back(*results[k]);
  }
  nlohmann::json doc = make_document(c, ch, altitudes, runs);
  doc["complete"] = runs.size() == selected;
  doc["shard"] = to_json(shard);
  doc["cells"] = {{"sweep", cells.size()}, {"selected", selected}, {"finished", runs.size()}};
  return doc;
}

}  // namespace uavvlc
