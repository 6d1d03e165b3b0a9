#pragma once
// FNV-1a, 64 bit: the checksum of the files a process continues from (TD3 checkpoints and
// progress files). Each step is a bijection of the state, so any single changed byte
// changes the sum; it guards against damage (a flipped bit, a truncated copy), not forgery.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace uavvlc {

class Fnv1a64 {
 public:
  void add(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 1099511628211ULL;
  }
  void add(std::string_view s) { add(s.data(), s.size()); }
  std::uint64_t value() const { return h_; }
  std::string hex() const {
    char text[17];
    std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(h_));
    return text;
  }

 private:
  std::uint64_t h_ = 1469598103934665603ULL;
};

inline std::string fnv1a64_hex(std::string_view s) {
  Fnv1a64 h;
  h.add(s);
  return h.hex();
}

}  // namespace uavvlc
