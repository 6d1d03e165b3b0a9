// The td3 planners end to end on small budgets: the path starts at the start, the
// replay agrees with what the planner reports, same seed same path, bad params named.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "env/channel.hpp"
#include "util/errors.hpp"
#include "env/mission.hpp"
#include "planners/registry.hpp"
#include "planners/td3/td3_planner.hpp"

using namespace uavvlc;
using ::testing::AllOf;

namespace {
nlohmann::json small_budget() {
  return {{"episodes", 12}, {"step_cap", 150}, {"learning_starts", 300}, {"warmup", 300}, {"batch", 64}, {"hidden", "32,32"},
          {"eval_every", 4}, {"progress", false}};
}
}  // namespace

TEST(Td3Planner, ReplayAgreesAndSameSeedSamePath) {
  const Channel ch(preset("paper-calibrated"));
  const Scenario sc = make_scenario(ch, 5, ch.optimal_altitude(), 3);
  for (const char* name : {"td3", "td3-plain", "td3-large"}) {
    auto p = make_planner(name);
    p->set_params(small_budget());
    const auto a = p->solve(sc, 7, TerminationCondition());
    const auto b = p->solve(sc, 7, TerminationCondition());
    ASSERT_FALSE(a.path.empty());
    EXPECT_EQ(a.path.front(), sc.start);
    EXPECT_EQ(a.path, b.path) << name;
    const auto r = replay(sc, a.path);
    EXPECT_EQ(r.served_count, a.info.at("greedy_served").get<int>()) << name;
    EXPECT_EQ(r.served_all, a.info.at("greedy_complete").get<bool>()) << name;
    EXPECT_EQ(a.status == PlanStatus::exact, r.served_all);
    const auto& lc = a.info.at("learning_curve");
    EXPECT_EQ(lc.at("episode_return").size(), 12u);
    ASSERT_EQ(lc.at("episode").size(), 12u);  // tools/plot_figures.py reads episode + episode_return
    EXPECT_EQ(lc.at("episode").front().get<int>(), 1);
    EXPECT_EQ(lc.at("episode").back().get<int>(), 12);
    EXPECT_EQ(lc.at("greedy_eval").size(), 3u);
    ASSERT_EQ(lc.at("q_mean").size(), 12u) << name;  // one mean Q1 per episode, 0 before the first update
    EXPECT_NE(lc.at("q_mean").back().get<double>(), 0.0) << name;
    EXPECT_TRUE(std::isfinite(lc.at("q_mean").back().get<double>())) << name;
    EXPECT_GT(a.info.at("updates").get<int>(), 0);
    EXPECT_GE(a.info.at("train_time_s").get<double>(), 0.0);
    EXPECT_TRUE(a.info.contains("convergence_episode"));
  }
}

// The non-default training options: the printed Eq. (6) (level), clipped heading
// noise, the compressed noise schedule, and exploring starts. Training may start
// anywhere, but the planned roll-out starts at the scenario's start.
TEST(Td3Planner, AlternativeTrainingOptionsStillPlanFromTheStart) {
  const Channel ch(preset("paper-calibrated"));
  const Scenario sc = make_scenario(ch, 5, ch.optimal_altitude(), 3);
  auto p = make_planner("td3");
  auto cfg = small_budget();
  cfg.update({{"reward_form", "level"}, {"heading_noise", "clip"}, {"expl_schedule", "budget"},
              {"random_start", 1.0}, {"warmup", 0}});
  p->set_params(cfg);
  const auto a = p->solve(sc, 5, TerminationCondition());
  const auto b = p->solve(sc, 5, TerminationCondition());
  ASSERT_FALSE(a.path.empty());
  EXPECT_EQ(a.path.front(), sc.start);
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(replay(sc, a.path).served_count, a.info.at("greedy_served").get<int>());
}

