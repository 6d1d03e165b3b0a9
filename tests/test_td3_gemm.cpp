// The TD3 networks' product kernels against a double-precision reference, on the
// shapes the networks use and on awkward ones (every path: rows, transposed, dots, scalar).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <tuple>
#include <utility>

#include "util/rng.hpp"
#include "planners/td3/gemm.hpp"
#include "planners/td3/mlp.hpp"
#include "planners/td3/td3_agent.hpp"

using namespace uavvlc;
using namespace uavvlc::td3;

namespace {

MatF random_matrix(int rows, int cols, std::uint64_t seed) {
  Rng rng(seed);
  MatF m(rows, cols);
  for (int i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.normal());
  return m;
}

// Max |C - ref| / (1 + |ref|) of C = act(A B + bias) computed both ways.
double product_error(int m, int n, int k, bool transpose_a, bool transpose_b, bool with_epilogue) {
  const MatF A = transpose_a ? random_matrix(k, m, 1) : random_matrix(m, k, 1);
  const MatF B = transpose_b ? random_matrix(n, k, 2) : random_matrix(k, n, 2);
  const MatF bias = random_matrix(m, 1, 3);
  const gemm::Operand a = transpose_a ? gemm::Operand{A.data(), A.rows(), 1} : gemm::Operand{A.data(), 1, A.rows()};
  const gemm::Operand b = transpose_b ? gemm::Operand{B.data(), B.rows(), 1} : gemm::Operand{B.data(), 1, B.rows()};
  MatF C = MatF::Constant(m, n, 1e30f);
  gemm::Epilogue e;
  if (with_epilogue) e = {bias.data(), true};
  gemm::product(m, n, k, a, b, {C.data(), 1, m}, e);
  const Eigen::MatrixXd Ad = transpose_a ? Eigen::MatrixXd(A.cast<double>().transpose()) : A.cast<double>();
  const Eigen::MatrixXd Bd = transpose_b ? Eigen::MatrixXd(B.cast<double>().transpose()) : B.cast<double>();
  Eigen::MatrixXd ref = Ad * Bd;
  if (with_epilogue) {
    ref.colwise() += bias.cast<double>().col(0);
    ref = ref.cwiseMax(0.0);
  }
  return ((C.cast<double>() - ref).array().abs() / (1.0 + ref.array().abs())).maxCoeff();
}

}  // namespace

class Td3GemmShapes : public testing::TestWithParam<std::tuple<int, int, int>> {};

TEST_P(Td3GemmShapes, ProductMatchesADoublePrecisionReferenceForEveryLayout) {
  const auto [m, n, k] = GetParam();
  for (bool ta : {false, true})
    for (bool tb : {false, true})
      for (bool ep : {false, true})
        EXPECT_LT(product_error(m, n, k, ta, tb, ep), 1e-4)
            << m << "x" << n << "x" << k << " transpose_a " << ta << " transpose_b " << tb << " epilogue " << ep;
}

INSTANTIATE_TEST_SUITE_P(NetworkAndOddShapes, Td3GemmShapes,
                         testing::Values(std::tuple{64, 256, 74}, std::tuple{74, 256, 64}, std::tuple{64, 74, 256},
                                         std::tuple{1, 256, 64}, std::tuple{2, 256, 64}, std::tuple{2, 64, 256},
                                         std::tuple{256, 256, 256}, std::tuple{17, 7, 5}, std::tuple{3, 3, 3},
                                         std::tuple{33, 13, 1}, std::tuple{100, 1, 9}, std::tuple{5, 20, 0}));

TEST(Td3Gemm, OverlappingTailTilesGiveTheSameBitsAsAFullTile) {
  // Rows 64..73 of a 74-row product come from a tile that overlaps rows 58..63: the
  // overlapped rows must equal those of the 64-row product exactly.
  const MatF A = random_matrix(74, 64, 4), B = random_matrix(64, 30, 5);
  MatF C74(74, 30), C64(64, 30);
  gemm::product(74, 30, 64, {A.data(), 1, 74}, {B.data(), 1, 64}, {C74.data(), 1, 74});
  gemm::product(64, 30, 64, {A.data(), 1, 74}, {B.data(), 1, 64}, {C64.data(), 1, 64});
  EXPECT_EQ(C74.topRows(64), C64);
}

