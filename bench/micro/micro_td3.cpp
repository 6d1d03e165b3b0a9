// Google Benchmark: TD3's learning engine (docs/performance.md has the numbers and how
// to reproduce them).
//  BM_FmaPeak          the core's float32 FMA throughput, measured: 16 independent FMA
//                      chains at the compiled vector width (the "peak" of the targets).
//  BM_Td3Update        one TD3 update (critic step plus, every other call, the actor step
//                      and soft targets) at batch 256 with the I = 30 state of the default
//                      encoding (2 * 30 + 3 + 3 * 3 = 72 floats), hidden 64x64 and 256x256,
//                      with its FLOP rate (counted from the layer shapes, td3_update_flops);
//                      args: hidden, replay capacity, libxsmm on (1) or off (0).
//  BM_Transpose        W^T of a layer's weights (rows x cols), made before each backward.
//  BM_Product          one layer product alone on hot caches (m x n x k, forward W X with
//                      bias and ReLU, or the weight gradient G X^T): the kernels' own rate.
//  BM_Td3TrainingStep  the realistic sequence: act, environment step, remember, update,
//                      on the I = 30 scenario (the allocator sees the interleaving).
//  BM_PheromoneEnvStep one environment slot alone.
#include <benchmark/benchmark.h>

#include <array>
#include <vector>

#include "env/channel.hpp"
#include "util/rng.hpp"
#include "planners/td3/gemm.hpp"
#include "planners/td3/pheromone_env.hpp"
#include "planners/td3/td3_agent.hpp"

using namespace uavvlc;
using namespace uavvlc::td3;

namespace {

constexpr int kStateDim = 72, kActionDim = 2, kGus = 30;

constexpr int kPeakWidth = 16;  // 16 floats: one AVX-512 register (the compiler splits it on narrower ISAs)
typedef float PeakVec __attribute__((vector_size(kPeakWidth * sizeof(float))));

double fma_chains(long iterations) {
  using V = PeakVec;
  V acc[16];
  for (int c = 0; c < 16; ++c) acc[c] = V{} + 0.001f * static_cast<float>(c);
  V mul = V{} + 0.9999f, add = V{} + 0.0001f;
  benchmark::DoNotOptimize(mul);
  benchmark::DoNotOptimize(add);
  for (long i = 0; i < iterations; ++i)
#pragma GCC unroll 16
    for (int c = 0; c < 16; ++c) acc[c] = acc[c] * mul + add;
  double sum = 0.0;
  for (int c = 0; c < 16; ++c) sum += acc[c][0];
  return sum;
}

Td3Hyper bench_hyper(int hidden) {
  Td3Hyper h;
  h.actor_hidden = h.critic_hidden = {hidden, hidden};
  h.learning_starts = 0;
  h.buffer_capacity = 100000;  // the PyTorch peer's N: both gather from a buffer far larger than the caches
  return h;
}

// Random transitions, like the PyTorch peer (a full buffer of them).
void fill_random(Td3Agent& agent, int count) {
  Rng rng(7);
  VecF s(agent.state_dim()), s2(agent.state_dim()), a(agent.action_dim());
  for (int n = 0; n < count; ++n) {
    for (int i = 0; i < s.size(); ++i) s(i) = static_cast<float>(rng.normal()), s2(i) = static_cast<float>(rng.normal());
    for (int i = 0; i < a.size(); ++i) a(i) = static_cast<float>(rng.uniform(-1, 1));
    agent.remember(s, a, static_cast<float>(rng.normal()), s2, false);
  }
}

}  // namespace

static void BM_FmaPeak(benchmark::State& st) {
  const long iterations = 1 << 20;
  for (auto _ : st) benchmark::DoNotOptimize(fma_chains(iterations));
  const double flops = 2.0 * kPeakWidth * 16 * static_cast<double>(iterations);
  st.counters["GFLOPs"] = benchmark::Counter(flops * static_cast<double>(st.iterations()) * 1e-9, benchmark::Counter::kIsRate);
  st.SetLabel("gemm vector width " + std::to_string(gemm::vector_width()));
}
BENCHMARK(BM_FmaPeak)->Unit(benchmark::kMillisecond);

