// The TD3 learning engine's MLP: gradients against finite differences, Adam
// against a hand-computed step, soft updates.
#include <gtest/gtest.h>

#include <cmath>

#include "util/rng.hpp"
#include "planners/td3/mlp.hpp"

using namespace uavvlc;
using namespace uavvlc::td3;

namespace {

// Loss L = sum_ij C_ij * out_ij for a fixed random C, so dL/dout = C.
double loss(const Mlp& net, MlpWorkspace& ws, const MatF& X, const MatF& C) {
  ws.act[0] = X;
  const MatF& y = net.forward(ws);
  return (y.cast<double>().array() * C.cast<double>().array()).sum();
}

void check_gradients(OutputActivation act) {
  Mlp net({5, 7, 6, 3}, act, 11);
  MlpWorkspace ws;
  const int B = 4;
  net.prepare(ws, B);
  Rng rng(3);
  MatF X(5, B), C(3, B);
  for (int i = 0; i < X.size(); ++i) X.data()[i] = static_cast<float>(rng.normal());
  for (int i = 0; i < C.size(); ++i) C.data()[i] = static_cast<float>(rng.normal());
  loss(net, ws, X, C);
  net.backward(ws, C, ParamGrad::write, InputGrad::write);
  const MatF input_grad = ws.input_grad;
  const float h = 1e-3f;  // small enough not to cross a ReLU kink, large enough for float
  int checked = 0;
  for (int k = 0; k < net.layers(); ++k) {
    for (int i = 0; i < net.W()[k].size(); ++i) {
      float& w = net.W()[k].data()[i];
      const float w0 = w;
      w = w0 + h;
      const double lp = loss(net, ws, X, C);
      w = w0 - h;
      const double lm = loss(net, ws, X, C);
      w = w0;
      const double fd = (lp - lm) / (2 * h);
      EXPECT_NEAR(net.dW()[k].data()[i], fd, 2e-3 + 2e-3 * std::abs(fd)) << "layer " << k << " W " << i;
      ++checked;
    }
    for (int i = 0; i < net.b()[k].size(); ++i) {
      float& b = net.b()[k](i);
      const float b0 = b;
      b = b0 + h;
      const double lp = loss(net, ws, X, C);
      b = b0 - h;
      const double lm = loss(net, ws, X, C);
      b = b0;
      EXPECT_NEAR(net.db()[k](i), (lp - lm) / (2 * h), 2e-3 + 2e-3 * std::abs((lp - lm) / (2 * h)));
    }
  }
  for (int i = 0; i < X.size(); ++i) {
    MatF Xp = X, Xm = X;
    Xp.data()[i] += h;
    Xm.data()[i] -= h;
    const double fd = (loss(net, ws, Xp, C) - loss(net, ws, Xm, C)) / (2 * h);
    EXPECT_NEAR(input_grad.data()[i], fd, 2e-3 + 2e-3 * std::abs(fd)) << "input " << i;
  }
  EXPECT_EQ(checked, 5 * 7 + 7 * 6 + 6 * 3);
}

}  // namespace

TEST(Td3Mlp, GradientsMatchFiniteDifferencesIdentityOutput) { check_gradients(OutputActivation::identity); }
TEST(Td3Mlp, GradientsMatchFiniteDifferencesTanhOutput) { check_gradients(OutputActivation::tanh); }

TEST(Td3Mlp, InitIsPyTorchUniformAndSeeded) {
  const Mlp a({64, 32, 2}, OutputActivation::tanh, 5), b({64, 32, 2}, OutputActivation::tanh, 5),
      c({64, 32, 2}, OutputActivation::tanh, 6);
  EXPECT_EQ(a.W()[0], b.W()[0]);
  EXPECT_NE(a.W()[0], c.W()[0]);
  EXPECT_LE(a.W()[0].cwiseAbs().maxCoeff(), 1.0f / 8.0f);
  EXPECT_GT(a.W()[0].cwiseAbs().maxCoeff(), 0.9f / 8.0f);
  EXPECT_EQ(a.parameter_count(), 64u * 32 + 32 + 32 * 2 + 2);
}