// td3, td3-plain, td3-large differ only in the extra reward: rho (kappa_con) and the
// guide beyond the reception radius; the original reward has neither.
TEST(Td3Planner, VariantsDifferOnlyInTheExtraReward) {
  auto td3 = make_planner("td3"), plain = make_planner("td3-plain"), large = make_planner("td3-large");
  const double suitable = td3->params().at("rho").get<double>();
  EXPECT_EQ(plain->params().at("rho").get<double>(), 0.0);
  EXPECT_EQ(plain->params().at("rho_guide").get<double>(), 0.0);
  EXPECT_GT(suitable, 0.0);
  EXPECT_GT(large->params().at("rho").get<double>(), 5 * suitable);
  EXPECT_GT(td3->params().at("rho_guide").get<double>(), 0.0);
  EXPECT_EQ(large->params().at("rho_guide"), td3->params().at("rho_guide"));
  auto a = td3->params(), b = plain->params(), c = large->params();
  for (auto* j : {&a, &b, &c}) {
    j->erase("rho");
    j->erase("rho_guide");
  }
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
}

// td3-paper: the paper as printed wherever it is specific, with td3's suitable rho.
TEST(Td3Planner, PaperVariantTurnsEveryDeviationOff) {
  const auto paper = make_planner("td3-paper")->params(), td3 = make_planner("td3")->params();
  EXPECT_EQ(paper.at("rho"), td3.at("rho"));
  EXPECT_EQ(paper.at("action"), "angle");
  EXPECT_EQ(paper.at("nearest_k"), 0);
  EXPECT_EQ(paper.at("rho_guide").get<double>(), 0.0);
  EXPECT_EQ(paper.at("random_start").get<double>(), 0.0);
  EXPECT_EQ(paper.at("expl_noise").get<double>(), 0.6);
  EXPECT_EQ(paper.at("reward_form"), "level");
  EXPECT_EQ(paper.at("warmup"), 0);
  EXPECT_EQ(paper.at("episodes"), td3.at("episodes"));
}

// The paper's encodings (angle action, state without GU features, no guide, no
// exploring starts, noise 0.6) and the defaults both plan from the start,
// deterministically, with the state size reported.
TEST(Td3Planner, PaperEncodingAndDefaultEncodingPlan) {
  const Channel ch(preset("paper-calibrated"));
  const Scenario sc = make_scenario(ch, 5, ch.optimal_altitude(), 2);
  const nlohmann::json paper{{"action", "angle"}, {"nearest_k", 0}, {"rho_guide", 0.0}, {"random_start", 0.0},
                             {"expl_noise", 0.6}};
  for (const nlohmann::json& enc : {paper, nlohmann::json::object()}) {
    auto p = make_planner("td3");
    auto cfg = small_budget();
    cfg.update(enc);
    p->set_params(cfg);
    const int k = p->params().at("nearest_k").get<int>();
    const auto a = p->solve(sc, 3, TerminationCondition());
    const auto b = p->solve(sc, 3, TerminationCondition());
    ASSERT_FALSE(a.path.empty());
    EXPECT_EQ(a.path.front(), sc.start);
    EXPECT_EQ(a.path, b.path) << enc.dump();
    EXPECT_EQ(a.info.at("state_dim").get<int>(), 2 * 5 + 3 + 3 * k) << enc.dump();
    EXPECT_EQ(replay(sc, a.path).served_count, a.info.at("greedy_served").get<int>());
  }
}