// One TD3 update at batch 256: arg 0 the hidden width, arg 1 the replay buffer's capacity
// (a full buffer of random transitions: 4096 fits the caches, so it prices the gather from
// memory; 100,000 as the PyTorch peer; 1,000,000 the td3 planners' default, whose gather
// from 272-592 MB pays for TLB misses).
// The last argument of BM_Td3Update and BM_Product: 1 = libxsmm's kernels where they give
// the same bits (gemm.hpp), 0 = gemm.hpp's kernels alone. The 1 rows exist in a build with
// libxsmm only; run with --benchmark_enable_random_interleaving to compare them in one process.
template <std::size_t N>
void with_library_rows(benchmark::internal::Benchmark* b, const std::vector<std::array<std::int64_t, N>>& rows) {
  for (const auto& row : rows)
    for (const int lib : {0, 1}) {
      if (lib == 1 && !gemm::has_library()) continue;
      std::vector<std::int64_t> args(row.begin(), row.end());
      args.push_back(lib);
      b->Args(args);
    }
}

// Switches the library as a benchmark asks, and back when it ends.
class LibrarySetting {
 public:
  explicit LibrarySetting(std::int64_t arg) : before_(gemm::use_library(arg != 0)) {}
  ~LibrarySetting() { gemm::use_library(before_); }

 private:
  bool before_;
};

