#include "planners/td3/checkpoint.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>

#include "env/errors.hpp"

namespace uavvlc::td3 {
namespace {

constexpr char kMagic[] = "UAVVLCTD3";
constexpr std::uint32_t kVersion = 1;

struct Writer {
  std::ofstream& out;
  template <class T>
  void raw(const T& v) {
    out.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void name(const char* n) {
    const auto len = static_cast<std::uint32_t>(std::strlen(n));
    raw(len);
    out.write(n, len);
  }
  void operator()(const char* n, std::int64_t& v) {
    name(n);
    raw(std::uint8_t{0});
    raw(v);
  }
  template <class M>
  void operator()(const char* n, M& m) {
    name(n);
    raw(std::uint8_t{1});
    raw(static_cast<std::int64_t>(m.rows()));
    raw(static_cast<std::int64_t>(m.cols()));
    out.write(reinterpret_cast<const char*>(m.data()), static_cast<std::streamsize>(sizeof(float) * m.size()));
  }
};

struct Reader {
  std::ifstream& in;
  const std::string& path;
  template <class T>
  T raw(const char* what) {
    T v{};
    if (!in.read(reinterpret_cast<char*>(&v), sizeof(T)))
      throw InputError("checkpoint " + path + ": truncated at " + what);
    return v;
  }
  void expect(const char* n, std::uint8_t kind) {
    const auto len = raw<std::uint32_t>(n);
    std::string got(len < 256 ? len : 0, '\0');
    if (len >= 256 || !in.read(got.data(), len) || got != n)
      throw InputError("checkpoint " + path + ": expected item " + n + ", found \"" + got + "\"");
    if (raw<std::uint8_t>(n) != kind) throw InputError("checkpoint " + path + ": item " + std::string(n) + " has the wrong kind");
  }
  void operator()(const char* n, std::int64_t& v) {
    expect(n, 0);
    v = raw<std::int64_t>(n);
  }
  template <class M>
  void operator()(const char* n, M& m) {
    expect(n, 1);
    const auto r = raw<std::int64_t>(n), c = raw<std::int64_t>(n);
    if (r != m.rows() || c != m.cols())
      throw InputError("checkpoint " + path + ": item " + n + " is " + std::to_string(r) + "x" + std::to_string(c) +
                       " but this agent has " + std::to_string(m.rows()) + "x" + std::to_string(m.cols()) +
                       " (different state size or hidden sizes)");
    if (!in.read(reinterpret_cast<char*>(m.data()), static_cast<std::streamsize>(sizeof(float) * m.size())))
      throw InputError("checkpoint " + path + ": truncated in " + n);
  }
};

}  // namespace

void save_checkpoint(Td3Agent& agent, const std::string& path, bool with_buffer) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError("checkpoint " + path + ": cannot be written");
  out.write(kMagic, sizeof(kMagic) - 1);
  Writer w{out};
  w.raw(kVersion);
  agent.visit_state(w, with_buffer);
  if (!out) throw InputError("checkpoint " + path + ": write failed");
}

void load_checkpoint(Td3Agent& agent, const std::string& path, bool with_buffer) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("checkpoint " + path + ": cannot be read");
  char magic[sizeof(kMagic) - 1];
  if (!in.read(magic, sizeof(magic)) || std::memcmp(magic, kMagic, sizeof(magic)) != 0)
    throw InputError("checkpoint " + path + ": not a TD3 checkpoint (bad magic)");
  Reader r{in, path};
  if (r.raw<std::uint32_t>("version") != kVersion) throw InputError("checkpoint " + path + ": unsupported version");
  agent.visit_state(r, with_buffer);
}

}  // namespace uavvlc::td3
