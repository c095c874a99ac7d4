#include "adam.h"

#include <Eigen/Core>
#include <cmath>

namespace lithe::ppo {

AdamState fresh_adam(const ActorCritic<float>& net) {
  AdamState a;
  a.m.assign(net.size(), 0.f);
  a.v.assign(net.size(), 0.f);
  a.steps.assign(net.tensors().size(), 0);
  return a;
}

// Global-norm clipping over the learning tensors (torch's clip_grad_norm_: the norm of the
// per-tensor float norms), then Adam as torch computes it (eps 1e-5 outside the bias-corrected
// square root). Eigen array expressions, so both passes run in the ISA variant's vector width.
void adam_step(ActorCritic<float>& net, Buffer<float>& grad, AdamState& adam, double lr,
               double max_grad_norm, const std::vector<uint8_t>& frozen) {
  using Arr = Eigen::Map<Eigen::ArrayXf>;
  const auto& tensors = net.tensors();
  auto view = [](Buffer<float>& v, const Tensor& t) {
    return Arr(v.data() + t.offset, static_cast<Eigen::Index>(t.size()));
  };
  double sq = 0;
  for (size_t k = 0; k < tensors.size(); ++k) {
    if (frozen[k]) continue;
    const double n = view(grad, tensors[k]).matrix().norm();
    sq += n * n;
  }
  const double norm = std::sqrt(sq);
  const float scale = max_grad_norm > 0 && norm > 0 && max_grad_norm / (norm + 1e-6) < 1.0
                          ? static_cast<float>(max_grad_norm / (norm + 1e-6))
                          : 1.0f;
  constexpr double beta1 = 0.9, beta2 = 0.999, eps = 1e-5;
  constexpr auto b1 = static_cast<float>(beta1), b2 = static_cast<float>(beta2),
                 c1 = static_cast<float>(1 - beta1), c2 = static_cast<float>(1 - beta2);
  for (size_t k = 0; k < tensors.size(); ++k) {
    if (frozen[k]) continue;
    const int64_t t = ++adam.steps[k];
    const double bc1 = 1.0 - std::pow(beta1, static_cast<double>(t));
    const double bc2 = 1.0 - std::pow(beta2, static_cast<double>(t));
    const auto step = static_cast<float>(lr / bc1);
    const auto sqrt_bc2 = static_cast<float>(std::sqrt(bc2));
    Arr g = view(grad, tensors[k]), m = view(adam.m, tensors[k]), v = view(adam.v, tensors[k]),
        p = view(net.params(), tensors[k]);
    if (scale != 1.0f) g *= scale;
    m = b1 * m + c1 * g;
    v = b2 * v + c2 * g * g;
    p -= step * m / (v.sqrt() / sqrt_bc2 + static_cast<float>(eps));
  }
}

}  // namespace lithe::ppo