TEST(Td3Planner, UpdatesPerStepNStepAndGradClipAreLeversThatChangeTraining) {
  const Channel ch(preset("paper-calibrated"));
  const Scenario sc = make_scenario(ch, 5, ch.optimal_altitude(), 3);
  auto run = [&](const nlohmann::json& extra) {
    auto p = make_planner("td3");
    auto params = small_budget();
    params.update(extra);
    p->set_params(params);
    return p->solve(sc, 7, TerminationCondition());
  };
  const auto base = run(nlohmann::json::object());
  const auto explicit_defaults =
      run({{"updates_per_step", 1}, {"n_step", 1}, {"grad_clip", 0}, {"at_cap", "bootstrap"}, {"con_form", "printed"}});
  EXPECT_EQ(base.path, explicit_defaults.path);
  EXPECT_EQ(base.info.at("learning_curve"), explicit_defaults.info.at("learning_curve"));
  // Twice the updates after the same warm-up: the learning_starts transitions never update.
  const auto twice = run({{"updates_per_step", 2}});
  const auto u1 = base.info.at("updates").get<long long>(), t1 = base.info.at("transitions").get<long long>();
  const auto u2 = twice.info.at("updates").get<long long>(), t2 = twice.info.at("transitions").get<long long>();
  EXPECT_EQ(u1, t1 - 300);
  EXPECT_EQ(u2, 2 * (t2 - 300));
  // Three-step returns store as many transitions and train on other targets.
  const auto n3 = run({{"n_step", 3}});
  EXPECT_NE(n3.info.at("learning_curve").at("critic_loss"), base.info.at("learning_curve").at("critic_loss"));
  EXPECT_EQ(n3.path.front(), sc.start);
  // A limit far below the measured gradient norms clips every step and changes training;
  // the norms are recorded (before clipping) for every episode either way.
  const auto& norms = base.info.at("learning_curve").at("critic_grad_norm");
  const auto clipped = run({{"grad_clip", 1e-6}});
  const auto& cnorms = clipped.info.at("learning_curve").at("critic_grad_norm");
  EXPECT_NE(clipped.info.at("learning_curve").at("critic_loss"), base.info.at("learning_curve").at("critic_loss"));
  ASSERT_EQ(cnorms.size(), norms.size());
  EXPECT_GT(norms.back().get<double>(), 1e-6);
  // Episodes cut at a 40-slot cap stored as terminal: other targets, the same transitions.
  auto capped = nlohmann::json{{"step_cap", 40}};
  const auto boot = run(capped);
  capped["at_cap"] = "terminal";
  const auto term = run(capped);
  EXPECT_EQ(term.info.at("transitions"), boot.info.at("transitions"));
  EXPECT_NE(term.info.at("learning_curve").at("critic_loss"), boot.info.at("learning_curve").at("critic_loss"));
}

TEST(Td3Planner, BadParametersAreNamed) {
  auto p = make_planner("td3");
  using ::testing::HasSubstr;
  using ::testing::ThrowsMessage;
  EXPECT_THAT([&] { p->set_params({{"episodes", 0}}); }, ThrowsMessage<InputError>(HasSubstr("planners.td3.episodes = 0")));
  EXPECT_THAT([&] { p->set_params({{"select", "worst"}}); },
              ThrowsMessage<InputError>(HasSubstr("planners.td3.select must be one of: best, final")));
  EXPECT_THAT([&] { p->set_params({{"reward_form", "sum"}}); },
              ThrowsMessage<InputError>(HasSubstr("planners.td3.reward_form must be one of: difference, level")));
  EXPECT_THAT([&] { p->set_params({{"heading_noise", "bounce"}}); },
              ThrowsMessage<InputError>(HasSubstr("planners.td3.heading_noise must be one of: clip, wrap")));
  EXPECT_THAT([&] { p->set_params({{"random_start", 1.5}}); },
              ThrowsMessage<InputError>(HasSubstr("planners.td3.random_start = 1.5 is out of range")));
  p->set_params({{"hidden", "64,x"}, {"episodes", 1}, {"progress", false}});
  const Channel ch(preset("paper-calibrated"));
  const Scenario sc = make_scenario(ch, 3, ch.optimal_altitude(), 1);
  EXPECT_THAT([&] { p->solve(sc, 1, TerminationCondition()); },
              ThrowsMessage<InputError>(HasSubstr("planners.td3.hidden = \"64,x\": must be comma-separated layer widths")));
}

