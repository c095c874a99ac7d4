#include "fp32_linear.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

using lithe::plugins::bert::fp32::cpu_has_avx512;
using lithe::plugins::bert::fp32::multiply;
using lithe::plugins::bert::fp32::PackedLinear;
using lithe::plugins::bert::fp32::Weights;

namespace {

struct Case {
  int64_t rows, out, in;
};

std::vector<float> random_floats(size_t n, std::mt19937& rng) {
  std::normal_distribution<float> d(0.0f, 1.0f);
  std::vector<float> v(n);
  for (auto& x : v) x = d(rng);
  return v;
}

// The plain product the kernel promises bit for bit: per output, the bias and then one fused
// multiply-add per input in order.
std::vector<float> plain(const std::vector<float>& x, int64_t x_stride, const std::vector<float>& w,
                         const float* bias, const Case& c) {
  std::vector<float> y;
  for (int64_t r = 0; r < c.rows; ++r)
    for (int64_t o = 0; o < c.out; ++o) {
      float s = bias ? bias[o] : 0.0f;
      for (int64_t k = 0; k < c.in; ++k) s = std::fma(x[r * x_stride + k], w[o * c.in + k], s);
      y.push_back(s);
    }
  return y;
}

// Around the kernel's blocks (6 rows, 64 outputs, 128 inputs, 96 rows a chunk) and bert's shapes.
const std::vector<Case> kCases = {{1, 1, 1},       {5, 17, 3},    {6, 64, 128},   {7, 65, 129},
                                  {13, 130, 257},  {97, 63, 100}, {11, 192, 768}, {4, 70, 3072},
                                  {200, 129, 255}, {2, 2304, 768}};

}  // namespace

TEST_CASE("fp32 kernel: equals the plain fused multiply-add loop bit for bit on odd shapes",
          "[encoder][bert]") {
  if (!cpu_has_avx512()) {  // Catch2 2 has no SKIP: a warning in the log, and nothing checked
    WARN("skipped: this CPU has no AVX-512, so bert's fp32 layers run on Eigen here");
    return;
  }
  std::mt19937 rng(5);
  for (const Case& c : kCases) {
    for (const bool with_bias : {true, false}) {
      INFO(c.rows << "x" << c.in << " by " << c.out << (with_bias ? " with bias" : ""));
      const int64_t x_stride = c.in + 3;  // rows of a wider matrix, as attention reads them
      const auto x = random_floats(static_cast<size_t>(c.rows * x_stride), rng);
      const auto w = random_floats(static_cast<size_t>(c.out * c.in), rng);
      const auto b = random_floats(static_cast<size_t>(c.out), rng);
      const float* bias = with_bias ? b.data() : nullptr;
      const Weights packed(w.data(), c.out, c.in);
      const int64_t y_stride = c.out + 5;
      std::vector<float> y(static_cast<size_t>(c.rows * y_stride), -7.0f);
      multiply(x.data(), x_stride, c.rows, packed, bias, y.data(), y_stride);
      std::vector<float> got;
      for (int64_t r = 0; r < c.rows; ++r) {
        got.insert(got.end(), y.begin() + r * y_stride, y.begin() + r * y_stride + c.out);
        for (int64_t o = c.out; o < y_stride; ++o)  // what lies beside the outputs is untouched
          REQUIRE(y[static_cast<size_t>(r * y_stride + o)] == -7.0f);
      }
      REQUIRE(got == plain(x, x_stride, w, bias, c));
    }
  }
}

TEST_CASE("fp32 linear: close to Eigen's product, and a row never depends on the others",
          "[encoder][bert]") {
  if (!cpu_has_avx512()) {
    WARN("skipped: this CPU has no AVX-512, so bert's fp32 layers run on Eigen here");
    return;
  }
  std::mt19937 rng(9);
  std::normal_distribution<float> d(0.0f, 1.0f);
  PackedLinear::Matrix w(200, 333), x(29, 333);
  for (auto* m : {&w, &x})
    for (Eigen::Index i = 0; i < m->size(); ++i) m->data()[i] = d(rng);
  const Eigen::RowVectorXf b = Eigen::RowVectorXf::LinSpaced(200, -1.0f, 1.0f);
  const PackedLinear linear(w, b);
  PackedLinear::Matrix y, one;
  linear.apply(x, y);
  const PackedLinear::Matrix exact = (x * w.transpose()).rowwise() + b;
  CHECK((y - exact).cwiseAbs().maxCoeff() < 1e-3f);  // sums of 333 unit normals: |y| about 18
  for (Eigen::Index r = 0; r < x.rows(); ++r) {
    linear.apply(x.row(r), one);
    REQUIRE(one == y.row(r));
  }
}
