#include "bench/lib/merge.hpp"

#include <map>

#include "bench/lib/config.hpp"
#include "bench/lib/platform.hpp"
#include "bench/lib/report.hpp"
#include "bench/lib/runner.hpp"
#include "bench/lib/sweep.hpp"
#include "env/channel.hpp"
#include "util/errors.hpp"

namespace uavvlc {

namespace {

// Checks that `docs` are the complete shards 1..N of one sweep (same config, each shard
// once, every run naming its cell); InputError naming the file otherwise.
void check_shards(const std::vector<nlohmann::json>& docs, const std::vector<std::string>& names) {
  std::map<int, std::string> seen;  // shard index -> file
  int count = 0;
  for (std::size_t i = 0; i < docs.size(); ++i) {
    const auto& d = docs[i];
    const std::string& n = names[i];
    if (!d.is_object() || d.value("schema", "") != kSchema || !d.contains("config") || !d["config"].is_object() ||
        !d.contains("runs") || !d["runs"].is_array())
      throw InputError("merge: " + n + " is not a bench_all document (schema " + std::string(kSchema) + ")");
    if (!d.contains("complete") || d["complete"] != true)
      throw InputError("merge: " + n + " is incomplete (interrupted): finish it first with --resume " + n);
    const std::string diff =
        config_difference(comparable_config(docs[0]["config"]), comparable_config(d["config"]), "config",
                          names[0], n);
    if (!diff.empty())
      throw InputError("merge: " + n + " has a different config from " + names[0] + ": not shards of one sweep (" +
                       diff + ")");
    const auto& s = d.contains("shard") ? d["shard"] : nlohmann::json();
    const int k = s.is_object() ? s.value("index", 0) : 1, c = s.is_object() ? s.value("count", 0) : 1;
    if (c < 1 || k < 1 || k > c) throw InputError("merge: " + n + ": shard must be {index K, count N}, 1 <= K <= N");
    if (i == 0) count = c;
    if (c != count)
      throw InputError("merge: " + n + " is shard " + std::to_string(k) + "/" + std::to_string(c) + " but " + names[0] +
                       " is of " + std::to_string(count) + " shards");
    if (seen.count(k))
      throw InputError("merge: " + n + " and " + seen[k] + " are both shard " + std::to_string(k) + "/" +
                       std::to_string(c));
    seen[k] = n;
  }
  for (std::size_t i = 0; i < docs.size(); ++i)  // every run names its cell
    for (std::size_t r = 0; r < docs[i]["runs"].size(); ++r)
      check_run_fields(docs[i]["runs"][r], "merge: " + names[i] + ": runs[" + std::to_string(r) + "]");
  for (int k = 1; k <= count; ++k)
    if (!seen.count(k))
      throw InputError("merge: shard " + std::to_string(k) + "/" + std::to_string(count) + " is missing");
}

// Every shard's runs put in the place of their cell; each cell filled exactly once.
Results place_runs(const std::vector<nlohmann::json>& docs, const std::vector<std::string>& names,
                   const std::vector<Cell>& cells) {
  std::map<std::string, std::size_t> index;
  for (std::size_t k = 0; k < cells.size(); ++k) index[cell_key(cells[k])] = k;
  Results results(cells.size());
  for (std::size_t i = 0; i < docs.size(); ++i) {
    const auto& runs = docs[i]["runs"];
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const std::string w = "merge: " + names[i] + ": runs[" + std::to_string(r) + "]";
      const auto it = index.find(run_key(runs[r], w));
      if (it == index.end()) throw InputError(w + " is not a cell of the sweep its config describes");
      if (results[it->second]) throw InputError(w + " repeats a run already given by another shard");
      results[it->second] = runs[r];
    }
  }
  for (std::size_t k = 0; k < cells.size(); ++k)
    if (!results[k]) throw InputError("merge: cell " + cell_key(cells[k]) + " is in no shard");
  return results;
}

// The code that made a shard: its provenance's identity, or for a document written before
// provenance existed, its config.build alone.
nlohmann::json shard_identity(const nlohmann::json& doc) {
  nlohmann::json id = provenance_identity(doc);
  if (!id.is_null()) return id;
  return {{"config.build", doc["config"].value("build", nlohmann::json())}};
}

// The first field in which two identities differ, "commit: a vs b", for the refusal message.
std::string identity_difference(const nlohmann::json& a, const nlohmann::json& b) {
  for (const auto& [k, v] : a.items())
    if (!b.contains(k) || b[k] != v) return k + ": " + v.dump() + " vs " + (b.contains(k) ? b[k].dump() : "none");
  for (const auto& [k, v] : b.items())
    if (!a.contains(k)) return k + ": none vs " + v.dump();
  return "";
}

// The merged document's provenance: that of the shards when one build made them all (else the
// merging binary's, marked mixed_builds), with every shard's own provenance kept in `shards`.
nlohmann::json merged_provenance(const std::vector<nlohmann::json>& docs, const std::vector<std::string>& names,
                                 bool allow_mixed) {
  bool mixed = false;
  for (std::size_t i = 1; i < docs.size(); ++i) {
    const std::string d = identity_difference(shard_identity(docs[0]), shard_identity(docs[i]));
    if (d.empty()) continue;
    if (!allow_mixed)
      throw InputError("merge: " + names[i] + " was made by a different build from " + names[0] + " (provenance " + d +
                       "); --allow-mixed-builds merges them anyway and keeps each shard's provenance");
    mixed = true;
  }
  const nlohmann::json here = provenance_json("bench_all merge");
  const bool have = docs[0].contains("provenance") && docs[0]["provenance"].is_object();
  nlohmann::json out = (!mixed && have) ? docs[0]["provenance"] : here;
  if (!have && !mixed) {  // shards older than provenance: their commit is not known
    out["commit"] = "unknown";
    out["dirty"] = "unknown";
    out["build"] = docs[0]["config"].value("build", nlohmann::json());
  }
  out.erase("shards");
  out["mixed_builds"] = mixed;
  out["merged_by"] = here;
  nlohmann::json shards = nlohmann::json::array();
  for (std::size_t i = 0; i < docs.size(); ++i)
    shards.push_back({{"file", names[i]},
                      {"shard", docs[i].value("shard", nlohmann::json())},
                      {"provenance", docs[i].value("provenance", nlohmann::json())}});
  out["shards"] = shards;
  return out;
}

}  // namespace

nlohmann::json merge_documents(const std::vector<nlohmann::json>& docs, const std::vector<std::string>& names,
                               bool allow_mixed_builds) {
  if (docs.empty()) throw InputError("merge: needs at least one shard document");
  check_shards(docs, names);
  const nlohmann::json provenance = merged_provenance(docs, names, allow_mixed_builds);  // before any work
  // Rebuild the sweep from the shared config, exactly as bench_all --config does.
  BenchConfig cfg;
  merge_config(cfg, docs[0]["config"]);
  finalize(cfg);
  const Channel ch(cfg.env);
  const auto alts = resolve_altitudes(cfg, ch);
  const auto cells = make_cells(cfg, alts);
  const Results results = place_runs(docs, names, cells);

  nlohmann::json doc = sweep_document(cfg, ch, alts, cells, ShardSpec{}, results);
  // The shards' build, not the merging binary's: the numbers come from there.
  if (docs[0]["config"].contains("build")) doc["config"]["build"] = docs[0]["config"]["build"];
  doc["provenance"] = provenance;
  return doc;
}

}  // namespace uavvlc
