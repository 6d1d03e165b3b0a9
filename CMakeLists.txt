cmake_minimum_required(VERSION 3.20)
project(uavvlc LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Target instruction set. UAVVLC_NATIVE=ON (default): -march=native, fastest here, but a
# binary built on one machine may die with an illegal instruction on an older one.
# UAVVLC_NATIVE=OFF: the compiler's baseline x86-64 (runs on any x86-64), unless
# UAVVLC_ARCH names a level such as x86-64-v3 (AVX2 + FMA) or x86-64-v4 (AVX-512).
option(UAVVLC_NATIVE "Compile with -march=native" ON)
set(UAVVLC_ARCH "" CACHE STRING "-march level when UAVVLC_NATIVE=OFF (e.g. x86-64-v3); empty = the compiler's default")
option(UAVVLC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(UAVVLC_NATIVE)
  if(NOT UAVVLC_ARCH STREQUAL "")
    message(FATAL_ERROR "UAVVLC_ARCH=${UAVVLC_ARCH} needs -DUAVVLC_NATIVE=OFF (native already picks this machine's instruction set)")
  endif()
  add_compile_options(-march=native)
elseif(NOT UAVVLC_ARCH STREQUAL "")
  add_compile_options(-march=${UAVVLC_ARCH})
  set(UAVVLC_ARCH_NAME "${UAVVLC_ARCH}")
else()
  set(UAVVLC_ARCH_NAME "default")
endif()
option(UAVVLC_TSAN "Build with ThreadSanitizer (its own build folder; not with UAVVLC_SANITIZE)" OFF)
if(UAVVLC_TSAN)
  if(UAVVLC_SANITIZE OR UAVVLC_FUZZ)
    message(FATAL_ERROR "UAVVLC_TSAN cannot be combined with UAVVLC_SANITIZE or UAVVLC_FUZZ (AddressSanitizer)")
  endif()
  add_compile_options(-fsanitize=thread -g -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
option(UAVVLC_FUZZ "Build the libFuzzer targets fuzz/*.cpp (needs clang: CXX=clang++)" OFF)
if(UAVVLC_SANITIZE OR UAVVLC_FUZZ)
  # -fno-sanitize-recover: a UBSan finding fails the test instead of only printing.
  # float-cast-overflow (double -> int out of range) is not part of GCC's "undefined".
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined,float-cast-overflow)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()
if(UAVVLC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "UAVVLC_FUZZ needs clang (libFuzzer): CXX=clang++ cmake -DUAVVLC_FUZZ=ON ...")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage instrumentation everywhere
endif()
add_compile_options(-Wall -Wextra)
# GCC 12 at -O3 reports overlapping memcpy in std::string's own operator+ (GCC bug 105329,
# fixed in GCC 13): the warning is about the standard library's inlined code, never ours.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
option(UAVVLC_WERROR "Treat warnings as errors (CI builds with it)" OFF)
if(UAVVLC_WERROR)
  add_compile_options(-Werror)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(ompl REQUIRED)
find_package(Boost REQUIRED COMPONENTS serialization filesystem system)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)  # reading the committed FILE.json.gz documents (util/gzip.hpp)
# libxsmm (Debian's libxsmm-dev): JIT-compiled small products for the TD3 networks, used
# only where they give the bits of planners/td3/gemm.hpp's kernels (gemm.hpp says how).
# Optional: without it the kernels alone run, with the same results. Off in the sanitizer
# and fuzz builds, which cannot see into JIT-compiled code.
if(UAVVLC_SANITIZE OR UAVVLC_TSAN OR UAVVLC_FUZZ)
  set(_uavvlc_xsmm_default OFF)
else()
  set(_uavvlc_xsmm_default ON)
endif()
option(UAVVLC_XSMM "Use libxsmm for the TD3 products where it is bit for bit the same" ${_uavvlc_xsmm_default})
set(UAVVLC_TD3_KERNELS "uavvlc gemm")
if(UAVVLC_XSMM)
  find_package(PkgConfig)
  if(PKG_CONFIG_FOUND)
    pkg_check_modules(XSMM IMPORTED_TARGET libxsmm)
  endif()
  # The BLAS stubs libxsmm refers to (no BLAS is linked), after libxsmm: static libraries.
  find_library(XSMM_NOBLAS_LIBRARY xsmmnoblas HINTS ${XSMM_LIBRARY_DIRS})
  if(XSMM_FOUND AND NOT XSMM_NOBLAS_LIBRARY)
    set(XSMM_FOUND FALSE)
  endif()
  if(XSMM_FOUND)
    set(UAVVLC_TD3_KERNELS "uavvlc gemm + libxsmm ${XSMM_VERSION} where bit-identical")
  else()
    message(STATUS "libxsmm not found (Debian: libxsmm-dev): the TD3 products use gemm.hpp's kernels alone")
  endif()
endif()

# Build facts recorded in every bench JSON `config.build` (bench/build_info.hpp.in).
set(UAVVLC_BUILD_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE}")
if(UAVVLC_NATIVE)
  set(UAVVLC_NATIVE_BOOL true)
  # The instruction set -march=native stands for on this machine (GCC prints it; other
  # compilers record "native"): results of a native build hold for that target only.
  set(UAVVLC_MARCH native)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -march=native -Q --help=target
                  OUTPUT_VARIABLE _uavvlc_target ERROR_QUIET RESULT_VARIABLE _uavvlc_rc)
  if(_uavvlc_rc EQUAL 0 AND _uavvlc_target MATCHES "-march=[ \t]*([A-Za-z0-9_.-]+)")
    set(UAVVLC_MARCH ${CMAKE_MATCH_1})
  endif()
