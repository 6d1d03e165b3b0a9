#pragma once
// A float32 multilayer perceptron on Eigen, written for TD3's small dense nets:
// ReLU hidden layers, an identity or tanh output, forward and backward over a batch
// held column-wise (one sample per column), and Adam exactly as PyTorch defines it.
//
// Speed: all batch buffers live in an MlpWorkspace that is sized once per batch size
// (Eigen's resize to the same size does not allocate), and the layer products are
// gemm::product's register-tiled kernels (gemm.hpp), which allocate nothing at any
// width, so a training step allocates nothing (with libxsmm: after the first update,
// which makes a kernel per shape). The bias and the ReLU are applied as
// each product's tile is stored.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace uavvlc::td3 {

using MatF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic>;  // column-major
using VecF = Eigen::Matrix<float, Eigen::Dynamic, 1>;

enum class OutputActivation { identity, tanh };

// Everything that changes per batch: activations and their gradients.
struct MlpWorkspace {
  std::vector<MatF> act;   // act[0] = input (in x B), act[k] = output of layer k
  const MatF* input = nullptr;  // when set, the input is read from here instead of act[0] (no copy)
  std::vector<MatF> grad;  // grad[k] = dLoss/d(pre-activation of layer k), k = 1..L
  MatF input_grad;         // dLoss/d(input) when asked for
  std::vector<MatF> Wt;    // Wt[k] = W_k^T (in x out), refreshed by each backward and narrow-output forward
};

// Named flags of Mlp::backward.
enum class ParamGrad { skip, write };   // write dW, db into the net's gradient buffers (overwrites them)
enum class InputGrad { skip, write };   // write ws.input_grad = dLoss/d(input)

class Mlp {
 public:
  Mlp() = default;
  // sizes = {in, hidden..., out}. PyTorch's nn.Linear default init: W, b ~ U(-1/sqrt(in), 1/sqrt(in)).
  Mlp(const std::vector<int>& sizes, OutputActivation out, std::uint64_t seed);

  int layers() const { return static_cast<int>(W_.size()); }
  std::size_t parameter_count() const;

  // Sizes ws for `batch` columns (no allocation when already that size).
  void prepare(MlpWorkspace& ws, int batch) const;
  // Forward over ws.act[0] (filled by the caller, in x B) or *ws.input. Returns the output (out x B).
  const MatF& forward(MlpWorkspace& ws) const;
  // Backward from dLoss/d(output) in `dout` (out x B), after forward on the same ws.
  // ParamGrad::write: dW, db into this net's gradient buffers (overwrites them);
  // InputGrad::write: also ws.input_grad = dLoss/d(input), only its rows from
  // `input_rows_from` on (rounded down to one vector; the rows above are left as they were).
  void backward(MlpWorkspace& ws, const MatF& dout, ParamGrad params, InputGrad input, int input_rows_from = 0);

  // Scales dW, db so that their joint L2 norm is at most max_norm (PyTorch's
  // clip_grad_norm_; max_norm <= 0: unchanged). Returns the norm before clipping.
  double clip_gradient_norm(double max_norm);

  // target <- tau * this + (1 - tau) * target (TD3's soft target update).
  void soft_update_into(Mlp& target, float tau) const;

  // Parameters and gradients, layer k: W (out x in), b (out).
  std::vector<MatF>& W() { return W_; }
  std::vector<VecF>& b() { return b_; }
  const std::vector<MatF>& W() const { return W_; }
  const std::vector<VecF>& b() const { return b_; }
  const std::vector<MatF>& dW() const { return dW_; }
  const std::vector<VecF>& db() const { return db_; }
  std::vector<MatF>& dW() { return dW_; }
  std::vector<VecF>& db() { return db_; }

 private:
  std::vector<int> sizes_;
  OutputActivation out_ = OutputActivation::identity;
  std::vector<MatF> W_, dW_;
  std::vector<VecF> b_, db_;
};

// Adam (Kingma & Ba) in PyTorch's form: p -= lr / bc1 * m / (sqrt(v) / sqrt(bc2) + eps).
struct AdamConfig {
  float lr = 3e-4f, beta1 = 0.9f, beta2 = 0.999f, eps = 1e-8f;
};

class Adam {
 public:
  Adam() = default;
  Adam(const Mlp& net, AdamConfig cfg);
  void step(Mlp& net);  // applies net.dW(), net.db()

  AdamConfig config() const { return cfg_; }
  std::int64_t steps() const { return t_; }
  // Moments, for checkpoints.
  std::vector<MatF>& mW() { return mW_; }
  std::vector<MatF>& vW() { return vW_; }
  std::vector<VecF>& mb() { return mb_; }
  std::vector<VecF>& vb() { return vb_; }
  void set_steps(std::int64_t t) { t_ = t; }

 private:
  AdamConfig cfg_;
  std::int64_t t_ = 0;
  std::vector<MatF> mW_, vW_;
  std::vector<VecF> mb_, vb_;
};

}  // namespace uavvlc::td3
