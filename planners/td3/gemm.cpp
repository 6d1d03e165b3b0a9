#include "planners/td3/gemm.hpp"

#include <atomic>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

#if defined(UAVVLC_XSMM)
#include <libxsmm.h>
#endif

namespace uavvlc::td3::gemm {
namespace {

#if defined(__AVX512F__)
constexpr int kWidth = 16;
constexpr int kRowVectors = 4;  // 4 x 6 accumulators + 4 A vectors + 1 broadcast of 32 registers
#elif defined(__AVX__)
constexpr int kWidth = 8;
constexpr int kRowVectors = 2;  // 2 x 6 + 2 + 1 of 16 registers
#else
constexpr int kWidth = 4;
constexpr int kRowVectors = 2;
#endif
constexpr int kCols = 6;

typedef float Vec __attribute__((vector_size(kWidth * sizeof(float))));

inline Vec load(const float* p) {
  Vec v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// sum + bias, then ReLU, then the mask (at offset `at` of C): the same operations, in
// the same order, on every path.
inline float finish(float sum, int i, std::ptrdiff_t at, const Epilogue& e) {
  if (e.bias) sum += e.bias[i];
  if (e.relu && !(sum > 0.0f)) sum = 0.0f;
  if (e.mask && !(e.mask[at] > 0.0f)) sum = 0.0f;
  return sum;
}

inline void store(Vec x, int i, const Output& C, std::ptrdiff_t at, const Epilogue& e) {
  if (e.bias) x += load(e.bias + i);
  if (e.relu) x = x > 0.0f ? x : Vec{};
  float* c = C.data + at;
  if (C.row_stride == 1) {
    if (e.mask) x = load(e.mask + at) > 0.0f ? x : Vec{};
    std::memcpy(c, &x, sizeof x);
  } else {
    for (int l = 0; l < kWidth; ++l) c[l * C.row_stride] = e.mask && !(e.mask[at + l * C.row_stride] > 0.0f) ? 0.0f : x[l];
  }
}

// One register tile: rows i0 .. i0 + MV * kWidth - 1, columns j0 .. j0 + NC - 1,
// summed over p = 0 .. k - 1 in order (one FMA per p and element).
template <int MV, int NC>
void tile(int k, const Operand& A, const Operand& B, const Output& C, int i0, int j0, const Epilogue& e) {
  Vec acc[MV][NC] = {};
  const float* a = A.data + i0;
  const float* b = B.data + j0 * B.col_stride;
  for (int p = 0; p < k; ++p, a += A.col_stride, b += B.row_stride) {
    Vec av[MV];
#pragma GCC unroll 4
    for (int v = 0; v < MV; ++v) av[v] = load(a + v * kWidth);
#pragma GCC unroll 6
    for (int c = 0; c < NC; ++c) {
      const float s = b[c * B.col_stride];
#pragma GCC unroll 4
      for (int v = 0; v < MV; ++v) acc[v][c] += av[v] * s;
    }
  }
  for (int c = 0; c < NC; ++c)
    for (int v = 0; v < MV; ++v) {
      const int i = i0 + v * kWidth;
      store(acc[v][c], i, C, i * C.row_stride + (j0 + c) * C.col_stride, e);
    }
}

template <int MV>
void row_block(int n, int k, const Operand& A, const Operand& B, const Output& C, int i0, const Epilogue& e) {
  int j0 = 0;
  for (; j0 + kCols <= n; j0 += kCols) tile<MV, kCols>(k, A, B, C, i0, j0, e);
  switch (n - j0) {
    case 5: tile<MV, 5>(k, A, B, C, i0, j0, e); break;
    case 4: tile<MV, 4>(k, A, B, C, i0, j0, e); break;
    case 3: tile<MV, 3>(k, A, B, C, i0, j0, e); break;
    case 2: tile<MV, 2>(k, A, B, C, i0, j0, e); break;
    case 1: tile<MV, 1>(k, A, B, C, i0, j0, e); break;
    default: break;
  }
}

// m >= kWidth, A.row_stride == 1: vectorised along the rows. The last rows that do
// not fill a vector are recomputed by a tile that overlaps the previous one; it
// repeats the same operations, so the overlapped elements get the same values.
void by_rows(int m, int n, int k, const Operand& A, const Operand& B, const Output& C, const Epilogue& e) {
  int i0 = 0;
  while (i0 < m) {
    const int rest = m - i0;
    if (rest >= kRowVectors * kWidth) {
      row_block<kRowVectors>(n, k, A, B, C, i0, e);
      i0 += kRowVectors * kWidth;
    } else if (kRowVectors > 2 && rest >= 2 * kWidth) {
      row_block<2>(n, k, A, B, C, i0, e);
      i0 += 2 * kWidth;
    } else if (rest >= kWidth) {
      row_block<1>(n, k, A, B, C, i0, e);
      i0 += kWidth;
    } else {
      row_block<1>(n, k, A, B, C, m - kWidth, e);
      i0 = m;
    }
  }
}

// Lane l of the two halves of one butterfly stage: rows i and i + H swap their H-lane
// blocks, so that after the stages H = 1, 2, 4, ... row j holds column j. Lanes of b are
// numbered kWidth + l, as __builtin_shufflevector (GCC >= 12 and Clang) counts them.
constexpr int lane_lo(int H, int l) { return (l & H) ? kWidth + l - H : l; }
constexpr int lane_hi(int H, int l) { return (l & H) ? kWidth + l : l + H; }

template <int H, int... L>
void butterfly(Vec (&r)[kWidth], std::integer_sequence<int, L...>) {
  for (int i = 0; i < kWidth; ++i) {
    if (i & H) continue;
    const Vec a = r[i], b = r[i + H];
    r[i] = __builtin_shufflevector(a, b, lane_lo(H, L)...);
    r[i + H] = __builtin_shufflevector(a, b, lane_hi(H, L)...);
  }
}

// One stage of the register transpose. Moves only: the values are copied, never computed.
template <int H>
void butterfly(Vec (&r)[kWidth]) {
  butterfly<H>(r, std::make_integer_sequence<int, kWidth>{});
}

// r[i][j] <- r[j][i]: log2(kWidth) stages of shuffles.
void transpose_registers(Vec (&r)[kWidth]) {
  butterfly<1>(r);
  butterfly<2>(r);
  if constexpr (kWidth > 4) butterfly<4>(r);
  if constexpr (kWidth > 8) butterfly<8>(r);
}

// dst block = src block^T for a full kWidth x kWidth block (column-major, leading
// dimensions lds and ldd): kWidth vector loads, the register transpose, kWidth stores.
void transpose_block(const float* src, int lds, float* dst, int ldd) {
  Vec r[kWidth];
  for (int i = 0; i < kWidth; ++i) r[i] = load(src + static_cast<std::ptrdiff_t>(i) * lds);
  transpose_registers(r);
  for (int i = 0; i < kWidth; ++i) std::memcpy(dst + static_cast<std::ptrdiff_t>(i) * ldd, &r[i], sizeof r[i]);
}

// A's rows and B's columns contiguous: one vector dot product per element, lanes
// summed in order (for the narrow output layers, m < kWidth). The lane sums of kWidth
// columns are made at once: their accumulators are transposed, so that adding the
// vectors in order adds each element's lanes in the same order as one at a time.
void dot_element(int i, int j, int k, const Operand& A, const Operand& B, const Output& C, const Epilogue& e) {
  const float* a = A.data + i * A.row_stride;
  const float* b = B.data + j * B.col_stride;
  Vec acc{};
  int p = 0;
  for (; p + kWidth <= k; p += kWidth) acc += load(a + p) * load(b + p);
  float s = 0.0f;
  for (int l = 0; l < kWidth; ++l) s += acc[l];
  for (; p < k; ++p) s += a[p] * b[p];
  const std::ptrdiff_t at = i * C.row_stride + j * C.col_stride;
  C.data[at] = finish(s, i, at, e);
}

void dot_columns(int i, int j0, int k, const Operand& A, const Operand& B, const Output& C, const Epilogue& e) {
  const float* a = A.data + i * A.row_stride;
  const int body = k - k % kWidth;
  Vec acc[kWidth];
  for (int c = 0; c < kWidth; ++c) {
    const float* b = B.data + (j0 + c) * B.col_stride;
    acc[c] = Vec{};
    for (int p = 0; p < body; p += kWidth) acc[c] += load(a + p) * load(b + p);
  }
  transpose_registers(acc);
  Vec sums{};
  for (int l = 0; l < kWidth; ++l) sums += acc[l];
  for (int c = 0; c < kWidth; ++c) {
    const float* b = B.data + (j0 + c) * B.col_stride;
    float s = sums[c];
    for (int p = body; p < k; ++p) s += a[p] * b[p];
    const std::ptrdiff_t at = i * C.row_stride + (j0 + c) * C.col_stride;
    C.data[at] = finish(s, i, at, e);
  }
}

void by_dots(int m, int n, int k, const Operand& A, const Operand& B, const Output& C, const Epilogue& e) {
  for (int i = 0; i < m; ++i) {
    int j = 0;
    for (; j + kWidth <= n; j += kWidth) dot_columns(i, j, k, A, B, C, e);
    for (; j < n; ++j) dot_element(i, j, k, A, B, C, e);
  }
}

void scalar(int m, int n, int k, const Operand& A, const Operand& B, const Output& C, const Epilogue& e) {
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) {
      float s = 0.0f;
      for (int p = 0; p < k; ++p) s += A.data[i * A.row_stride + p * A.col_stride] * B.data[p * B.row_stride + j * B.col_stride];
      const std::ptrdiff_t at = i * C.row_stride + j * C.col_stride;
      C.data[at] = finish(s, i, at, e);
    }
}

#if defined(UAVVLC_XSMM)
std::atomic<bool> g_library{true};
thread_local std::int64_t t_library_products = 0;

// The epilogue of finish() as a pass over a C the library wrote: the same operations in
// the same order on each element.
void epilogue_pass(int m, int n, const Output& C, const Epilogue& e) {
  if (!e.bias && !e.relu && !e.mask) return;
  for (int j = 0; j < n; ++j) {
    float* c = C.data + static_cast<std::ptrdiff_t>(j) * C.col_stride;
    const float* mask = e.mask ? e.mask + static_cast<std::ptrdiff_t>(j) * C.col_stride : nullptr;
    for (int i = 0; i < m; ++i) {  // one pass: the loop-invariant tests are hoisted out by the compiler
      float x = c[i];
      if (e.bias) x += e.bias[i];
      if (e.relu) x = x > 0.0f ? x : 0.0f;
      if (mask) x = mask[i] > 0.0f ? x : 0.0f;
      c[i] = x;
    }
  }
}

// One shape and layout of C = A B (A and C column-major; B column-major or, with
// trans_b, its transpose), and the library's kernel for it, or none.
struct Layout {
  int m, n, k;
  std::ptrdiff_t lda, ldb, ldc;
  bool trans_b;
  bool operator==(const Layout&) const = default;
};
struct LibraryKernel {
  Layout layout;
  libxsmm_smmfunction f;
};

// Fills x with a fixed pseudo-random sequence in [-1, 1).
void fill_probe(std::vector<float>& x, std::uint32_t state) {
  for (float& v : x) {
    state = state * 1664525u + 1013904223u;
    v = static_cast<float>(state >> 8) * (2.0f / 16777216.0f) - 1.0f;
  }
}

// The library's kernel for a shape, kept only if it gives the bits of by_rows on a
// probe product (each element one FMA chain over the sum in order): then results are
// the same with and without the library, on every machine.
libxsmm_smmfunction verified_kernel(const Layout& s) {
  const libxsmm_blasint m = s.m, n = s.n, k = s.k, lda = s.lda, ldb = s.ldb, ldc = s.ldc;
  const float alpha = 1.0f, beta = 0.0f;
  const int flags = s.trans_b ? LIBXSMM_GEMM_FLAG_TRANS_B : LIBXSMM_GEMM_FLAG_NONE;
  const libxsmm_smmfunction f = libxsmm_smmdispatch(m, n, k, &lda, &ldb, &ldc, &alpha, &beta, &flags, nullptr);
  if (!f) return nullptr;
  std::vector<float> a(static_cast<std::size_t>(s.lda) * s.k), b(static_cast<std::size_t>(s.ldb) * (s.trans_b ? s.k : s.n));
  std::vector<float> ours(static_cast<std::size_t>(s.ldc) * s.n), theirs(ours.size());
  fill_probe(a, 1u);
  fill_probe(b, 2u);
  const Operand B = s.trans_b ? Operand{b.data(), s.ldb, 1} : Operand{b.data(), 1, s.ldb};
  by_rows(s.m, s.n, s.k, {a.data(), 1, s.lda}, B, {ours.data(), 1, s.ldc}, {});
  f(a.data(), b.data(), theirs.data());
  for (int j = 0; j < s.n; ++j)
    if (std::memcmp(&ours[static_cast<std::size_t>(j) * s.ldc], &theirs[static_cast<std::size_t>(j) * s.ldc],
                    sizeof(float) * s.m) != 0)
      return nullptr;
  return f;
}

// C = epilogue(A B) by the library when the layout suits it and its kernel for this
// shape was verified; false: by_rows must do it. Each thread keeps its own table (a
// network has a few shapes), so the lookup takes no lock.
bool by_library(int m, int n, int k, const Operand& A, const Operand& B, const Output& C, const Epilogue& e) {
  if (!g_library.load(std::memory_order_relaxed) || C.row_stride != 1 || k <= 0) return false;
  const bool trans_b = B.col_stride == 1 && B.row_stride != 1;
  if (!trans_b && B.row_stride != 1) return false;
  const Layout key{m, n, k, A.col_stride, trans_b ? B.row_stride : B.col_stride, C.col_stride, trans_b};
  thread_local std::vector<LibraryKernel> table;
  const LibraryKernel* hit = nullptr;
  for (const LibraryKernel& t : table)
    if (t.layout == key) {
      hit = &t;
      break;
    }
  if (!hit) {
    table.push_back({key, verified_kernel(key)});
    hit = &table.back();
  }
  if (!hit->f) return false;
  hit->f(A.data, B.data, C.data);
  epilogue_pass(m, n, C, e);
  ++t_library_products;
  return true;
}
#endif

}  // namespace

void product(int m, int n, int k, Operand A, Operand B, Output C, Epilogue e) {
  if (m <= 0 || n <= 0) return;
  if (m >= kWidth && A.row_stride == 1) {
#if defined(UAVVLC_XSMM)
    if (by_library(m, n, k, A, B, C, e)) return;
#endif
    by_rows(m, n, k, A, B, C, e);
  } else if (n >= kWidth && B.col_stride == 1 && !e.bias && !e.relu && !e.mask)  // C^T = B^T A^T
    by_rows(n, m, k, {B.data, B.col_stride, B.row_stride}, {A.data, A.col_stride, A.row_stride},
            {C.data, C.col_stride, C.row_stride}, e);
  else if (A.col_stride == 1 && B.row_stride == 1)
    by_dots(m, n, k, A, B, C, e);
  else
    scalar(m, n, k, A, B, C, e);
}

void transpose(int rows, int cols, const float* src, float* dst) {
  constexpr int kBlock = kWidth;  // a vector-wide square block: kWidth source and kWidth destination lines
  for (int c0 = 0; c0 < cols; c0 += kBlock)
    for (int r0 = 0; r0 < rows; r0 += kBlock) {
      if (r0 + kBlock <= rows && c0 + kBlock <= cols) {
        transpose_block(src + static_cast<std::ptrdiff_t>(c0) * rows + r0, rows, dst + static_cast<std::ptrdiff_t>(r0) * cols + c0, cols);
        continue;
      }
      const int r1 = r0 + kBlock < rows ? r0 + kBlock : rows, c1 = c0 + kBlock < cols ? c0 + kBlock : cols;
      for (int c = c0; c < c1; ++c)
        for (int r = r0; r < r1; ++r) dst[static_cast<std::ptrdiff_t>(r) * cols + c] = src[static_cast<std::ptrdiff_t>(c) * rows + r];
    }
}

int vector_width() { return kWidth; }

bool use_library(bool on) {
#if defined(UAVVLC_XSMM)
  return g_library.exchange(on);
#else
  (void)on;
  return false;
#endif
}

std::int64_t library_products() {
#if defined(UAVVLC_XSMM)
  return t_library_products;
#else
  return 0;
#endif
}

bool has_library() {
#if defined(UAVVLC_XSMM)
  return true;
#else
  return false;
#endif
}

}  // namespace uavvlc::td3::gemm
