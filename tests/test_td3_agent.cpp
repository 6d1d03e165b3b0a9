// TD3 agent: determinism, checkpoints that resume exactly, and learning a tiny
// continuous-control task to a stated return.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "util/errors.hpp"
#include "util/rng.hpp"
#include "planners/td3/checkpoint.hpp"
#include "planners/td3/n_step.hpp"
#include "planners/td3/td3_agent.hpp"

using namespace uavvlc;
using namespace uavvlc::td3;

namespace {

Td3Hyper small_hyper() {
  Td3Hyper h;
  h.actor_hidden = h.critic_hidden = {32, 32};
  h.batch = 64;
  h.learning_starts = 200;
  h.buffer_capacity = 20000;
  return h;
}

// The tiny task: a point on a line, x in [-1, 1], action a in [-1, 1] moves it by
// 0.2 a; reward -|x'|; 20 steps (truncation, not terminal). Start |x0| in [0.5, 1].
struct PointTask {
  float x = 0;
  int t = 0;
  void reset(Rng& rng) {
    x = static_cast<float>(rng.uniform(0.5, 1.0) * (rng.uniform() < 0.5 ? -1 : 1));
    t = 0;
  }
  float step(float a) {
    x = std::clamp(x + 0.2f * a, -1.0f, 1.0f);
    ++t;
    return -std::abs(x);
  }
  bool truncated() const { return t >= 20; }
};

// Trains for `episodes` with exploration std 0.3; returns the greedy mean return over 20 starts.
double train_point(Td3Agent& agent, int episodes, std::uint64_t seed) {
  Rng rng(seed);
  PointTask task;
  VecF s(1), s2(1), a(1);
  for (int ep = 0; ep < episodes; ++ep) {
    task.reset(rng);
    s(0) = task.x;
    while (!task.truncated()) {
      a(0) = std::clamp(agent.act(s)(0) + 0.3f * static_cast<float>(rng.normal()), -1.0f, 1.0f);
      const float r = task.step(a(0));
      s2(0) = task.x;
      agent.remember(s, a, r, s2, false);
      if (agent.ready()) agent.update();
      s = s2;
    }
  }
  Rng test_rng(999);
  double total = 0;
  for (int k = 0; k < 20; ++k) {
    task.reset(test_rng);
    s(0) = task.x;
    while (!task.truncated()) {
      total += task.step(agent.act(s)(0));
      s(0) = task.x;
    }
  }
  return total / 20;
}

void fill_random(Td3Agent& agent, int n, std::uint64_t seed) {
  Rng rng(seed);
  VecF s(agent.state_dim()), s2(agent.state_dim()), a(agent.action_dim());
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < s.size(); ++i) s(i) = static_cast<float>(rng.normal()), s2(i) = static_cast<float>(rng.normal());
    for (int i = 0; i < a.size(); ++i) a(i) = static_cast<float>(rng.uniform(-1, 1));
    agent.remember(s, a, static_cast<float>(rng.normal()), s2, rng.uniform() < 0.05);
  }
}

}  // namespace

TEST(Td3Agent, LearnsTheTinyPointTask) {
  Td3Agent agent(1, 1, small_hyper(), 42);
  VecF s(1);
  s(0) = 0.8f;
  // Before training: the zero-ish initial policy leaves the point near its start.
  Td3Agent untrained(1, 1, small_hyper(), 42);
  const double before = train_point(untrained, 0, 1);
  const double after = train_point(agent, 150, 1);  // 3000 transitions, 2800 updates
  // Optimal is about -1.3 (0.2 per step from |x0| ~ 0.75); standing still is about -15.
  EXPECT_GT(after, -3.0) << "before training " << before;
  EXPECT_LT(before, -5.0);
}