TEST(Td3Planner, ItsEnvironmentComesFromItsParametersAndOnlyATd3PlannerHasOne) {
  auto p = make_planner("td3-paper");
  p->set_params({{"step_cap", 77}, {"kappa_dis", 0.5}, {"nearest_k", 2}});
  const td3::EnvOptions e = td3::env_options(*p);
  EXPECT_EQ(e.step_cap, 77);
  EXPECT_EQ(e.reward.kappa_dis, 0.5);
  EXPECT_FALSE(e.reward.difference);  // td3-paper: the level reward as printed
  EXPECT_EQ(e.encoding.nearest_k, 2);
  EXPECT_FALSE(e.encoding.vector_action);
  EXPECT_TRUE(td3::env_options(*make_planner("td3")).reward.difference);
  EXPECT_THAT([] { td3::env_options(*make_planner("scan")); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("planner scan: not a td3 planner")));
}

// A training stopped any number of times and resumed from its progress file ends with the
// result of a training never stopped: same path, same learning curve, same snapshot.
TEST(Td3Planner, ATrainingResumedFromItsProgressFileEndsAsIfNeverStopped) {
  const Channel ch(preset("paper-calibrated"));
  const Scenario sc = make_scenario(ch, 5, ch.optimal_altitude(), 3);
  auto cfg = small_budget();
  cfg["episodes"] = 60;
  cfg["buffer_capacity"] = 20000;
  auto p = make_planner("td3");
  p->set_params(cfg);
  const auto whole = p->solve(sc, 7, TerminationCondition());
  const auto dir = std::filesystem::temp_directory_path() / ("uavvlc_td3_progress_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  for (const double every_s : {0.0, 1e9}) {  // a save after every episode; a save only when stopped
    p->set_progress_file({(dir / "run.json").string(), every_s, true, ""});
    PlanOutput out;
    int legs = 0;
    do {
      const auto t0 = std::chrono::steady_clock::now();  // each leg stops after 50 ms
      out = p->solve(sc, 7, TerminationCondition([t0] {
                       return std::chrono::steady_clock::now() - t0 > std::chrono::milliseconds(50);
                     }));
      ++legs;
    } while (out.status == PlanStatus::timeout && legs < 1000);
    EXPECT_GE(legs, 2) << "never stopped: the test does not test resuming";
    EXPECT_EQ(out.path, whole.path) << every_s;
    EXPECT_EQ(out.status, whole.status);
    for (const char* key : {"learning_curve", "selected_episode", "updates", "transitions", "final_policy"})
      EXPECT_EQ(out.info.at(key), whole.info.at(key)) << key << ", every_s " << every_s;
    std::filesystem::remove_all(dir);
  }
}

TEST(Td3Planner, AProgressFileOfAnotherRunOrDamagedIsRefusedNamingIt) {
  const Channel ch(preset("paper-calibrated"));
  const Scenario sc = make_scenario(ch, 5, ch.optimal_altitude(), 3);
  auto cfg = small_budget();
  cfg["buffer_capacity"] = 20000;
  auto p = make_planner("td3");
  p->set_params(cfg);
  const auto dir = std::filesystem::temp_directory_path() / ("uavvlc_td3_progress_bad_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const std::string file = (dir / "run.json").string();
  p->set_progress_file({file, 0.0, true, ""});
  p->solve(sc, 7, TerminationCondition());  // saves after every episode but the last
  ASSERT_TRUE(std::filesystem::exists(file));
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(file)).at("episode"), cfg.at("episodes").get<int>() - 1);
  using ::testing::HasSubstr;
  EXPECT_THAT([&] { p->solve(sc, 8, TerminationCondition()); },
              ::testing::ThrowsMessage<InputError>(AllOf(HasSubstr(file), HasSubstr("another run"))));
  cfg["lr"] = 1e-4;
  auto q = make_planner("td3");
  q->set_params(cfg);
  q->set_progress_file({file, 0.0, true, ""});
  EXPECT_THAT([&] { q->solve(sc, 7, TerminationCondition()); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("another run")));
  const std::string text = [&] {
    std::ifstream f(file);
    return std::string(std::istreambuf_iterator<char>(f), {});
  }();
  std::ofstream(file) << text.substr(0, text.size() / 2);
  EXPECT_THAT([&] { p->solve(sc, 7, TerminationCondition()); },
              ::testing::ThrowsMessage<InputError>(AllOf(HasSubstr(file), HasSubstr("malformed"))));
  std::filesystem::remove_all(dir);
}

