// The ppo learner's actor-critic network: MLP trunks on the observation vector, two categorical
// heads (primitive, object) or one joint head over every (primitive, object) pair, and a scalar
// value head, with an exact backward pass.
//
// Every parameter lives in one flat buffer (so Adam, gradient clipping, checkpoints and transfer
// are loops over arrays); tensors are views into it, listed in `tensors()` with their role.
// Batches are columns: the input is D x B, dense or sparse (the first layer then costs
// nonzeros x width forwards and backwards). Templated on the scalar so tests can check the
// gradients in double; the learner runs in float.
#ifndef LITHE_PLUGINS_LEARNER_PPO_POLICY_H_
#define LITHE_PLUGINS_LEARNER_PPO_POLICY_H_

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace lithe::ppo {

template <class T>
using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
template <class T>
using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1>;
template <class T>
using Row = Eigen::Matrix<T, 1, Eigen::Dynamic>;
// The learner's float buffers, allocated at Eigen's packet alignment. Eigen splits a map into a
// scalar head, packets and a scalar tail at a place that depends on the address, and the two
// paths round differently (FMA against multiply-add, and the order of reductions), so with
// std::vector's heap-dependent addresses the same seed gave different last bits from run to run.
// Aligned, the split is the same in every run. (Buffers only scalar loops read use it too: one
// type for all of them, rather than a choice per buffer.)
template <class T>
using Buffer = std::vector<T, Eigen::aligned_allocator<T>>;

enum class Activation : int32_t { Tanh = 0, Relu = 1 };
enum class ObjectHead : int32_t { Index = 0, Name = 1 };

struct Architecture {
  int32_t input_dim = 0;
  std::vector<int32_t> pi{64, 64}, vf{64, 64};  // hidden widths; shared trunk uses pi
  bool share_features = false;
  Activation activation = Activation::Tanh;
  int32_t n_primitives = 7;
  int32_t n_objects = 0;
  ObjectHead object_head = ObjectHead::Index;
  int32_t name_dim = 0;  // object-name vector dimension (name head only)
  // One categorical over n_primitives x n_objects (action p * n_objects + o, SB3's
  // Discrete(P x O)) instead of the primitive and object heads; object_head must be index.
  bool joint_action = false;
  // Logits of the first head: n_primitives, or every pair with a joint head.
  int32_t first_head_size() const { return joint_action ? n_primitives * n_objects : n_primitives; }
  bool operator==(const Architecture& o) const {
    return input_dim == o.input_dim && pi == o.pi && vf == o.vf &&
           share_features == o.share_features && activation == o.activation &&
           n_primitives == o.n_primitives && n_objects == o.n_objects &&
           object_head == o.object_head && name_dim == o.name_dim && joint_action == o.joint_action;
  }
};

// "[64, 64]": hidden widths as messages show them.
inline std::string widths_text(const std::vector<int32_t>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s + "]";
}

// What a tensor is, for initialisation gains, transfer and freezing.
enum class Role : int32_t {
  ActorTrunk,   // hidden layers only the actor uses
  CriticTrunk,  // hidden layers only the critic uses
  SharedTrunk,  // share_features: hidden layers of both
  PrimitiveHead,
  ObjectHead,  // index: one logit per object; name: the projection onto name vectors
  ValueHead,
  ActionHead,  // joint_action: one logit per (primitive, object) pair
};

struct Tensor {
  std::string name;
  Role role;
  size_t offset, rows, cols;
  bool bias;
  size_t size() const { return rows * cols; }
};

// Column-major batch of inputs, dense or sparse (CSR by column, indices increasing).
template <class T>
struct Batch {
  bool sparse = false;
  Mat<T> dense;                 // D x B when dense
  std::vector<int64_t> start;   // sparse: column b is [start[b], start[b+1])
  std::vector<uint32_t> index;  // row indices
  Buffer<T> value;
  Eigen::Index cols() const {
    return sparse ? static_cast<Eigen::Index>(start.size()) - 1 : dense.cols();
  }
  void clear_sparse() {
    start.assign(1, 0);
    index.clear();
    value.clear();
  }
};

// Activations of one forward pass, kept for the backward pass. With a joint head,
// primitive_logits holds the n_primitives x n_objects joint logits and object_logits is empty.
template <class T>
struct Forward {
  std::vector<Mat<T>> actor, critic;  // post-activation outputs of each hidden layer
  Mat<T> primitive_logits, object_logits, projection;
  Row<T> value;
};

// Gradients flowing into the network's outputs.
template <class T>
struct OutputGrad {
  Mat<T> primitive_logits, object_logits;
  Row<T> value;
};

template <class T>
class ActorCritic {
 public:
  ActorCritic() = default;
  explicit ActorCritic(const Architecture& arch) : arch_(arch), tensors_(layout(arch)) {
    const Tensor& last = tensors_.back();
    params_.assign(last.offset + last.size(), T(0));
  }

  // The tensors an architecture has, in buffer order, without allocating them (the checkpoint
  // reader checks their sizes against the file first). Throws std::invalid_argument for an
  // architecture no network has.
  static std::vector<Tensor> layout(const Architecture& arch) {
    if (arch.input_dim <= 0) throw std::invalid_argument("input dimension must be positive");
    if (arch.pi.empty() || (!arch.share_features && arch.vf.empty()))
      throw std::invalid_argument("net_arch needs at least one hidden layer for pi and vf");
    if (arch.share_features && arch.vf != arch.pi)
      throw std::invalid_argument("share_features needs net_arch_vf equal to net_arch_pi");
    if (arch.object_head == ObjectHead::Name && arch.name_dim <= 0)
      throw std::invalid_argument("object_head name needs the encoder's dimension");
    if (arch.joint_action && arch.object_head != ObjectHead::Index)
      throw std::invalid_argument("a joint action head needs object_head index");
    std::vector<Tensor> tensors;
    size_t off = 0;
    auto add = [&](std::string name, Role role, size_t rows, size_t cols, bool bias) {
      tensors.push_back({std::move(name), role, off, rows, cols, bias});
      off += rows * cols;
    };
    auto trunk = [&](const char* tag, Role role, const std::vector<int32_t>& widths) {
      size_t in = static_cast<size_t>(arch.input_dim);
      for (size_t l = 0; l < widths.size(); ++l) {
        const auto out = static_cast<size_t>(widths[l]);
        add(std::string(tag) + "." + std::to_string(l) + ".weight", role, out, in, false);
        add(std::string(tag) + "." + std::to_string(l) + ".bias", role, out, 1, true);
        in = out;
      }
    };
    if (arch.share_features) {
      trunk("shared", Role::SharedTrunk, arch.pi);
    } else {
      trunk("pi", Role::ActorTrunk, arch.pi);
      trunk("vf", Role::CriticTrunk, arch.vf);
    }
    const auto hp = static_cast<size_t>(arch.pi.back());
    const auto hv = static_cast<size_t>(arch.share_features ? arch.pi.back() : arch.vf.back());
    if (arch.joint_action) {
      const auto na = static_cast<size_t>(arch.n_primitives) * static_cast<size_t>(arch.n_objects);
      add("action_net.weight", Role::ActionHead, na, hp, false);
      add("action_net.bias", Role::ActionHead, na, 1, true);
    } else {
      add("primitive_net.weight", Role::PrimitiveHead, static_cast<size_t>(arch.n_primitives), hp,
          false);
      add("primitive_net.bias", Role::PrimitiveHead, static_cast<size_t>(arch.n_primitives), 1,
          true);
    }
    if (arch.joint_action) {
      // no object head
    } else if (arch.object_head == ObjectHead::Index) {
      add("object_net.weight", Role::ObjectHead, static_cast<size_t>(arch.n_objects), hp, false);
      add("object_net.bias", Role::ObjectHead, static_cast<size_t>(arch.n_objects), 1, true);
    } else {
      add("object_projection.weight", Role::ObjectHead, static_cast<size_t>(arch.name_dim), hp,
          false);
    }
    add("value_net.weight", Role::ValueHead, 1, hv, false);
    add("value_net.bias", Role::ValueHead, 1, 1, true);
    return tensors;
  }

  const Architecture& arch() const { return arch_; }
  const std::vector<Tensor>& tensors() const { return tensors_; }
  Buffer<T>& params() { return params_; }
  const Buffer<T>& params() const { return params_; }
  size_t size() const { return params_.size(); }
  bool actor_uses(Role r) const {
    return r == Role::ActorTrunk || r == Role::SharedTrunk || r == Role::PrimitiveHead ||
           r == Role::ObjectHead || r == Role::ActionHead;
  }

  // Object-name vectors (name_dim x n_objects) for object_head name; not parameters.
  void set_name_vectors(Mat<T> names) { names_ = std::move(names); }
  const Mat<T>& name_vectors() const { return names_; }

  // SB3's ortho_init: orthogonal weights with gain sqrt(2) (hidden), 0.01 (actor outputs),
  // 1 (value output); zero biases.
  void initialise(std::mt19937_64& rng) {
    for (const Tensor& t : tensors_) initialise(t, rng);
  }
  void initialise(const Tensor& t, std::mt19937_64& rng) {
    auto w = map(params_, t);
    if (t.bias) {
      w.setZero();
      return;
    }
    const double gain = t.role == Role::ValueHead ? 1.0
                        : (t.role == Role::PrimitiveHead || t.role == Role::ObjectHead ||
                           t.role == Role::ActionHead)
                            ? 0.01
                            : std::sqrt(2.0);
    orthogonal(w, gain, rng);
  }

  // Forward pass over a batch; fills f.
  void forward(const Batch<T>& x, Forward<T>& f) const {
    const Eigen::Index B = x.cols();
    size_t ti = 0;
    auto run_trunk = [&](const std::vector<int32_t>& widths, std::vector<Mat<T>>& out) {
      out.resize(widths.size());
      for (size_t l = 0; l < widths.size(); ++l) {
        auto W = cmap(params_, tensors_[ti]);
        auto b = cmap(params_, tensors_[ti + 1]).col(0);
        ti += 2;
        Mat<T>& z = out[l];
        if (l == 0 && x.sparse) {
          z.resize(W.rows(), B);
          for (Eigen::Index c = 0; c < B; ++c) {
            auto zc = z.col(c);
            zc = b;
            for (int64_t k = x.start[static_cast<size_t>(c)];
                 k < x.start[static_cast<size_t>(c) + 1]; ++k)
              zc.noalias() +=
                  x.value[static_cast<size_t>(k)] * W.col(x.index[static_cast<size_t>(k)]);
          }
        } else {
          z.noalias() = W * (l == 0 ? x.dense : out[l - 1]);
          z.colwise() += b;
        }
        activate(z);
      }
    };
    if (arch_.share_features) {
      run_trunk(arch_.pi, f.actor);
      f.critic.clear();
    } else {
      run_trunk(arch_.pi, f.actor);
      run_trunk(arch_.vf, f.critic);
    }
    const Mat<T>& hp = f.actor.back();
    const Mat<T>& hv = arch_.share_features ? f.actor.back() : f.critic.back();
    f.primitive_logits.noalias() = cmap(params_, tensors_[ti]) * hp;
    f.primitive_logits.colwise() += cmap(params_, tensors_[ti + 1]).col(0);
    ti += 2;
    if (arch_.joint_action) {
      f.object_logits.resize(0, B);
    } else if (arch_.object_head == ObjectHead::Index) {
      f.object_logits.noalias() = cmap(params_, tensors_[ti]) * hp;
      f.object_logits.colwise() += cmap(params_, tensors_[ti + 1]).col(0);
      ti += 2;
    } else {
      f.projection.noalias() = cmap(params_, tensors_[ti]) * hp;
      f.object_logits.noalias() = names_.transpose() * f.projection;
      ti += 1;
    }
    f.value.noalias() = cmap(params_, tensors_[ti]) * hv;
    f.value.array() += params_[tensors_[ti + 1].offset];
  }

  // Backward pass: accumulates d(loss)/d(params) into grad (same layout as params()).
  void backward(const Batch<T>& x, const Forward<T>& f, const OutputGrad<T>& g,
                Buffer<T>& grad) const {
    if (grad.size() != params_.size()) grad.assign(params_.size(), T(0));
    const size_t n_trunk = 2 * (arch_.pi.size() + (arch_.share_features ? 0 : arch_.vf.size()));
    size_t ti = n_trunk;
    const Mat<T>& hp = f.actor.back();
    const Mat<T>& hv = arch_.share_features ? f.actor.back() : f.critic.back();
    Mat<T> d_actor, d_critic;
    // primitive head
    {
      auto W = cmap(params_, tensors_[ti]);
      map(grad, tensors_[ti]).noalias() += g.primitive_logits * hp.transpose();
      map(grad, tensors_[ti + 1]).col(0) += g.primitive_logits.rowwise().sum();
      d_actor.noalias() = W.transpose() * g.primitive_logits;
      ti += 2;
    }
    if (arch_.joint_action) {
      // the first head was the whole actor output
    } else if (arch_.object_head == ObjectHead::Index) {
      auto W = cmap(params_, tensors_[ti]);
      map(grad, tensors_[ti]).noalias() += g.object_logits * hp.transpose();
      map(grad, tensors_[ti + 1]).col(0) += g.object_logits.rowwise().sum();
      d_actor.noalias() += W.transpose() * g.object_logits;
      ti += 2;
    } else {
      auto W = cmap(params_, tensors_[ti]);
      const Mat<T> d_projection = names_ * g.object_logits;
      map(grad, tensors_[ti]).noalias() += d_projection * hp.transpose();
      d_actor.noalias() += W.transpose() * d_projection;
      ti += 1;
    }
    {
      auto W = cmap(params_, tensors_[ti]);
      map(grad, tensors_[ti]).noalias() += g.value * hv.transpose();
      grad[tensors_[ti + 1].offset] += g.value.sum();
      if (arch_.share_features)
        d_actor.noalias() += W.transpose() * g.value;
      else
        d_critic.noalias() = W.transpose() * g.value;
    }
    // trunks, last layer first
    auto back_trunk = [&](size_t first_tensor, const std::vector<Mat<T>>& h, Mat<T>& d) {
      for (size_t l = h.size(); l-- > 0;) {
        const Tensor& tw = tensors_[first_tensor + 2 * l];
        const Tensor& tb = tensors_[first_tensor + 2 * l + 1];
        activation_grad(h[l], d);  // d is now d(loss)/d(pre-activation)
        map(grad, tb).col(0) += d.rowwise().sum();
        if (l == 0) {
          auto dW = map(grad, tw);
          if (x.sparse) {
            for (Eigen::Index c = 0; c < d.cols(); ++c)
              for (int64_t k = x.start[static_cast<size_t>(c)];
                   k < x.start[static_cast<size_t>(c) + 1]; ++k)
                dW.col(x.index[static_cast<size_t>(k)]).noalias() +=
                    x.value[static_cast<size_t>(k)] * d.col(c);
          } else {
            dW.noalias() += d * x.dense.transpose();
          }
        } else {
          map(grad, tw).noalias() += d * h[l - 1].transpose();
          Mat<T> below = cmap(params_, tw).transpose() * d;
          d.swap(below);
        }
      }
    };
    back_trunk(0, f.actor, d_actor);
    if (!arch_.share_features) back_trunk(2 * arch_.pi.size(), f.critic, d_critic);
  }

  static Eigen::Map<Mat<T>> map(Buffer<T>& buf, const Tensor& t) {
    return {buf.data() + t.offset, static_cast<Eigen::Index>(t.rows),
            static_cast<Eigen::Index>(t.cols)};
  }
  static Eigen::Map<const Mat<T>> cmap(const Buffer<T>& buf, const Tensor& t) {
    return {buf.data() + t.offset, static_cast<Eigen::Index>(t.rows),
            static_cast<Eigen::Index>(t.cols)};
  }

 private:
  void activate(Mat<T>& z) const {
    if (arch_.activation == Activation::Tanh)
      z = z.array().tanh();
    else
      z = z.array().max(T(0));
  }
  // d *= activation'(pre) expressed through the output h.
  void activation_grad(const Mat<T>& h, Mat<T>& d) const {
    if (arch_.activation == Activation::Tanh)
      d.array() *= T(1) - h.array().square();
    else
      d.array() *= (h.array() > T(0)).template cast<T>();
  }

  // torch.nn.init.orthogonal_'s construction: QR of a Gaussian matrix, signs fixed by R's
  // diagonal, transposed when the matrix is wide.
  static void orthogonal(Eigen::Map<Mat<T>> w, double gain, std::mt19937_64& rng) {
    const Eigen::Index r = w.rows(), c = w.cols();
    const bool wide = r < c;
    Mat<double> a(wide ? c : r, wide ? r : c);
    for (Eigen::Index j = 0; j < a.cols(); ++j)
      for (Eigen::Index i = 0; i < a.rows(); ++i) a(i, j) = normal(rng);
    Eigen::HouseholderQR<Mat<double>> qr(a);
    Mat<double> q = qr.householderQ() * Mat<double>::Identity(a.rows(), a.cols());
    const Mat<double> rr = qr.matrixQR().topRows(a.cols()).template triangularView<Eigen::Upper>();
    for (Eigen::Index j = 0; j < a.cols(); ++j)
      if (rr(j, j) < 0) q.col(j) = -q.col(j);
    if (wide) q.transposeInPlace();
    w = (gain * q).template cast<T>();
  }

  // Box-Muller on the generator's raw bits: the same numbers on every standard library.
  static double normal(std::mt19937_64& rng) {
    const double u1 = (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53;
    const double u2 = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

  Architecture arch_;
  std::vector<Tensor> tensors_;
  Buffer<T> params_;
  Mat<T> names_;
};

}  // namespace lithe::ppo

#endif  // LITHE_PLUGINS_LEARNER_PPO_POLICY_H_