else()
  set(UAVVLC_NATIVE_BOOL false)
  set(UAVVLC_MARCH ${UAVVLC_ARCH_NAME})  # "default" (baseline x86-64) or the UAVVLC_ARCH level
endif()
if(UAVVLC_SANITIZE)
  set(UAVVLC_SANITIZE_BOOL true)
else()
  set(UAVVLC_SANITIZE_BOOL false)
endif()
if(XSMM_FOUND)
  set(UAVVLC_XSMM_VERSION "${XSMM_VERSION}")
else()
  set(UAVVLC_XSMM_VERSION "")
endif()
# Every flag the compiler sees from this file (add_compile_options), e.g. -march=native:
# CMAKE_CXX_FLAGS alone does not hold them.
get_directory_property(_uavvlc_options COMPILE_OPTIONS)
list(JOIN _uavvlc_options " " UAVVLC_COMPILE_OPTIONS)
configure_file(bench/build_info.hpp.in ${CMAKE_BINARY_DIR}/generated/build_info.hpp @ONLY)
# The git commit and dirty flag, looked up at every build (not only at configure time), so a
# binary never claims an older commit than the one it was compiled from.
find_package(Git QUIET)
add_custom_target(uavvlc_git_info
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DGIT=${GIT_EXECUTABLE}
          -DIN=${CMAKE_SOURCE_DIR}/bench/git_info.hpp.in -DOUT=${CMAKE_BINARY_DIR}/generated/git_info.hpp
          -P ${CMAKE_SOURCE_DIR}/cmake/git_info.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/git_info.hpp
  COMMENT "git commit of the source tree (provenance)" VERBATIM)

