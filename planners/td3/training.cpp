#include "planners/td3/training.hpp"

#include <filesystem>
#include <fstream>

#include "util/checksum.hpp"
#include "util/errors.hpp"
#include "util/files.hpp"
#include "planners/td3/checkpoint.hpp"

namespace uavvlc::td3 {
namespace fs = std::filesystem;

void to_json(nlohmann::json& j, const Rollout& r) {
  j = {{"path", r.path}, {"served", r.served}, {"complete", r.complete}, {"distance_m", r.distance_m},
       {"slots", r.slots}};
}

void from_json(const nlohmann::json& j, Rollout& r) {
  j.at("path").get_to(r.path);
  j.at("served").get_to(r.served);
  j.at("complete").get_to(r.complete);
  j.at("distance_m").get_to(r.distance_m);
  j.at("slots").get_to(r.slots);
}

bool better(const Rollout& a, const Rollout& b) {
  if (a.served != b.served) return a.served > b.served;
  return a.distance_m < b.distance_m;
}

void LearningCurve::add_episode(int ep, const EpisodeStats& st, int length, int served_count) {
  returns.push_back(st.ret);
  lengths.push_back(length);
  episode.push_back(ep);
  episode_return.push_back(st.ret);
  episode_length.push_back(length);
  served.push_back(served_count);
  critic_loss.push_back(st.updates > 0 ? st.critic_loss_sum / st.updates : 0.0);
  q_mean.push_back(st.updates > 0 ? st.q_sum / st.updates : 0.0);
  critic_grad_norm.push_back(st.updates > 0 ? st.grad_norm_sum / st.updates : 0.0);
}

void LearningCurve::add_eval(int ep, const Rollout& r) {
  greedy_eval.push_back({{"episode", ep}, {"distance_m", r.distance_m}, {"served", r.served}, {"complete", r.complete}});
  if (r.complete && first_served_all < 0) first_served_all = ep;
}

void to_json(nlohmann::json& j, const LearningCurve& c) {
  j = {{"episode", c.episode},         {"episode_return", c.episode_return},
       {"episode_length", c.episode_length}, {"served", c.served},
       {"critic_loss", c.critic_loss}, {"q_mean", c.q_mean},
       {"critic_grad_norm", c.critic_grad_norm}, {"greedy_eval", c.greedy_eval},
       {"first_served_all", c.first_served_all}};
}

void from_json(const nlohmann::json& j, LearningCurve& c) {
  LearningCurve r;
  for (auto [key, field] : {std::pair{"episode", &r.episode}, {"episode_return", &r.episode_return},
                            {"episode_length", &r.episode_length}, {"served", &r.served},
                            {"critic_loss", &r.critic_loss}, {"q_mean", &r.q_mean},
                            {"critic_grad_norm", &r.critic_grad_norm}, {"greedy_eval", &r.greedy_eval}}) {
    *field = j.at(key);
    if (!field->is_array()) throw InputError(std::string("learning curve: ") + key + " is not an array");
  }
  const std::size_t n = r.episode.size();
  for (const auto* a : {&r.episode_return, &r.episode_length, &r.served, &r.critic_loss, &r.q_mean, &r.critic_grad_norm})
    if (a->size() != n) throw InputError("learning curve: its per-episode arrays differ in length");
  r.returns = r.episode_return.get<std::vector<double>>();
  r.lengths = r.episode_length.get<std::vector<int>>();
  j.at("first_served_all").get_to(r.first_served_all);
  c = std::move(r);
}

void Snapshot::offer(const Mlp& a, const Rollout& r, int ep) {
  if (have && !better(r, rollout)) return;
  actor = a;
  rollout = r;
  episode = ep;
  have = true;
}

namespace {

constexpr const char* kFormat = "uavvlc.td3-progress";
// Version 2 carries `checksum`: FNV-1a of the document without it, as written (dump() is
// canonical: sorted keys, shortest round-trip numbers), so any changed byte is refused.
constexpr int kVersion = 2;

// A network's weights, layer by layer, each matrix column-major.
nlohmann::json weights_json(const Mlp& m) {
  nlohmann::json layers = nlohmann::json::array();
  for (int k = 0; k < m.layers(); ++k) {
    const MatF& W = m.W()[k];
    const VecF& b = m.b()[k];
    layers.push_back({{"W", std::vector<float>(W.data(), W.data() + W.size())},
                      {"b", std::vector<float>(b.data(), b.data() + b.size())}});
  }
  return layers;
}

// Into `m`, which has the network's shape already.
void restore_weights(const nlohmann::json& j, Mlp& m) {
  if (!j.is_array() || static_cast<int>(j.size()) != m.layers())
    throw InputError("the snapshot's actor has another number of layers than this planner's");
  for (int k = 0; k < m.layers(); ++k) {
    const auto W = j[k].at("W").get<std::vector<float>>(), b = j[k].at("b").get<std::vector<float>>();
    if (static_cast<Eigen::Index>(W.size()) != m.W()[k].size() || static_cast<Eigen::Index>(b.size()) != m.b()[k].size())
      throw InputError("the snapshot's actor has other layer widths than this planner's");
    std::copy(W.begin(), W.end(), m.W()[k].data());
    std::copy(b.begin(), b.end(), m.b()[k].data());
  }
}

fs::path folder_of(const std::string& path) {
  const fs::path p(path);
  return p.has_parent_path() ? p.parent_path() : fs::path(".");
}

// The agent files of `path` other than `keep`: earlier saves, and any a stopped save left.
void remove_other_agent_files(const std::string& path, const std::string& keep) {
  const std::string prefix = fs::path(path).filename().string() + ".agent.";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder_of(path), ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) == 0 && name != keep) fs::remove(e.path(), ec);
  }
}

}  // namespace