static void BM_Td3Update(benchmark::State& st) {
  const int hidden = static_cast<int>(st.range(0));
  const LibrarySetting library(st.range(2));
  Td3Hyper h = bench_hyper(hidden);
  h.buffer_capacity = static_cast<int>(st.range(1));
  Td3Agent agent(kStateDim, kActionDim, h, 1);
  fill_random(agent, h.buffer_capacity);
  for (int i = 0; i < 20; ++i) agent.update();
  for (auto _ : st) agent.update();
  const double per_update = td3_update_flops(kStateDim, kActionDim, h);
  const auto n = static_cast<double>(st.iterations());
  st.counters["updates_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
  st.counters["GFLOPs"] = benchmark::Counter(n * per_update * 1e-9, benchmark::Counter::kIsRate);
  st.counters["MFLOP_per_update"] = per_update * 1e-6;
}
BENCHMARK(BM_Td3Update)
    ->Apply([](benchmark::internal::Benchmark* b) {
      with_library_rows<2>(b, {{64, 4096}, {64, 100000}, {64, 1000000}, {256, 100000}});
    })
    ->Unit(benchmark::kMicrosecond);

// The transposed copy of a layer's weights (out x in) that the backward pass multiplies by.
static void BM_Transpose(benchmark::State& st) {
  const int rows = static_cast<int>(st.range(0)), cols = static_cast<int>(st.range(1));
  MatF W = MatF::Random(rows, cols), Wt(cols, rows);
  for (auto _ : st) {
    gemm::transpose(rows, cols, W.data(), Wt.data());
    benchmark::DoNotOptimize(Wt.data());
    benchmark::ClobberMemory();
  }
  st.SetBytesProcessed(st.iterations() * 2 * static_cast<std::int64_t>(W.size() * sizeof(float)));
}
BENCHMARK(BM_Transpose)->Args({64, 74})->Args({64, 64})->Args({256, 74})->Args({256, 256})->Unit(benchmark::kNanosecond);

// One product of the update on hot caches: arg 0..2 = m, n, k of C (m x n) = A (m x k) B (k x n);
// arg 3 = 0 for the forward W X (bias and ReLU applied as stored: X column-major, one sample per
// column), 1 for the weight gradient G X^T (B read row by row). The update's layer products
// are these shapes with n or k = the batch of 256.
static void BM_Product(benchmark::State& st) {
  const int m = static_cast<int>(st.range(0)), n = static_cast<int>(st.range(1)), k = static_cast<int>(st.range(2));
  const bool forward = st.range(3) == 0;
  const LibrarySetting library(st.range(4));
  MatF A = MatF::Random(m, k), B = forward ? MatF::Random(k, n) : MatF::Random(n, k), C(m, n);
  VecF bias = VecF::Random(m);
  const gemm::Operand b = forward ? gemm::Operand{B.data(), 1, k} : gemm::Operand{B.data(), n, 1};
  gemm::Epilogue e;
  if (forward) e.bias = bias.data(), e.relu = true;
  gemm::product(m, n, k, {A.data(), 1, m}, b, {C.data(), 1, m}, e);  // the library's kernel is made here
  for (auto _ : st) {
    gemm::product(m, n, k, {A.data(), 1, m}, b, {C.data(), 1, m}, e);
    benchmark::DoNotOptimize(C.data());
    benchmark::ClobberMemory();
  }
  const double flops = 2.0 * m * n * k * static_cast<double>(st.iterations());
  st.counters["GFLOPs"] = benchmark::Counter(flops * 1e-9, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Product)
    ->ArgNames({"m", "n", "k", "dW", "lib"})
    ->Apply([](benchmark::internal::Benchmark* b) {
      with_library_rows<4>(b, {{64, 256, 74, 0}, {64, 256, 64, 0}, {64, 64, 256, 1}, {64, 74, 256, 1},
                            {256, 256, 256, 0}, {256, 256, 256, 1}});
    })
    ->Unit(benchmark::kMicrosecond);

static void BM_Td3TrainingStep(benchmark::State& st) {
  const int hidden = static_cast<int>(st.range(0));
  const Channel ch(preset("paper-calibrated"));
  const Scenario sc = make_scenario(ch, kGus, ch.optimal_altitude(), 1);
  PheromoneReward rw;
  rw.rho_guide = 0.05;
  Encoding enc;
  enc.nearest_k = 3;
  enc.vector_action = true;
  PheromoneEnv env(sc, rw, 300, enc);
  Td3Hyper h = bench_hyper(hidden);
  h.buffer_capacity = 30000;
  Td3Agent agent(env.state_dim(), env.action_dim(), h, 1);
  Rng rng(3);
  VecF s, s2, a(2);
  env.reset(s);
  for (auto _ : st) {
    const VecF pi = agent.act(s);
    for (int i = 0; i < 2; ++i) a(i) = std::clamp(pi(i) + static_cast<float>(0.3 * rng.normal()), -1.0f, 1.0f);
    const EnvStep r = env.step(a, s2);
    agent.remember(s, a, r.reward, s2, r.terminal);
    agent.update();
    s.swap(s2);
    if (r.terminal || r.truncated) env.reset(s);
  }
  st.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Td3TrainingStep)->Arg(64)->Arg(256)->Unit(benchmark::kMicrosecond);

// One environment slot of the TD3 training loop (Mission::step, the pheromone of
// Eq. (12) with the guide, the next state), at I GUs (arg 0) with the k nearest-GU
// features (arg 1: 0 = the paper's state, 3 = the default). It should stay far below
// one update, so the state features cost nothing that matters.
static void BM_PheromoneEnvStep(benchmark::State& st) {
  const int I = static_cast<int>(st.range(0));
  const Channel ch(preset("paper-calibrated"));
  const Scenario sc = make_scenario(ch, I, ch.optimal_altitude(), 1);
  PheromoneReward rw;
  rw.rho_guide = 0.05;
  Encoding enc;
  enc.nearest_k = static_cast<int>(st.range(1));
  enc.vector_action = true;
  PheromoneEnv env(sc, rw, 1 << 30, enc);
  Rng rng(3);
  VecF s, s2, a(2);
  env.reset(s);
  for (auto _ : st) {
    a(0) = static_cast<float>(rng.uniform(-1, 1));
    a(1) = static_cast<float>(rng.uniform(-1, 1));
    const EnvStep r = env.step(a, s2);
    benchmark::DoNotOptimize(r.reward);
    if (r.terminal) env.reset(s);
  }
}
BENCHMARK(BM_PheromoneEnvStep)->Args({10, 0})->Args({10, 3})->Args({30, 0})->Args({30, 3});
