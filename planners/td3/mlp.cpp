#include "planners/td3/mlp.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "util/rng.hpp"
#include "planners/td3/gemm.hpp"

namespace uavvlc::td3 {

Mlp::Mlp(const std::vector<int>& sizes, OutputActivation out, std::uint64_t seed) : sizes_(sizes), out_(out) {
  if (sizes.size() < 2) throw std::invalid_argument("Mlp: needs at least an input and an output size");
  Rng rng(seed);
  const int L = static_cast<int>(sizes.size()) - 1;
  W_.resize(L);
  b_.resize(L);
  dW_.resize(L);
  db_.resize(L);
  for (int k = 0; k < L; ++k) {
    const int in = sizes[k], o = sizes[k + 1];
    const float bound = 1.0f / std::sqrt(static_cast<float>(in));
    W_[k].resize(o, in);
    b_[k].resize(o);
    for (int c = 0; c < in; ++c)
      for (int r = 0; r < o; ++r) W_[k](r, c) = static_cast<float>(rng.uniform(-bound, bound));
    for (int r = 0; r < o; ++r) b_[k](r) = static_cast<float>(rng.uniform(-bound, bound));
    dW_[k].setZero(o, in);
    db_[k].setZero(o);
  }
}

std::size_t Mlp::parameter_count() const {
  std::size_t n = 0;
  for (int k = 0; k < layers(); ++k) n += W_[k].size() + b_[k].size();
  return n;
}

void Mlp::prepare(MlpWorkspace& ws, int batch) const {
  const int L = layers();
  ws.act.resize(L + 1);
  ws.grad.resize(L + 1);
  ws.Wt.resize(L);
  for (int k = 0; k <= L; ++k) {
    ws.act[k].resize(sizes_[k], batch);
    ws.grad[k].resize(sizes_[k], batch);
  }
  for (int k = 0; k < L; ++k) ws.Wt[k].resize(sizes_[k], sizes_[k + 1]);
  ws.input_grad.resize(sizes_[0], batch);
}

namespace {
// Column-major (rows x cols) views for gemm::product.
gemm::Operand view(const MatF& m) { return {m.data(), 1, m.rows()}; }
gemm::Operand transposed_view(const MatF& m) { return {m.data(), m.rows(), 1}; }
gemm::Output out_view(MatF& m) { return {m.data(), 1, m.rows()}; }
}  // namespace

namespace {
const MatF& input_of(const MlpWorkspace& ws) { return ws.input ? *ws.input : ws.act[0]; }
}  // namespace

const MatF& Mlp::forward(MlpWorkspace& ws) const {
  const int L = layers();
  const MatF& x0 = input_of(ws);
  const int B = static_cast<int>(x0.cols());
  for (int k = 0; k < L; ++k) {
    MatF& z = ws.act[k + 1];
    const MatF& x = k == 0 ? x0 : ws.act[k];
    const int out = sizes_[k + 1], in = sizes_[k];
    const gemm::Epilogue e{b_[k].data(), k + 1 < L};  // bias, then ReLU on hidden layers
    if (out >= gemm::vector_width()) {
      gemm::product(out, B, in, view(W_[k]), view(x), out_view(z), e);
    } else {
      // A narrow output layer: dot products of W's rows (W^T's columns) with the inputs.
      gemm::transpose(out, in, W_[k].data(), ws.Wt[k].data());
      gemm::product(out, B, in, transposed_view(ws.Wt[k]), view(x), out_view(z), e);
    }
    if (k + 1 == L && out_ == OutputActivation::tanh) z = z.array().tanh().matrix();
  }
  return ws.act[L];
}

void Mlp::backward(MlpWorkspace& ws, const MatF& dout, ParamGrad params, InputGrad input, int input_rows_from) {
  const int L = layers();
  const int B = static_cast<int>(dout.cols());
  MatF& gL = ws.grad[L];
  if (out_ == OutputActivation::tanh)
    gL = dout.array() * (1.0f - ws.act[L].array().square());  // d tanh = 1 - y^2
  else
    gL = dout;
  for (int k = L - 1; k >= 0; --k) {
    const MatF& g = ws.grad[k + 1];
    const MatF& x = k == 0 ? input_of(ws) : ws.act[k];
    const int out = sizes_[k + 1], in = sizes_[k];
    if (params == ParamGrad::write) {
      // dW = g x^T: x^T (B x in) is x read with its strides swapped.
      gemm::product(out, in, B, view(g), transposed_view(x), out_view(dW_[k]));
      db_[k] = g.rowwise().sum();
    }
    if (k == 0 && input == InputGrad::skip) break;
    gemm::transpose(out, in, W_[k].data(), ws.Wt[k].data());
    if (k > 0) {
      // dX = W^T g, times ReLU' of the layer below (its output > 0), applied as stored.
      gemm::Epilogue relu_prime;
      relu_prime.mask = ws.act[k].data();
      gemm::product(in, B, out, view(ws.Wt[k]), view(g), out_view(ws.grad[k]), relu_prime);
    } else {
      // Only the rows asked for. Each element is the same chain of FMAs in every tile of
      // the kernel, so the rows computed are bit for bit those of the full product.
      int r0 = std::min(std::max(input_rows_from, 0), in);
      if (in - r0 < gemm::vector_width()) r0 = std::max(0, in - gemm::vector_width());
      gemm::product(in - r0, B, out, {ws.Wt[k].data() + r0, 1, in}, view(g), {ws.input_grad.data() + r0, 1, in});
    }
  }
}

double Mlp::clip_gradient_norm(double max_norm) {
  double sq = 0.0;
  for (int k = 0; k < layers(); ++k) sq += static_cast<double>(dW_[k].squaredNorm()) + db_[k].squaredNorm();
  const double norm = std::sqrt(sq);
  if (max_norm > 0.0 && norm > max_norm) {
    const auto scale = static_cast<float>(max_norm / (norm + 1e-6));  // PyTorch's 1e-6
    for (int k = 0; k < layers(); ++k) {
      dW_[k] *= scale;
      db_[k] *= scale;
    }
  }
  return norm;
}

void Mlp::soft_update_into(Mlp& target, float tau) const {
  for (int k = 0; k < layers(); ++k) {
    target.W_[k] = tau * W_[k] + (1.0f - tau) * target.W_[k];
    target.b_[k] = tau * b_[k] + (1.0f - tau) * target.b_[k];
  }
}

Adam::Adam(const Mlp& net, AdamConfig cfg) : cfg_(cfg) {
  for (int k = 0; k < net.layers(); ++k) {
    mW_.push_back(MatF::Zero(net.W()[k].rows(), net.W()[k].cols()));
    vW_.push_back(MatF::Zero(net.W()[k].rows(), net.W()[k].cols()));
    mb_.push_back(VecF::Zero(net.b()[k].size()));
    vb_.push_back(VecF::Zero(net.b()[k].size()));
  }
}

namespace {
template <class P, class M>
void adam_update(P& p, const P& g, M& m, M& v, float b1, float b2, float step, float inv_sqrt_bc2, float eps) {
  m = b1 * m + (1.0f - b1) * g;
  v.array() = b2 * v.array() + (1.0f - b2) * g.array().square();
  p.array() -= step * m.array() / (v.array().sqrt() * inv_sqrt_bc2 + eps);
}
}  // namespace

void Adam::step(Mlp& net) {
  ++t_;
  const float b1 = cfg_.beta1, b2 = cfg_.beta2;
  const float bc1 = 1.0f - std::pow(b1, static_cast<float>(t_));
  const float bc2 = 1.0f - std::pow(b2, static_cast<float>(t_));
  const float step = cfg_.lr / bc1, inv_sqrt_bc2 = 1.0f / std::sqrt(bc2);
  for (int k = 0; k < net.layers(); ++k) {
    adam_update(net.W()[k], net.dW()[k], mW_[k], vW_[k], b1, b2, step, inv_sqrt_bc2, cfg_.eps);
    adam_update(net.b()[k], net.db()[k], mb_[k], vb_[k], b1, b2, step, inv_sqrt_bc2, cfg_.eps);
  }
}

}  // namespace uavvlc::td3