void save_progress(TrainingState& st, const std::string& path, const nlohmann::json& fingerprint) {
  const std::string agent_name = fs::path(path).filename().string() + ".agent." + std::to_string(st.episode);
  std::error_code ec;
  fs::create_directories(folder_of(path), ec);  // the caller names the folder; the first save makes it
  save_checkpoint(st.agent, (folder_of(path) / agent_name).string(), true);
  nlohmann::json j = {{"format", kFormat},
                            {"version", kVersion},
                            {"fingerprint", fingerprint},
                            {"episode", st.episode},
                            {"transitions", st.transitions},
                            {"elapsed_s", st.elapsed_s},
                            {"explore_rng", st.explore.state()},
                            {"curve", st.curve},
                            {"best", {{"have", st.best.have}, {"episode", st.best.episode},
                                      {"rollout", st.best.rollout}, {"actor", weights_json(st.best.actor)}}},
                            {"agent_file", agent_name}};
  j["checksum"] = fnv1a64_hex(j.dump());
  write_file_atomic(path, j.dump() + "\n", "progress file");
  remove_other_agent_files(path, agent_name);
}

namespace {

// A TrainingState but its agent.
struct Progress {
  Rng explore;
  LearningCurve curve;
  Snapshot best;
  long long transitions = 0;
  int episode = 0;
  double elapsed_s = 0.0;
};

// The JSON part of a progress file, parsed and checked, into `out`; returns the agent file's path.
std::string read_progress_json(const std::string& path, const std::string& text, const nlohmann::json& fingerprint,
                               Progress& out) {
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError("malformed JSON");
  if (j.value("format", "") != kFormat || j.value("version", 0) != kVersion)
    throw InputError(std::string("not a ") + kFormat + " file of version " + std::to_string(kVersion));
  const nlohmann::json stored = j["checksum"];
  j.erase("checksum");
  if (!stored.is_string() || stored.get<std::string>() != fnv1a64_hex(j.dump()))
    throw InputError("checksum mismatch: the file is damaged");
  if (j.at("fingerprint") != fingerprint) {
    const auto& theirs = j.at("fingerprint");
    std::string what = "planner, parameters, scenario or seed differ";
    for (const char* k : {"context", "planner", "params", "scenario", "seed"})
      if (!theirs.is_object() || theirs.value(k, nlohmann::json()) != fingerprint.value(k, nlohmann::json())) {
        what = std::string(k) == "context" ? "written by a sweep of another config" : std::string("its ") + k + " differs";
        break;
      }
    throw InputError("written for another run (" + what + ")");
  }
  j.at("episode").get_to(out.episode);
  j.at("transitions").get_to(out.transitions);
  j.at("elapsed_s").get_to(out.elapsed_s);
  out.explore.set_state(j.at("explore_rng").get<std::array<std::uint64_t, 4>>());
  j.at("curve").get_to(out.curve);
  if (out.episode < 0 || out.transitions < 0 || static_cast<int>(out.curve.episode.size()) != out.episode)
    throw InputError("its episode count and learning curve disagree");
  const auto& best = j.at("best");
  best.at("have").get_to(out.best.have);
  best.at("episode").get_to(out.best.episode);
  best.at("rollout").get_to(out.best.rollout);
  restore_weights(best.at("actor"), out.best.actor);
  const std::string agent = j.at("agent_file").get<std::string>();
  if (fs::path(agent).filename().string() != agent) throw InputError("agent_file must name a file beside it");
  return (folder_of(path) / agent).string();
}

}  // namespace

bool load_progress(TrainingState& st, const std::string& path, const nlohmann::json& fingerprint) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return false;
  Progress r{st.explore, {}, {st.best.actor, {}, 0, false}};
  std::string agent_file;
  const std::string text = read_text_capped(path, "progress file");  // util/files.hpp: bounded, named
  try {
    agent_file = read_progress_json(path, text, fingerprint, r);
  } catch (const nlohmann::json::exception& e) {
    throw InputError("progress file " + path + ": damaged (" + e.what() + "); delete it to train afresh");
  } catch (const InputError& e) {
    throw InputError("progress file " + path + ": " + e.what() + "; delete it to train afresh");
  }
  load_checkpoint(st.agent, agent_file, true);  // InputError naming the file; the agent unchanged then
  st.explore = r.explore;
  st.curve = std::move(r.curve);
  st.best = std::move(r.best);
  st.transitions = r.transitions;
  st.episode = r.episode;
  st.elapsed_s = r.elapsed_s;
  return true;
}

// Greedy roll-out of `actor` (no noise) until completion or the step cap.
Rollout greedy_rollout(const Mlp& actor, PheromoneEnv& env) {
  MlpWorkspace ws;
  actor.prepare(ws, 1);
  VecF s, s2;
  env.reset(s);
  Rollout r;
  r.path.push_back(env.mission().position());
  bool done = env.mission().complete();
  while (!done) {
    ws.act[0].col(0) = s;
    const VecF a = actor.forward(ws).col(0);
    const EnvStep st = env.step(a, s2);
    r.path.push_back(env.mission().position());
    s.swap(s2);
    done = st.terminal || st.truncated;
  }
  r.served = env.mission().served_count();
  r.complete = env.mission().complete();
  r.distance_m = env.mission().distance();
  r.slots = env.mission().slots();
  return r;
}


}  // namespace uavvlc::td3