namespace {
std::string file_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}
void write_file(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }
}  // namespace

// One changed byte anywhere in a progress file or its agent file would change the resumed
// training: both carry a checksum, and a mismatch is refused naming the file.
TEST(Td3Planner, OneFlippedByteInAProgressOrAgentFileIsRefusedNamingIt) {
  const Channel ch(preset("paper-calibrated"));
  const Scenario sc = make_scenario(ch, 5, ch.optimal_altitude(), 3);
  auto cfg = small_budget();
  cfg["buffer_capacity"] = 20000;
  auto p = make_planner("td3");
  p->set_params(cfg);
  const auto dir = std::filesystem::temp_directory_path() / ("uavvlc_td3_flip_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const std::string file = (dir / "run.json").string();
  p->set_progress_file({file, 0.0, true, ""});
  p->solve(sc, 7, TerminationCondition());
  const std::string progress = file_text(file);
  const std::string agent = (dir / nlohmann::json::parse(progress).at("agent_file").get<std::string>()).string();
  const std::string weights = file_text(agent);
  using ::testing::HasSubstr;
  std::string flipped = weights;
  flipped[weights.size() / 2] = static_cast<char>(flipped[weights.size() / 2] ^ 0x01);  // inside a float payload
  write_file(agent, flipped);
  EXPECT_THAT([&] { p->solve(sc, 7, TerminationCondition()); },
              ::testing::ThrowsMessage<InputError>(AllOf(HasSubstr(agent), HasSubstr("checksum mismatch"))));
  write_file(agent, weights);
  std::string edited = progress;
  const auto digit = edited.find_first_of("123456789", edited.find("\"curve\""));
  edited[digit] = edited[digit] == '9' ? '8' : static_cast<char>(edited[digit] + 1);
  write_file(file, edited);
  EXPECT_THAT([&] { p->solve(sc, 7, TerminationCondition()); },
              ::testing::ThrowsMessage<InputError>(AllOf(HasSubstr(file), HasSubstr("checksum mismatch"))));
  write_file(file, progress);
  EXPECT_NO_THROW(p->solve(sc, 7, TerminationCondition()));  // the undamaged pair still resumes
  std::filesystem::remove_all(dir);
}

// A fresh start never reads a progress file left behind; a resumed one refuses the file of
// a sweep of another config (ProgressFile::context).
TEST(Td3Planner, AFreshStartIgnoresAnOldProgressFileAndAnotherSweepsFileIsRefused) {
  const Channel ch(preset("paper-calibrated"));
  const Scenario sc = make_scenario(ch, 5, ch.optimal_altitude(), 3);
  auto cfg = small_budget();
  cfg["buffer_capacity"] = 20000;
  auto p = make_planner("td3");
  p->set_params(cfg);
  const auto whole = p->solve(sc, 7, TerminationCondition());
  const auto dir = std::filesystem::temp_directory_path() / ("uavvlc_td3_fresh_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "run.json").string();
  write_file(file, "left behind by an earlier run");
  p->set_progress_file({file, 0.0, false, "sweep-a"});
  const auto fresh = p->solve(sc, 7, TerminationCondition());
  EXPECT_EQ(fresh.path, whole.path);
  EXPECT_EQ(fresh.info.at("learning_curve"), whole.info.at("learning_curve"));
  auto q = make_planner("td3");
  q->set_params(cfg);
  q->set_progress_file({file, 0.0, true, "sweep-b"});
  EXPECT_THAT([&] { q->solve(sc, 7, TerminationCondition()); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("written by a sweep of another config")));
  std::filesystem::remove_all(dir);
}
