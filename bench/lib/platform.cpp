#include "bench/lib/platform.hpp"

#include <chrono>
#include <ctime>
#include <string>
#include <thread>

#include <Eigen/Core>
#include <ompl/config.h>

#include "build_info.hpp"
#include "git_info.hpp"

namespace uavvlc {
namespace {

std::string standard_library() {
#if defined(_LIBCPP_VERSION)
  return "libc++ " + std::to_string(_LIBCPP_VERSION);
#elif defined(__GLIBCXX__)
  return "libstdc++ " + std::to_string(__GLIBCXX__);
#else
  return "unknown";
#endif
}

// The vector instructions this build compiles for: with -march=native two machines of one
// `march` name can differ (AVX2 or AVX-512), and the width decides how loops vectorise.
std::string vector_isa() {
#if defined(__AVX512F__)
  std::string isa = "avx512f";
#elif defined(__AVX2__)
  std::string isa = "avx2";
#elif defined(__AVX__)
  std::string isa = "avx";
#elif defined(__SSE2__)
  std::string isa = "sse2";
#else
  std::string isa = "scalar";
#endif
#if defined(__FMA__)
  isa += "+fma";  // fused multiply-add: contracted products round differently
#endif
  return isa;
}

std::string ompl_version() {
  return std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
         std::to_string(OMPL_PATCH_VERSION);
}

std::string eigen_version() {
  return std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
         std::to_string(EIGEN_MINOR_VERSION);
}

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

}  // namespace

nlohmann::json build_info_json() {
  return {{"compiler", build::compiler},
          {"build_type", build::build_type},
          {"cxx_flags", build::cxx_flags},
          {"native", build::native},
          {"march", build::march},
          {"vector_isa", vector_isa()},
          {"td3_kernels", build::td3_kernels},
          {"sanitized", build::sanitized},
          {"std_library", standard_library()},
          {"ompl", ompl_version()},
          {"eigen", eigen_version()}};
}

nlohmann::json vector_width_json() {
  // This file is compiled with the flags of every other source (add_compile_options), so its
  // macros are the ones the planners and the TD3 kernels were compiled with.
#if defined(__AVX512F__)
  const int bits = 512;
#elif defined(__AVX__)
  const int bits = 256;
#elif defined(__SSE2__)
  const int bits = 128;
#else
  const int bits = 64;
#endif
  return {{"isa", vector_isa()}, {"bits", bits}};
}

nlohmann::json provenance_json(const std::string& producer) {
  nlohmann::json build = build_info_json();
  build["compile_options"] = build::compile_options;
  build["vector"] = vector_width_json();
  const std::string xsmm = build::libxsmm_version;
  return {{"commit", build::git_commit},
          {"dirty", nlohmann::json::parse(build::git_dirty_json)},
          {"build", build},
          {"libraries",
           {{"ompl", ompl_version()},
            {"eigen", eigen_version()},
            {"nlohmann_json", std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                                  std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                                  std::to_string(NLOHMANN_JSON_VERSION_PATCH)},
            {"libxsmm", xsmm.empty() ? nlohmann::json(nullptr) : nlohmann::json(xsmm)}}},
          {"host", {{"cores", std::thread::hardware_concurrency()}}},
          {"date", utc_now()},
          {"producer", producer}};
}

nlohmann::json provenance_identity(const nlohmann::json& document) {
  if (!document.is_object() || !document.contains("provenance") || !document["provenance"].is_object())
    return nullptr;
  const auto& p = document["provenance"];
  nlohmann::json out = nlohmann::json::object();
  for (const char* k : {"commit", "dirty", "build", "libraries"}) out[k] = p.contains(k) ? p[k] : nlohmann::json(nullptr);
  return out;
}

}  // namespace uavvlc
