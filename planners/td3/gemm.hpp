#pragma once
// The matrix products of the TD3 networks, written for their shapes (a few dozen to a
// few hundred rows, a batch of a few hundred columns): register-tiled kernels that
// keep a block of the result in vector registers and stream one operand column at a
// time. They allocate nothing (Eigen's general product puts its packing blocks on the
// heap once they exceed EIGEN_STACK_ALLOCATION_LIMIT, which 256-wide layers do); with
// libxsmm (below), the first product of each shape on a thread makes its kernel once.
//
// Every product is C(i, j) = sum_p A(i, p) B(p, j) (+ bias(i), then ReLU if asked)
// over float data with explicit strides, so one kernel serves W X, G X^T and W^T G.
// The summation order depends only on the shapes, the strides and the vector width
// the library was compiled for: the same build gives the same bits on every run.
#include <cstddef>
#include <cstdint>

namespace uavvlc::td3::gemm {

struct Operand {
  const float* data;
  std::ptrdiff_t row_stride, col_stride;  // element (r, c) at data[r * row_stride + c * col_stride]
};

struct Output {
  float* data;
  std::ptrdiff_t row_stride, col_stride;
};

// What is applied to each finished sum: C(i, j) = act(sum + bias[i]).
// With `mask` (laid out like C), an element is zeroed where the mask is not positive:
// ReLU's derivative applied to a product in the backward pass (mask = the layer's output).
struct Epilogue {
  const float* bias = nullptr;  // m entries, or none
  bool relu = false;
  const float* mask = nullptr;
};

// C = epilogue(A B) with A (m x k), B (k x n), C (m x n). C must not overlap A or B.
void product(int m, int n, int k, Operand A, Operand B, Output C, Epilogue e = {});

// dst = src^T for a rows x cols column-major src (leading dimension rows) into a
// column-major dst (leading dimension cols), in cache-sized blocks.
void transpose(int rows, int cols, const float* src, float* dst);

// The vector width (floats) the kernels were compiled for: 16 with AVX-512, 8 with
// AVX, 4 otherwise.
int vector_width();

// With libxsmm (a build with UAVVLC_XSMM), a product whose A and C are column-major
// and whose B is column-major or transposed runs libxsmm's kernel for its shape, JIT-compiled
// for the running CPU, when that kernel reproduces this library's kernel bit for bit on a
// probe product (checked once per shape and thread); otherwise, and for every other
// product, the kernels here. So the library changes times, never results.
bool has_library();
// Switches the library on or off (on by default); returns the previous setting.
bool use_library(bool on);
// How many products the library has run on the calling thread.
std::int64_t library_products();

}  // namespace uavvlc::td3::gemm
