// TD3 agent: determinism, checkpoints that resume exactly, and learning a tiny
// continuous-control task to a stated return.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "env/errors.hpp"
#include "env/rng.hpp"
#include "planners/td3/checkpoint.hpp"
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
  EXPECT_THROW(load_checkpoint(b, path.string(), false), InputError);
  EXPECT_THROW(load_checkpoint(b, path.string() + ".missing", false), InputError);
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