TEST(Td3Agent, SameSeedSameResult) {
  auto run = [](std::uint64_t seed) {
    Td3Agent agent(6, 2, small_hyper(), seed);
    fill_random(agent, 500, 3);
    for (int k = 0; k < 50; ++k) agent.update();
    return agent.actor().W()[0];
  };
  EXPECT_EQ(run(5), run(5));
  EXPECT_NE(run(5), run(6));
}

TEST(Td3Agent, CheckpointResumesAsIfNeverStopped) {
  const auto path = std::filesystem::temp_directory_path() / "uavvlc_td3_ckpt_test.bin";
  Td3Agent a(6, 2, small_hyper(), 9);
  fill_random(a, 500, 4);
  for (int k = 0; k < 31; ++k) a.update();  // odd: the next update is an actor step
  save_checkpoint(a, path.string());
  for (int k = 0; k < 40; ++k) a.update();

  Td3Agent b(6, 2, small_hyper(), 1234);  // different seed and no data: all comes from the file
  load_checkpoint(b, path.string());
  EXPECT_EQ(b.updates(), 31);
  for (int k = 0; k < 40; ++k) b.update();
  EXPECT_EQ(a.updates(), b.updates());
  EXPECT_EQ(a.actor().W()[2], b.actor().W()[2]);
  EXPECT_EQ(a.critic1().W()[0], b.critic1().W()[0]);
  EXPECT_EQ(a.critic2().b()[1], b.critic2().b()[1]);
  EXPECT_EQ(a.last_critic_loss(), b.last_critic_loss());
  std::filesystem::remove(path);
}

TEST(Td3Agent, CheckpointRejectsAnotherShape) {
  const auto path = std::filesystem::temp_directory_path() / "uavvlc_td3_ckpt_shape.bin";
  Td3Agent a(6, 2, small_hyper(), 9);
  save_checkpoint(a, path.string(), false);
  Td3Hyper other = small_hyper();
  other.critic_hidden = {16, 16};
  Td3Agent b(6, 2, other, 9);
  EXPECT_THAT([&] { load_checkpoint(b, path.string(), false); },
              testing::ThrowsMessage<InputError>(testing::HasSubstr("different state size, hidden sizes")));
  EXPECT_THAT([&] { load_checkpoint(b, path.string() + ".missing", false); },
              testing::ThrowsMessage<InputError>(testing::HasSubstr("cannot be read")));
  std::filesystem::remove(path);
}

TEST(Td3Agent, TerminalTransitionsDoNotBootstrap) {
  // One transition, terminal, reward 1: the critics' target is exactly 1.
  Td3Hyper h = small_hyper();
  h.learning_starts = 0;
  h.batch = 8;
  h.lr = 1e-2f;
  Td3Agent agent(1, 1, h, 3);
  VecF s(1), a(1);
  s(0) = 0.5f;
  a(0) = 0.1f;
  agent.remember(s, a, 1.0f, s, true);
  for (int k = 0; k < 600; ++k) agent.update();
  MlpWorkspace ws;
  agent.critic1().prepare(ws, 1);
  ws.act[0] << 0.5f, 0.1f;
  EXPECT_NEAR(agent.critic1().forward(ws)(0, 0), 1.0f, 0.02f);
}

namespace {
std::string read_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void write_bytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}
// Offset of the int64 payload of item `name` in a checkpoint's bytes.
std::size_t payload_of(const std::string& bytes, const std::string& name) {
  const auto at = bytes.find(name);
  EXPECT_NE(at, std::string::npos) << name;
  return at + name.size() + 1;  // after the name, the kind byte
}
}  // namespace

TEST(Td3Agent, UpdateBeforeTheBufferIsReadyThrows) {
  Td3Agent agent(6, 2, small_hyper(), 1);  // learning_starts = 200
  EXPECT_THAT([&] { agent.update(); }, testing::ThrowsMessage<std::logic_error>(testing::HasSubstr("learning_starts = 200")));
  fill_random(agent, 200, 1);
  EXPECT_FALSE(agent.ready());
  EXPECT_THAT([&] { agent.update(); }, testing::ThrowsMessage<std::logic_error>(testing::HasSubstr("holds 200")));
  fill_random(agent, 1, 2);
  agent.update();
  EXPECT_EQ(agent.updates(), 1);
}