TEST(Td3Gemm, TheMaskZeroesExactlyTheElementsWhoseMaskIsNotPositive) {
  // ReLU' in the backward pass: the masked product equals the plain one where the
  // mask is positive and is zero elsewhere, on the vector path and the scalar path.
  for (const int m : {74, 5}) {
    const MatF A = random_matrix(m, 64, 6), B = random_matrix(64, 30, 7), M = random_matrix(m, 30, 8);
    MatF plain(m, 30), masked(m, 30);
    gemm::product(m, 30, 64, {A.data(), 1, m}, {B.data(), 1, 64}, {plain.data(), 1, m});
    gemm::Epilogue e;
    e.mask = M.data();
    gemm::product(m, 30, 64, {A.data(), 1, m}, {B.data(), 1, 64}, {masked.data(), 1, m}, e);
    EXPECT_EQ(masked, (M.array() > 0.0f).select(plain, 0.0f).eval()) << m << " rows";
  }
}

TEST(Td3Gemm, TransposeCopiesEveryElementOfNonSquareBlocks) {
  // Full vector blocks, partial edge blocks on either side, and single rows or columns.
  for (auto [rows, cols] : {std::pair{37, 74}, {64, 74}, {256, 256}, {1, 64}, {64, 1}, {2, 256}, {17, 33}, {16, 16}}) {
    const MatF W = random_matrix(rows, cols, 9);
    MatF Wt(cols, rows);
    gemm::transpose(rows, cols, W.data(), Wt.data());
    EXPECT_EQ(Wt, W.transpose().eval()) << rows << " x " << cols;
  }
}

TEST(Td3Gemm, NarrowOutputsGiveTheSameBitsWhetherColumnsAreSummedTogetherOrAlone) {
  // m < vector width with A's rows and B's columns contiguous (the output layers' W X):
  // whole groups of columns share one lane transpose, single columns are summed alone.
  for (int m : {1, 2, 3})
    for (int k : {64, 67, 5, 256}) {
      const MatF A = random_matrix(k, m, 3);  // A^T stored: A's rows contiguous
      const MatF B = random_matrix(k, 41, 4);
      gemm::Epilogue e;
      const VecF bias = VecF::LinSpaced(m, -0.5f, 0.5f);
      e.bias = bias.data();
      MatF together(m, 41), alone(m, 41);
      gemm::product(m, 41, k, {A.data(), k, 1}, {B.data(), 1, k}, {together.data(), 1, m}, e);
      for (int j = 0; j < 41; ++j)
        gemm::product(m, 1, k, {A.data(), k, 1}, {B.data() + j * k, 1, k}, {alone.data() + j * m, 1, m}, e);
      EXPECT_EQ(together, alone) << m << " x 41 x " << k;
    }
}

// libxsmm (when built with it) must change times, never results: TD3 updates at the
// default 64x64 and at 256x256 give the same bits with the library on and off, and the
// library really ran (its kernels for these shapes are kept only when bit-identical).
TEST(Td3Gemm, TheLibraryChangesNoBitOfATd3Update) {
  if (!gemm::has_library()) GTEST_SKIP() << "built without libxsmm";
  for (const int hidden : {64, 256}) {
    Td3Hyper h;
    h.actor_hidden = h.critic_hidden = {hidden, hidden};
    h.batch = 64;
    h.learning_starts = 100;
    h.buffer_capacity = 1000;
    std::vector<std::vector<MatF>> weights;
    for (const bool on : {true, false}) {
      const bool before = gemm::use_library(on);
      const std::int64_t ran = gemm::library_products();
      Td3Agent agent(72, 2, h, 5);
      Rng rng(9);
      for (int t = 0; t < 200; ++t) {
        VecF s(72), a(2), s2(72);
        for (int i = 0; i < 72; ++i) s(i) = static_cast<float>(rng.normal()), s2(i) = static_cast<float>(rng.normal());
        a << static_cast<float>(rng.uniform(-1, 1)), static_cast<float>(rng.uniform(-1, 1));
        agent.remember(s, a, static_cast<float>(rng.normal()), s2, t % 50 == 49);
        if (agent.ready()) agent.update();
      }
      gemm::use_library(before);
      EXPECT_EQ(gemm::library_products() > ran, on) << "hidden " << hidden << ": library " << (on ? "on" : "off");
      std::vector<MatF> w;
      for (const Mlp* net : {&agent.actor(), &agent.critic1(), &agent.critic2()})
        for (const MatF& W : net->W()) w.push_back(W);
      weights.push_back(w);
    }
    ASSERT_EQ(weights[0].size(), weights[1].size());
    for (std::size_t i = 0; i < weights[0].size(); ++i)
      EXPECT_EQ(std::memcmp(weights[0][i].data(), weights[1][i].data(), sizeof(float) * weights[0][i].size()), 0)
          << "hidden " << hidden << ", layer " << i;
  }
}
