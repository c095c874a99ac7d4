// bert's fp32 linear layers y = x w^T + b on a kernel of its own: the weights packed once at load
// (panels.h), and a register-blocked AVX-512 kernel (6 rows by 64 outputs in 24 zmm
// accumulators; inputs in blocks of 128, so a block of a panel, 32 KB, stays in L1 for every row
// tile) that ONNX Runtime's and Eigen's general GEMMs do not match on bert's shapes
// (docs/benchmarks.md, "bert against ONNX Runtime").
//
// Each output is the bias followed by one fused multiply-add per input, in the inputs' order,
// whatever the row count or blocking: a row's result depends on that row alone (batches give
// the vectors single calls give), and a plain loop of std::fma gives the same bits (the test).
// The x86-64-v4 variant runs this kernel when the CPU has AVX-512F; the other variants (and
// CPUs without it) keep Eigen's product.
#ifndef LITHE_PLUGINS_ENCODER_BERT_FP32_LINEAR_H_
#define LITHE_PLUGINS_ENCODER_BERT_FP32_LINEAR_H_

#include <Eigen/Core>
#include <cstdint>

#include "panels.h"

namespace lithe::plugins::bert::fp32 {

enum class Kernel { Eigen, Avx512 };

// Whether this CPU runs the AVX-512 kernel (AVX-512F).
bool cpu_has_avx512();
// AVX-512 in the x86-64-v4 variant on a CPU that has it, else Eigen.
Kernel default_kernel();

using Weights = Panels<float, 1>;

// y[r * y_stride + o] = bias[o] + sum over k of x[r * x_stride + k] * w[o, k], as the file comment
// says, for r < rows and o < w.out() (bias null: 0). The AVX-512 kernel; needs cpu_has_avx512().
void multiply(const float* x, int64_t x_stride, int64_t rows, const Weights& w, const float* bias,
              float* y, int64_t y_stride);

// A linear layer on the packed weights.
class PackedLinear {
 public:
  using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  PackedLinear(const Matrix& w, const Eigen::RowVectorXf& b);  // w [out, in], as torch stores it
  void apply(const Matrix& x, Matrix& y) const;                // y resized to [rows, out]

 private:
  Weights w_;
  Eigen::RowVectorXf b_;
};

}  // namespace lithe::plugins::bert::fp32

#endif  // LITHE_PLUGINS_ENCODER_BERT_FP32_LINEAR_H_
