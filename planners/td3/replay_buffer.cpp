#include "planners/td3/replay_buffer.hpp"

#include <unistd.h>

#include <cstdio>

#include "util/errors.hpp"

namespace uavvlc::td3 {

std::uint64_t physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page) : 0;
}

void check_buffer_fits(const std::string& field, long long capacity, int state_dim, int action_dim, int gu_count,
                       std::uint64_t memory_bytes) {
  if (memory_bytes == 0) return;  // unknown: nothing to compare with
  const std::uint64_t per = ReplayBuffer::bytes_for(state_dim, action_dim, 1);
  const std::uint64_t need = per * static_cast<std::uint64_t>(capacity);
  if (need <= memory_bytes) return;
  char msg[512];
  std::snprintf(msg, sizeof msg,
                "%s = %lld: the replay buffer would need %.3g GB at I = %d (%lld transitions of %llu B), more than "
                "this machine's physical memory of %.3g GB; allowed here: at most %llu transitions",
                field.c_str(), capacity, need / 1e9, gu_count, capacity, static_cast<unsigned long long>(per),
                memory_bytes / 1e9, static_cast<unsigned long long>(memory_bytes / per));
  throw InputError(msg);
}

}  // namespace uavvlc::td3
