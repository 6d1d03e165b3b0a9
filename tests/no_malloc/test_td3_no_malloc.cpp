// A training step allocates nothing, at every width: TD3 updates at 256x256 (and 64x64)
// under Eigen's allocation switch. This binary compiles the TD3 engine itself with
// EIGEN_RUNTIME_NO_MALLOC and Eigen's assertions on (CMakeLists.txt), so any heap
// allocation by Eigen inside update() aborts the test with Eigen's message.
#include <gtest/gtest.h>

#include <Eigen/Core>

#include "util/rng.hpp"
#include "planners/td3/td3_agent.hpp"

#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "build this test with EIGEN_RUNTIME_NO_MALLOC"
#endif

using namespace uavvlc;
using namespace uavvlc::td3;

namespace {

void fill_random(Td3Agent& agent, int n) {
  Rng rng(1);
  VecF s(agent.state_dim()), s2(agent.state_dim()), a(agent.action_dim());
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < s.size(); ++i) s(i) = static_cast<float>(rng.normal()), s2(i) = static_cast<float>(rng.normal());
    for (int i = 0; i < a.size(); ++i) a(i) = static_cast<float>(rng.uniform(-1, 1));
    agent.remember(s, a, static_cast<float>(rng.normal()), s2, k % 50 == 0);
  }
}

void updates_without_allocating(int hidden) {
  Td3Hyper h;
  h.actor_hidden = h.critic_hidden = {hidden, hidden};
  h.learning_starts = 0;
  h.buffer_capacity = 2000;
  Td3Agent agent(72, 2, h, 3);  // the I = 30 state of the default encoding
  fill_random(agent, 1000);
  Eigen::internal::set_is_malloc_allowed(false);
  for (int k = 0; k < 4; ++k) agent.update();  // two critic-only updates, two with the actor step
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(agent.updates(), 4);
}

}  // namespace

TEST(Td3NoMalloc, TheAllocationSwitchIsLiveInThisBinary) {
  Eigen::internal::set_is_malloc_allowed(false);
  EXPECT_DEATH({ MatF big(300, 300); }, "heap allocation is forbidden");
  Eigen::internal::set_is_malloc_allowed(true);
}

TEST(Td3NoMalloc, AnUpdateAt256x256AllocatesNothing) { updates_without_allocating(256); }
TEST(Td3NoMalloc, AnUpdateAt64x64AllocatesNothing) { updates_without_allocating(64); }