TEST(Td3Mlp, AdamMatchesTheHandComputedStep) {
  Mlp net({1, 1}, OutputActivation::identity, 1);
  net.W()[0](0, 0) = 1.0f;
  net.b()[0](0) = 0.0f;
  Adam opt(net, {0.1f, 0.9f, 0.999f, 1e-8f});
  // Two steps with gradients 2 and -1 for W, 0 for b.
  double m = 0, v = 0, w = 1.0;
  for (int t = 1; t <= 2; ++t) {
    const double g = t == 1 ? 2.0 : -1.0;
    net.dW()[0](0, 0) = static_cast<float>(g);
    net.db()[0](0) = 0.0f;
    opt.step(net);
    m = 0.9 * m + 0.1 * g;
    v = 0.999 * v + 0.001 * g * g;
    w -= 0.1 / (1 - std::pow(0.9, t)) * m / (std::sqrt(v) / std::sqrt(1 - std::pow(0.999, t)) + 1e-8);
  }
  EXPECT_NEAR(net.W()[0](0, 0), w, 1e-6);
  EXPECT_EQ(net.b()[0](0), 0.0f);
  EXPECT_EQ(opt.steps(), 2);
}

TEST(Td3Mlp, SoftUpdateMovesTargetByTau) {
  const Mlp src({2, 3, 1}, OutputActivation::identity, 1);
  Mlp dst({2, 3, 1}, OutputActivation::identity, 2);
  const MatF before = dst.W()[1];
  src.soft_update_into(dst, 0.25f);
  EXPECT_TRUE(dst.W()[1].isApprox(0.25f * src.W()[1] + 0.75f * before));
}

// Gradients set by hand: dW0 = 3 everywhere (6 entries), dW1 = 4 (3), db = 0: norm sqrt(54 + 48).
TEST(Td3Mlp, ClipGradientNormScalesOnlyAboveTheLimit) {
  Mlp net({2, 3, 1}, OutputActivation::identity, 1);
  const auto set = [&net] {
    net.dW()[0].setConstant(3.0f);
    net.dW()[1].setConstant(4.0f);
    for (auto& b : net.db()) b.setZero();
  };
  const double norm = std::sqrt(54.0 + 48.0);
  set();
  EXPECT_NEAR(net.clip_gradient_norm(0.0), norm, 1e-9);  // 0: measure only
  EXPECT_EQ(net.dW()[0](0, 0), 3.0f);
  EXPECT_NEAR(net.clip_gradient_norm(100.0), norm, 1e-9);  // below the limit: unchanged
  EXPECT_EQ(net.dW()[1](0, 0), 4.0f);
  EXPECT_NEAR(net.clip_gradient_norm(2.0), norm, 1e-9);
  EXPECT_NEAR(net.clip_gradient_norm(0.0), 2.0, 1e-5);  // the whole gradient scaled to norm 2 ...
  EXPECT_NEAR(net.dW()[0](0, 0) / net.dW()[1](0, 0), 0.75, 1e-6);  // ... keeping its direction
}

TEST(Td3Mlp, InputGradientRowsFromAnOffsetAreTheBitsOfTheFullGradient) {
  // The actor step asks only for the action rows of the critic's input gradient.
  Mlp net({74, 64, 64, 1}, OutputActivation::identity, 5);
  MlpWorkspace ws;
  net.prepare(ws, 40);
  Rng rng(9);
  for (int i = 0; i < ws.act[0].size(); ++i) ws.act[0].data()[i] = static_cast<float>(rng.normal());
  MatF dout(1, 40);
  for (int i = 0; i < dout.size(); ++i) dout.data()[i] = static_cast<float>(rng.normal());
  net.forward(ws);
  net.backward(ws, dout, ParamGrad::skip, InputGrad::write);
  const MatF full = ws.input_grad;
  ws.input_grad.setConstant(7.0f);
  net.backward(ws, dout, ParamGrad::skip, InputGrad::write, 72);
  EXPECT_EQ(ws.input_grad.bottomRows(2), full.bottomRows(2));
  EXPECT_EQ(ws.input_grad(0, 0), 7.0f);  // rows above the last vector are not computed
}
