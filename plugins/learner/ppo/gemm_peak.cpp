// The float GEMM peak of one core at the ppo update's shapes, for one ISA level: built once per
// level of LITHE_ISA_LEVELS (ppo_gemm_peak_<level>, not part of `all`), so `lithe bench
// learner`'s update_gflops can be set against the peak of the kernels the plugin really runs
// (the runner itself is portable and measures the SSE2 peak). Prints one JSON line.
//
//   ppo_gemm_peak_x86-64-v4 [WIDTH INPUT BATCH]   (default 256 768 64)
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "lithe/sdk/cpu_clock.h"

int main(int argc, char** argv) {
  const int width = argc > 1 ? std::atoi(argv[1]) : 256;
  const int input = argc > 2 ? std::atoi(argv[2]) : 768;
  const int batch = argc > 3 ? std::atoi(argv[3]) : 64;
  if (width <= 0 || input <= 0 || batch <= 0) {
    std::fprintf(stderr, "usage: %s [WIDTH INPUT BATCH] (positive integers)\n", argv[0]);
    return 2;
  }
  Eigen::setNbThreads(1);
  const Eigen::MatrixXf w = Eigen::MatrixXf::Random(width, input);
  const Eigen::MatrixXf x = Eigen::MatrixXf::Random(input, batch);
  const Eigen::MatrixXf d = Eigen::MatrixXf::Random(width, batch);
  Eigen::MatrixXf z(width, batch), dw = Eigen::MatrixXf::Zero(width, input);
  double forward = 0, weight_grad = 0;  // best GFLOP/s per CPU second
  for (int rep = 0; rep < 5; ++rep) {
    const int n = 200;
    double t0 = lithe::process_cpu_seconds();
    for (int i = 0; i < n; ++i) z.noalias() = w * x;  // the forward product
    double s = lithe::process_cpu_seconds() - t0;
    forward = std::max(forward, 2.0 * width * input * batch * n / s * 1e-9);
    t0 = lithe::process_cpu_seconds();
    for (int i = 0; i < n; ++i) dw.noalias() += d * x.transpose();  // the weight gradient
    s = lithe::process_cpu_seconds() - t0;
    weight_grad = std::max(weight_grad, 2.0 * width * input * batch * n / s * 1e-9);
  }
  if (!std::isfinite(z.sum() + dw.sum())) return 1;
  std::printf(
      "{\"simd\": \"%s\", \"width\": %d, \"input\": %d, \"batch\": %d, \"forward_gflops\": %.2f, "
      "\"weight_grad_gflops\": %.2f}\n",
      Eigen::SimdInstructionSetsInUse(), width, input, batch, forward, weight_grad);
  return 0;
}