TEST(Td3Agent, ActReturnsAValueTheNextCallDoesNotOverwrite) {
  Td3Agent agent(2, 2, small_hyper(), 1);
  VecF s1(2), s2(2);
  s1 << 0.9f, -0.9f;
  s2 << -0.9f, 0.9f;
  const VecF a1 = agent.act(s1);
  const VecF copy = a1;
  const VecF a2 = agent.act(s2);
  EXPECT_EQ(a1, copy);
  EXPECT_NE(a1, a2);
}

TEST(Td3Agent, DamagedCheckpointsThrowInputErrorAndLeaveTheAgentUnchanged) {
  const auto path = std::filesystem::temp_directory_path() / "uavvlc_td3_ckpt_damaged.bin";
  Td3Agent a(6, 2, small_hyper(), 9);
  fill_random(a, 300, 4);
  for (int k = 0; k < 3; ++k) a.update();
  save_checkpoint(a, path.string());
  const std::string good = read_bytes(path);
  Td3Agent b(6, 2, small_hyper(), 1);
  const MatF before = b.actor().W()[0];
  auto expect_refused = [&](const std::string& bytes, const std::string& message) {
    write_bytes(path, bytes);
    EXPECT_THAT([&] { load_checkpoint(b, path.string()); }, testing::ThrowsMessage<InputError>(testing::HasSubstr(message)));
    EXPECT_EQ(b.actor().W()[0], before);
    EXPECT_EQ(b.updates(), 0);
  };
  expect_refused("NOTACHECKPOINT" + good.substr(14), "bad magic");
  expect_refused(good.substr(0, good.size() / 2), "truncated");
  expect_refused(good + "x", "trailing bytes");
  std::string renamed = good;
  renamed[renamed.find("critic2")] = 'k';
  expect_refused(renamed, "expected item critic2");
  std::string oversized = good;  // buffer_size above the capacity (20000)
  const std::int64_t too_many = 20001;
  oversized.replace(payload_of(good, "buffer_size"), 8, reinterpret_cast<const char*>(&too_many), 8);
  expect_refused(oversized, "buffer_size = 20001 is outside [0, 20000]");
  std::string bad_next = good;
  const std::int64_t next = 5;
  bad_next.replace(payload_of(good, "buffer_next"), 8, reinterpret_cast<const char*>(&next), 8);
  expect_refused(bad_next, "buffer_next = 5 is outside [300, 300]");
  std::string negative = good;
  const std::int64_t minus_one = -1;
  negative.replace(payload_of(good, "updates"), 8, reinterpret_cast<const char*>(&minus_one), 8);
  expect_refused(negative, "updates = -1");
  write_bytes(path, good);
  load_checkpoint(b, path.string());
  EXPECT_EQ(b.updates(), 3);
  std::filesystem::remove(path);
}

// The three ideas of TD3, each on its own.
TEST(Td3Update, TargetTakesTheMinimumOfTheTwinTargetCritics) {
  MatF r(1, 4), not_done(1, 4), q1(1, 4), q2(1, 4), y;
  r << 1, 2, 3, 4;
  not_done << 1, 1, 0, 1;
  q1 << 10, -5, 7, 2;
  q2 << 20, -6, 1, 2;
  clipped_double_q_target(r, not_done, 0.5f, q1, q2, y);
  MatF expected(1, 4);
  expected << 1 + 0.5f * 10, 2 + 0.5f * -6, 3, 4 + 0.5f * 2;  // terminal column 2 does not bootstrap
  EXPECT_EQ(y, expected);
}

