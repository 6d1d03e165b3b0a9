#include "planners/td3/memory_estimate.hpp"

#include <cstdio>

#include "util/errors.hpp"

namespace uavvlc::td3 {

namespace {

// Weights and biases of a dense network in -> hidden... -> out, and the sum of its widths.
std::uint64_t parameters(int in, const std::vector<int>& hidden, int out, std::uint64_t& widths) {
  std::uint64_t p = 0;
  widths = static_cast<std::uint64_t>(in) + static_cast<std::uint64_t>(out);
  int prev = in;
  for (int w : hidden) {
    p += (static_cast<std::uint64_t>(prev) + 1) * static_cast<std::uint64_t>(w);
    widths += static_cast<std::uint64_t>(w);
    prev = w;
  }
  return p + (static_cast<std::uint64_t>(prev) + 1) * static_cast<std::uint64_t>(out);
}

}  // namespace

std::uint64_t network_bytes(int state_dim, int action_dim, const Td3Hyper& h) {
  std::uint64_t wa = 0, wc = 0;
  const std::uint64_t pa = parameters(state_dim, h.actor_hidden, action_dim, wa);
  const std::uint64_t pc = parameters(state_dim + action_dim, h.critic_hidden, 1, wc);
  // Actor: net, target, two Adam moments, gradient, best snapshot; each critic: the same but
  // the snapshot. Loading a progress file reads into a copy of the whole agent: twice that.
  const std::uint64_t weights = 2 * (6 * pa + 2 * 5 * pc);
  // Forward activations and backward deltas of a batch through the actor, both critics and
  // their targets, with room for the scratch copies of the products.
  const std::uint64_t work = 4 * static_cast<std::uint64_t>(h.batch) * (2 * wa + 4 * wc);
  return sizeof(float) * (weights + work);
}

void check_networks_fit(const std::string& prefix, const std::string& hidden_text, int state_dim, int action_dim,
                        const Td3Hyper& h, int gu_count, std::uint64_t buffer_bytes, std::uint64_t memory_bytes) {
  if (memory_bytes == 0) return;  // unknown: nothing to compare with
  const std::uint64_t nets = network_bytes(state_dim, action_dim, h);
  if (nets + buffer_bytes <= memory_bytes) return;
  char msg[640];
  std::snprintf(msg, sizeof msg,
                "%s.hidden = \"%s\", %s.batch = %d: the networks and their batch workspaces would need about %.3g GB "
                "at I = %d (plus %.3g GB of replay buffer), more than this machine's physical memory of %.3g GB; "
                "allowed here: narrower or fewer hidden layers, or a smaller batch",
                prefix.c_str(), hidden_text.c_str(), prefix.c_str(), h.batch, nets / 1e9, gu_count, buffer_bytes / 1e9,
                memory_bytes / 1e9);
  throw InputError(msg);
}

}  // namespace uavvlc::td3
