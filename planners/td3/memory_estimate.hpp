#pragma once
// What a TD3 training holds in memory besides its replay buffer: the networks, their
// targets, Adam moments and gradients, the best snapshot, and the batch workspaces. Every
// one of them is allocated when training starts, so an oversized `hidden` or `batch` would
// end in bad_alloc (or the OOM killer) long after the sweep began; it is refused up front.
#include <cstdint>
#include <string>
#include <vector>

#include "planners/td3/td3_agent.hpp"

namespace uavvlc::td3 {

// Bytes of the networks and workspaces of an agent with hyper-parameters `h` (an upper estimate).
std::uint64_t network_bytes(int state_dim, int action_dim, const Td3Hyper& h);

// InputError naming `prefix` + ".hidden" and ".batch", the estimate and the limit, when the
// networks plus the replay buffer (`buffer_bytes`) would not fit in `memory_bytes`.
void check_networks_fit(const std::string& prefix, const std::string& hidden_text, int state_dim, int action_dim,
                        const Td3Hyper& h, int gu_count, std::uint64_t buffer_bytes, std::uint64_t memory_bytes);

}  // namespace uavvlc::td3
