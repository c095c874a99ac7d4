// bert's `precision: int8`: linear layers with int8 weights and activations and exact int32 sums.
//
// Weights are quantized once (symmetric, one scale per output channel: max |w| / 127) and packed;
// activations are quantized per row (per token, max |x| / 127) before each product; the int32
// sums are dequantized with both scales and the bias added in float. A row's result depends on
// that row alone, so batches give the vectors single calls give.
//
// Two kernels compute the same integer sums: a portable one, and AVX-512 VNNI (`vpdpbusd`, u8 x
// s8 in groups of 4: activations are shifted by 128 to unsigned and the shift taken back with
// 128 x each output's weight sum, which is exact). The x86-64-v4 variant uses VNNI when the CPU
// has it (x86-64-v4 does not imply it); the other variants use the portable kernel.
#ifndef LITHE_PLUGINS_ENCODER_BERT_INT8_LINEAR_H_
#define LITHE_PLUGINS_ENCODER_BERT_INT8_LINEAR_H_

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "panels.h"

namespace lithe::plugins::bert::int8 {

enum class Kernel { Portable, Vnni };

// Whether this CPU runs the VNNI kernel (AVX-512 F, BW and VNNI).
bool cpu_has_vnni();
// VNNI in the x86-64-v4 variant on a CPU that has it, else portable.
Kernel default_kernel();

// s8 weights [out, in] in the kernels' layout (panels.h, groups of 4 inputs: one 32-bit lane
// each), with each output's shift.
class PackedWeights : public Panels<int8_t, 4> {
 public:
  PackedWeights(const int8_t* w, int64_t out, int64_t in);  // w row-major
  // Per output: 128 x the sum of its weights, what shifting the activations by 128 adds.
  const int32_t* shifts() const { return shifts_.data(); }

 private:
  std::vector<int32_t> shifts_;
};

// acc[r * out_padded + o] = sum over k of x[r * in_padded + k] * w[o, k], for r < rows and every
// padded output (x: s8 rows of in_padded, the padding zero). Exact in int32 for in < 2^16.
void multiply(const int8_t* x, int64_t rows, const PackedWeights& w, int32_t* acc,
              Kernel kernel = default_kernel());

// A float linear layer y = x w^T + b computed in int8 as the file comment says.
class QuantizedLinear {
 public:
  using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  // Buffers apply() reuses from call to call (one per thread at a time).
  struct Scratch {
    std::vector<int8_t> x;
    std::vector<float> row_scale;
    std::vector<int32_t> acc;
  };
  QuantizedLinear(const Matrix& w, const Eigen::RowVectorXf& b);
  void apply(const Matrix& x, Matrix& y, Scratch& scratch) const;  // y resized to [rows, out]

 private:
  std::vector<float> scale_;  // per output (before w_: its initialiser fills it)
  PackedWeights w_;
  Eigen::RowVectorXf b_;
};

}  // namespace lithe::plugins::bert::int8

#endif  // LITHE_PLUGINS_ENCODER_BERT_INT8_LINEAR_H_
