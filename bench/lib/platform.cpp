#include "bench/lib/platform.hpp"

#include <string>

#include <Eigen/Core>
#include <ompl/config.h>

#include "build_info.hpp"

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
          {"ompl", std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
                       std::to_string(OMPL_PATCH_VERSION)},
          {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                        std::to_string(EIGEN_MINOR_VERSION)}};
}

}  // namespace uavvlc
