#include "bench/lib/runner.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <regex>
#include <set>
#include <thread>
#include <unordered_map>

#include "bench/lib/report.hpp"
#include "env/errors.hpp"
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

nlohmann::json read_json_file(const std::string& path, const std::string& flag) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(flag + " " + path + ": cannot be read (a folder)");
  std::ifstream f(path);
  if (!f) throw InputError(flag + " " + path + ": cannot be read");
  try {
    return nlohmann::json::parse(f);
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
  if (comparable_config(doc["config"]) != comparable_config(config))
    throw InputError(where + ": config differs from this sweep's config (resume needs the same profile, preset, "
                             "env, planners, sweep and record_paths; compare its `config`)");
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t k = 0; k < cells.size(); ++k) index[cell_key(cells[k])] = k;
  results.resize(cells.size());
  const auto& runs = doc["runs"];
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string w = where + ": runs[" + std::to_string(i) + "]";
    const auto it = index.find(run_key(runs[i], w));
    if (it == index.end()) throw InputError(w + " is not a cell of this sweep");
    if (!in_shard(shard, it->second))
      throw InputError(w + " is not in --shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count));
    if (results[it->second]) throw InputError(w + " repeats an earlier run of the same cell");
    results[it->second] = runs[i];
  }
}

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
  auto& interrupted = TerminationCondition::interrupt_flag();

  std::mutex mu;  // guards results, done, first_error, stderr
  std::condition_variable cv;
  std::size_t done = 0;
  int running = 0;
  std::exception_ptr first_error;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};

  auto worker = [&]() {
    for (;;) {
      if (interrupted.load() || failed.load()) break;
      const std::size_t t = next.fetch_add(1);
      if (t >= todo.size()) break;
      const std::size_t k = todo[t];
      try {
        const RunRecord r = run_cell(c, ch, cells[k]);
        if (interrupted.load()) break;  // possibly cut short by stop(): discard
        nlohmann::json j = to_json(r, c.record_paths);
        std::lock_guard<std::mutex> lock(mu);
        results[k] = std::move(j);
        ++done;
        if (!opt.quiet)
          std::cerr << "[" << (already + done) << "/" << selected << "] " << r.cell.planner << " I=" << r.cell.gu_count
                    << " h=" << r.cell.altitude_m << " seed=" << r.cell.seed << ": " << r.replay.distance_m
                    << " m, served " << r.replay.served_count << "/" << r.cell.gu_count << ", " << r.plan_time_s
                    << " s\n";
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!first_error) first_error = std::current_exception();
        failed = true;
        break;
      }
    }
    std::lock_guard<std::mutex> lock(mu);
    --running;
    cv.notify_all();
  };

  const int n = std::max(1, std::min<int>(opt.threads, static_cast<int>(std::max<std::size_t>(todo.size(), 1))));
  std::vector<std::thread> pool;
  running = n;
  for (int i = 0; i < n; ++i) pool.emplace_back(worker);
  {
    std::unique_lock<std::mutex> lock(mu);
    auto last = std::chrono::steady_clock::now();
    while (running > 0) {
      if (opt.checkpoint_s > 0 && on_checkpoint) {
        cv.wait_for(lock, std::chrono::duration<double>(opt.checkpoint_s), [&] { return running == 0; });
        if (running > 0 && std::chrono::steady_clock::now() - last >= std::chrono::duration<double>(opt.checkpoint_s)) {
          const Results snapshot = results;  // write outside the lock
          lock.unlock();
          std::exception_ptr err;
          try {
            on_checkpoint(snapshot);
          } catch (...) {  // e.g. disk full: stop like a failed cell, never leave threads joinable
            err = std::current_exception();
          }
          lock.lock();
          if (err) {
            if (!first_error) first_error = err;
            failed = true;
          }
          last = std::chrono::steady_clock::now();
        }
      } else {
        cv.wait(lock, [&] { return running == 0; });
      }
    }
  }
  for (auto& t : pool) t.join();
  if (first_error) std::rethrow_exception(first_error);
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