# The layers, lowest first (docs/architecture.md); a layer includes only those below it,
# which tools/check_layers.py checks over every source file (the `layers` test).
# util/: errors, text parsing, atomic files, the portable random generator.
file(GLOB UAVVLC_UTIL_SRC CONFIGURE_DEPENDS util/*.cpp)
add_library(uavvlc_util STATIC ${UAVVLC_UTIL_SRC})
target_include_directories(uavvlc_util PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(uavvlc_util PUBLIC nlohmann_json::nlohmann_json ZLIB::ZLIB)

# geom/: plane geometry, visiting orders and tours through disks. Knows nothing of the VLC model.
file(GLOB UAVVLC_GEOM_SRC CONFIGURE_DEPENDS geom/*.cpp)
add_library(uavvlc_geom STATIC ${UAVVLC_GEOM_SRC})
target_link_libraries(uavvlc_geom PUBLIC uavvlc_util)

# env/: the VLC model (parameters, channel, scenario, mission simulator). Knows nothing of planners.
file(GLOB UAVVLC_ENV_SRC CONFIGURE_DEPENDS env/*.cpp)
add_library(uavvlc_env STATIC ${UAVVLC_ENV_SRC})
target_link_libraries(uavvlc_env PUBLIC uavvlc_geom)

# planners/: one folder per family, every .cpp found here. Registry in planners/registry.cpp.
file(GLOB_RECURSE UAVVLC_PLANNER_SRC CONFIGURE_DEPENDS planners/*.cpp)
add_library(uavvlc_planners STATIC ${UAVVLC_PLANNER_SRC})
target_include_directories(uavvlc_planners SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(uavvlc_planners PUBLIC uavvlc_env Eigen3::Eigen ${OMPL_LIBRARIES}
  Boost::serialization Boost::filesystem Boost::system Threads::Threads)
if(XSMM_FOUND)
  target_compile_definitions(uavvlc_planners PRIVATE UAVVLC_XSMM)
  target_link_libraries(uavvlc_planners PUBLIC PkgConfig::XSMM ${XSMM_NOBLAS_LIBRARY})
endif()

# judge/: what scores a path beyond the mission replay: the certified lower bound and the
# order vs routing split. Beside planners/, never included by them.
file(GLOB UAVVLC_JUDGE_SRC CONFIGURE_DEPENDS judge/*.cpp)
add_library(uavvlc_judge STATIC ${UAVVLC_JUDGE_SRC})
target_link_libraries(uavvlc_judge PUBLIC uavvlc_env)

# bench/: wiring (sweep, JSON, tables) as a library so tests can drive it.
file(GLOB UAVVLC_BENCH_SRC CONFIGURE_DEPENDS bench/lib/*.cpp)
add_library(uavvlc_bench STATIC ${UAVVLC_BENCH_SRC})
target_include_directories(uavvlc_bench PUBLIC ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(uavvlc_bench PUBLIC uavvlc_planners uavvlc_judge)
add_dependencies(uavvlc_bench uavvlc_git_info)

add_executable(bench_all bench/bench_all.cpp)
target_link_libraries(bench_all PRIVATE uavvlc_bench CLI11::CLI11)

# The TD3 engine on Pendulum-v1 (tools/pendulum/, a test task outside the planner library):
# the whole evaluation curve per seed.
add_library(uavvlc_pendulum STATIC tools/pendulum/pendulum.cpp)
target_link_libraries(uavvlc_pendulum PUBLIC uavvlc_planners)
add_executable(td3_pendulum tools/td3_pendulum.cpp)
target_link_libraries(td3_pendulum PRIVATE uavvlc_pendulum uavvlc_bench CLI11::CLI11)  # bench: provenance

file(GLOB UAVVLC_MICRO_SRC CONFIGURE_DEPENDS bench/micro/*.cpp)
add_executable(micro_bench ${UAVVLC_MICRO_SRC})
target_link_libraries(micro_bench PRIVATE uavvlc_bench benchmark::benchmark benchmark::benchmark_main)

enable_testing()
# ENVIRONMENT GIT_CEILING_DIRECTORIES: the scratch folder lies in the build tree, which may sit
# inside the source repository; git must not look above it.
add_test(NAME git_info_without_repository
  COMMAND ${CMAKE_COMMAND} -DSCRIPT=${CMAKE_SOURCE_DIR}/cmake/git_info.cmake -DIN=${CMAKE_SOURCE_DIR}/bench/git_info.hpp.in
          -DWORK=${CMAKE_BINARY_DIR}/git_info_test -DGIT=${GIT_EXECUTABLE} -P ${CMAKE_SOURCE_DIR}/cmake/test_git_info.cmake)
set_tests_properties(git_info_without_repository PROPERTIES ENVIRONMENT "GIT_CEILING_DIRECTORIES=${CMAKE_BINARY_DIR}")
file(GLOB UAVVLC_TEST_SRC CONFIGURE_DEPENDS tests/*.cpp)
add_executable(unit_tests ${UAVVLC_TEST_SRC})
target_link_libraries(unit_tests PRIVATE uavvlc_bench uavvlc_pendulum GTest::gtest GTest::gmock GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE
  UAVVLC_BENCH_ALL="$<TARGET_FILE:bench_all>"
  UAVVLC_TD3_PENDULUM="$<TARGET_FILE:td3_pendulum>"
  UAVVLC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(unit_tests bench_all td3_pendulum)
include(GoogleTest)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
# TD3 updates under Eigen's allocation switch: the engine's sources compiled again with
# EIGEN_RUNTIME_NO_MALLOC and Eigen's assertions (no NDEBUG), in a binary of their own so
# no other code sees the switch.
add_executable(td3_no_malloc_tests tests/no_malloc/test_td3_no_malloc.cpp planners/td3/gemm.cpp
               planners/td3/mlp.cpp planners/td3/td3_agent.cpp)
target_include_directories(td3_no_malloc_tests PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(td3_no_malloc_tests PRIVATE EIGEN_RUNTIME_NO_MALLOC)
target_compile_options(td3_no_malloc_tests PRIVATE -UNDEBUG)
target_link_libraries(td3_no_malloc_tests PRIVATE uavvlc_env Eigen3::Eigen GTest::gtest GTest::gtest_main)
gtest_discover_tests(td3_no_malloc_tests DISCOVERY_TIMEOUT 60)

# The plotting tool (tools/plot_figures.py) on a small bench_all output: every figure, and bad
# input rejected. It needs a python3 with matplotlib: the system's /usr/bin/python3 (which has the
# distribution's matplotlib) is preferred over whatever `python3` comes first on PATH (a virtual
# environment may lack it); -DUAVVLC_PYTHON=/path/to/python3 picks another.
find_program(UAVVLC_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(UAVVLC_PYTHON NAMES python3)
if(UAVVLC_PYTHON)
  add_test(NAME plot_figures
    COMMAND ${UAVVLC_PYTHON} ${CMAKE_SOURCE_DIR}/tests/test_plot_figures.py
            $<TARGET_FILE:bench_all> ${CMAKE_SOURCE_DIR}/tools/plot_figures.py)
  set_tests_properties(plot_figures PROPERTIES TIMEOUT 300)
  # The layering (docs/architecture.md): no layer includes one above it.
  add_test(NAME layers COMMAND ${UAVVLC_PYTHON} ${CMAKE_SOURCE_DIR}/tools/check_layers.py ${CMAKE_SOURCE_DIR})
  add_test(NAME check_layers_detects COMMAND ${UAVVLC_PYTHON} ${CMAKE_SOURCE_DIR}/tests/test_check_layers.py
           ${CMAKE_SOURCE_DIR})
else()
  message(WARNING "python3 not found: the plot_figures test is not run (set UAVVLC_PYTHON)")
endif()
# GCC 12's AVX-512 intrinsics start from _mm512_undefined_*() and are reported as
# maybe-uninitialized wherever Eigen's packet code inlines them (GCC bug 105593, fixed in
# GCC 13): a warning about the compiler's header, not about this code, in every source that
# instantiates Eigen's products. Off for those sources only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  file(GLOB UAVVLC_EIGEN_SRC CONFIGURE_DEPENDS planners/td3/*.cpp tests/test_td3_*.cpp tests/no_malloc/*.cpp
       bench/micro/micro_td3.cpp tools/pendulum/*.cpp python/src/module.cpp tests/python/pheromone_trace.cpp)
  set_source_files_properties(${UAVVLC_EIGEN_SRC} PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
# fuzz/: one libFuzzer binary per fuzz/*.cpp (fuzz/targets.hpp holds the bodies; the
# corpus in fuzz/corpus/ is also replayed by tests/test_sweep_fuzz_corpus.cpp).
if(UAVVLC_FUZZ)
  file(GLOB UAVVLC_FUZZ_SRC CONFIGURE_DEPENDS fuzz/*.cpp)
  foreach(src ${UAVVLC_FUZZ_SRC})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE uavvlc_bench)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

# python/: the `uavvlc` module (pybind11 over env/, the td3 environment and bench score),
# built when Debian's pybind11-dev and python3-dev are present. The package is assembled in
# build/python (PYTHONPATH=build/python) and installed by `cmake --install` into
# UAVVLC_PYTHON_INSTALL_DIR. Debian's /usr/bin/python3, not whatever is first on PATH.
# Not in sanitized builds (ASan, TSan, fuzz): an instrumented module cannot load into an
# uninstrumented Python.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python used for the uavvlc module and its tests")
if(NOT UAVVLC_SANITIZE AND NOT UAVVLC_FUZZ AND NOT UAVVLC_TSAN)
  find_package(Python3 COMPONENTS Interpreter Development.Module)
endif()
if(Python3_FOUND)
  find_package(pybind11 CONFIG)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  # The static libraries go into the module too; no interposition keeps their code as fast as before.
  set_target_properties(uavvlc_util uavvlc_geom uavvlc_env uavvlc_planners uavvlc_judge uavvlc_bench PROPERTIES POSITION_INDEPENDENT_CODE ON)
  foreach(t uavvlc_util uavvlc_geom uavvlc_env uavvlc_planners uavvlc_judge uavvlc_bench)
    target_compile_options(${t} PRIVATE -fno-semantic-interposition)
  endforeach()
  set(UAVVLC_PY_DIR ${CMAKE_BINARY_DIR}/python/uavvlc)
  pybind11_add_module(uavvlc_core python/src/module.cpp)
  set_target_properties(uavvlc_core PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${UAVVLC_PY_DIR})
  target_link_libraries(uavvlc_core PRIVATE uavvlc_bench)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # pybind11 links the module with -flto: let GCC run its link-time jobs in parallel
    # instead of warning that it runs them one by one.
    target_link_options(uavvlc_core PRIVATE -flto=auto)
  endif()
  file(GLOB UAVVLC_PY_SRC CONFIGURE_DEPENDS python/uavvlc/*.py)
  foreach(f ${UAVVLC_PY_SRC})
    get_filename_component(n ${f} NAME)
    configure_file(${f} ${UAVVLC_PY_DIR}/${n} COPYONLY)
  endforeach()
  set(UAVVLC_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE PATH "Install folder of the uavvlc package")
  install(TARGETS uavvlc_core LIBRARY DESTINATION ${UAVVLC_PYTHON_INSTALL_DIR}/uavvlc)
  install(FILES ${UAVVLC_PY_SRC} DESTINATION ${UAVVLC_PYTHON_INSTALL_DIR}/uavvlc)
  install(TARGETS bench_all RUNTIME DESTINATION bin)
  # The C++ side of the binding's bit-identity test (tests/python/test_env_binding.py).
  add_executable(pheromone_trace tests/python/pheromone_trace.cpp)
  target_link_libraries(pheromone_trace PRIVATE uavvlc_planners)
  add_test(NAME python_tests
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/python)
  set_tests_properties(python_tests PROPERTIES TIMEOUT 600
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${CMAKE_BINARY_DIR}/python;UAVVLC_BENCH_ALL=$<TARGET_FILE:bench_all>;UAVVLC_PHEROMONE_TRACE=$<TARGET_FILE:pheromone_trace>;UAVVLC_BUILD_DIR=${CMAKE_BINARY_DIR};UAVVLC_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
  # The documents against their data (tools/doc_numbers.py, docs/statistics.md): fails when a
  # number README.md or docs/ quote differs from the committed JSON it is generated from.
  add_test(NAME doc_numbers COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/doc_numbers.py --check)
  set_tests_properties(doc_numbers PROPERTIES TIMEOUT 300
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${CMAKE_BINARY_DIR}/python")
  add_dependencies(uavvlc_core bench_all pheromone_trace)
else()
  message(STATUS "uavvlc Python module not built (needs pybind11-dev and python3-dev; never in sanitized builds)")
endif()