TEST(Td3Update, SmoothingNoiseIsClippedAndTheActionStaysInTheBox) {
  MatF a = MatF::Zero(2, 500);
  a.row(1).setConstant(0.95f);
  Rng rng(1);
  smooth_target_action(a, rng, 100.0f, 0.1f);  // huge std: nearly every draw hits the clip
  EXPECT_LE(a.row(0).cwiseAbs().maxCoeff(), 0.1f);
  EXPECT_GT(a.row(0).cwiseAbs().minCoeff(), 0.09f);
  EXPECT_LE(a.row(1).maxCoeff(), 1.0f);  // 0.95 + 0.1 is clipped to the action box
  EXPECT_GE(a.row(1).minCoeff(), 0.85f - 1e-6f);
  EXPECT_EQ((a.row(1).array() == 1.0f).count() > 100, true);
  MatF b = MatF::Zero(1, 2000);
  Rng rng2(2);
  smooth_target_action(b, rng2, 0.2f, 0.5f);  // the default: std 0.2
  const double var = b.array().square().mean();
  EXPECT_NEAR(std::sqrt(var), 0.2, 0.02);
}

TEST(Td3Update, ActorAndTargetsChangeOnlyEveryPolicyDelayUpdates) {
  Td3Hyper h = small_hyper();
  h.policy_delay = 3;
  Td3Agent agent(6, 2, h, 5);
  fill_random(agent, 300, 6);
  for (int k = 1; k <= 6; ++k) {
    const MatF actor = agent.actor().W()[1], actor_t = agent.actor_target().W()[1];
    const MatF critic = agent.critic1().W()[1], critic_t = agent.critic2_target().W()[1];
    agent.update();
    EXPECT_NE(agent.critic1().W()[1], critic) << "critics learn every update " << k;
    const bool delayed_step = k % 3 == 0;
    EXPECT_EQ(agent.actor().W()[1] != actor, delayed_step) << "update " << k;
    EXPECT_EQ(agent.actor_target().W()[1] != actor_t, delayed_step) << "update " << k;
    EXPECT_EQ(agent.critic2_target().W()[1] != critic_t, delayed_step) << "update " << k;
  }
}

namespace {
// What an NStepWindow emits: (first state, R, next state, done, bootstrap weight).
struct Emitted {
  float s0, R, sn;
  bool done;
  float weight;
};
VecF scalar(float v) {
  VecF x(1);
  x(0) = v;
  return x;
}
}  // namespace

TEST(NStepReturns, InsideAnEpisodeEachSlotGetsItsNextNDiscountedRewards) {
  NStepWindow w(3, 0.5f);
  std::vector<Emitted> out;
  const auto sink = [&out](const VecF& s0, const VecF&, float R, const VecF& sn, bool done, float weight) {
    out.push_back({s0(0), R, sn(0), done, weight});
  };
  const float r[] = {1, 2, 4, 8};
  for (int t = 0; t < 4; ++t) {
    w.push(scalar(t), scalar(0), r[t]);
    if (w.full()) w.emit_oldest(scalar(t + 1), false, sink);
  }
  ASSERT_EQ(out.size(), 2u);
  // Slot 0: 1 + 0.5 * 2 + 0.25 * 4 = 3, bootstrapped from s_3 with gamma^2 on top of gamma.
  EXPECT_EQ(out[0].s0, 0.0f);
  EXPECT_EQ(out[0].R, 3.0f);
  EXPECT_EQ(out[0].sn, 3.0f);
  EXPECT_EQ(out[0].weight, 0.25f);
  EXPECT_EQ(out[1].R, 2.0f + 2.0f + 2.0f);
  // Truncation: the two pending slots bootstrap from the last state with fewer steps.
  w.flush(scalar(9), false, sink);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[2].R, 4.0f + 4.0f);
  EXPECT_EQ(out[2].weight, 0.5f);
  EXPECT_EQ(out[3].R, 8.0f);
  EXPECT_EQ(out[3].weight, 1.0f);
  EXPECT_FALSE(out[3].done);
  // Completion: nothing pending bootstraps.
  w.clear();
  w.push(scalar(0), scalar(0), 1.0f);
  w.push(scalar(1), scalar(0), 1.0f);
  w.flush(scalar(2), true, sink);
  ASSERT_EQ(out.size(), 6u);
  EXPECT_TRUE(out[4].done && out[5].done);
  EXPECT_EQ(out[4].R, 1.5f);
}

