#pragma once
// TD3 checkpoints: the actor, both critics, their targets, the three Adam states
// (moments and step counts), the update counter and seed (which fix every future
// batch and noise draw) and, optionally, the replay buffer. Loading a checkpoint
// written with the buffer continues training exactly as if it had never stopped.
//
// Format (little-endian): "UAVVLCTD3" magic, u32 version, then every item of the
// checkpoint visitor (checkpoint.cpp) in order as {u32 name length, name, u8 kind, payload}:
// kind 0 = int64; kind 1 = float matrix {i64 rows, i64 cols, rows*cols float32 column-major};
// then a u64 FNV-1a checksum of every byte before it (util/checksum.hpp); nothing after it.
// Version 3 (the only one read) stores the buffer's filled transitions only.
#include <string>

#include "planners/td3/td3_agent.hpp"

namespace uavvlc::td3 {

void save_checkpoint(Td3Agent& agent, const std::string& path, bool with_buffer = true);
// The agent must have been built with the same dimensions, hidden sizes and (with the
// buffer) buffer capacity. A mismatch, a value out of range (a buffer size above the
// capacity, a negative step count) or a damaged file (bad magic, truncated, an item
// out of order, trailing bytes, a checksum mismatch) throws InputError naming the file and the item, and
// leaves the agent unchanged.
void load_checkpoint(Td3Agent& agent, const std::string& path, bool with_buffer = true);

}  // namespace uavvlc::td3