TEST(NStepReturns, OneStepStoresTheTransitionItself) {
  NStepWindow w(1, 0.99f);
  std::vector<Emitted> out;
  const auto sink = [&out](const VecF& s0, const VecF&, float R, const VecF& sn, bool done, float weight) {
    out.push_back({s0(0), R, sn(0), done, weight});
  };
  w.push(scalar(4), scalar(0), 0.123f);
  ASSERT_TRUE(w.full());
  w.emit_oldest(scalar(5), false, sink);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].R, 0.123f);
  EXPECT_EQ(out[0].weight, 1.0f);
  EXPECT_EQ(out[0].sn, 5.0f);
}

TEST(NStepReturns, TheBootstrapWeightScalesTheStoredNotDone) {
  ReplayBuffer b(1, 1, 4);
  b.add(scalar(0), scalar(0), 1.0f, scalar(1), false, 0.25f);
  b.add(scalar(0), scalar(0), 1.0f, scalar(1), true, 0.25f);
  EXPECT_EQ(b.not_done()(0, 0), 0.25f);
  EXPECT_EQ(b.not_done()(0, 1), 0.0f);
}

// The ring keeps each transition's fields together in one record: every field of a
// sampled column must come from the same stored transition, the oldest ones overwritten.
TEST(ReplayBufferRecords, ASampleKeepsEachTransitionsFieldsTogetherAcrossTheWrap) {
  constexpr int kStateDim = 3, kActionDim = 2, kCapacity = 4, kAdded = 7;
  ReplayBuffer b(kStateDim, kActionDim, kCapacity);
  const auto field = [](int n, int k) { return static_cast<float>(100 * n + k); };  // transition n, element k
  for (int n = 0; n < kAdded; ++n) {
    VecF s(kStateDim), a(kActionDim), s2(kStateDim);
    for (int k = 0; k < kStateDim; ++k) s(k) = field(n, k), s2(k) = field(n, 50 + k);
    for (int k = 0; k < kActionDim; ++k) a(k) = field(n, 10 + k);
    b.add(s, a, field(n, 20), s2, n % 2 == 1, 0.5f);
  }
  ASSERT_EQ(b.size(), kCapacity);
  EXPECT_EQ(b.next_index(), kAdded % kCapacity);
  EXPECT_EQ(b.states()(0, 0), field(4, 0));  // slot 0 holds transition 4 after the wrap
  EXPECT_EQ(b.next_states()(2, 2), field(6, 52));
  Batch batch;
  batch.resize(kStateDim, kActionDim, 64);
  Rng rng(3);
  b.sample(rng, batch);
  std::vector<bool> seen(kAdded, false);
  for (int j = 0; j < 64; ++j) {
    const int n = static_cast<int>(batch.state(0, j)) / 100;
    ASSERT_GE(n, kAdded - kCapacity) << "an overwritten transition was sampled";
    seen[n] = true;
    for (int k = 0; k < kStateDim; ++k) {
      EXPECT_EQ(batch.state(k, j), field(n, k));
      EXPECT_EQ(batch.next_state(k, j), field(n, 50 + k));
    }
    for (int k = 0; k < kActionDim; ++k) EXPECT_EQ(batch.action(k, j), field(n, 10 + k));
    EXPECT_EQ(batch.reward(0, j), field(n, 20));
    EXPECT_EQ(batch.not_done(0, j), n % 2 == 1 ? 0.0f : 0.5f);
  }
  for (int n = kAdded - kCapacity; n < kAdded; ++n) EXPECT_TRUE(seen[n]) << "transition " << n << " never sampled";
}
