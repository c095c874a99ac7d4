#include "int8_linear.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define LITHE_BERT_HAS_VNNI_KERNEL 1
// The VNNI kernel is compiled in every variant (so the tests of the portable build can compare
// it with the portable kernel) and run only where cpu_has_vnni() says the CPU has it.
#define LITHE_BERT_VNNI_TARGET __attribute__((target("avx512f,avx512bw,avx512vnni")))
#endif

namespace lithe::plugins::bert::int8 {

namespace {

constexpr int64_t kPanel = PackedWeights::kPanel, kGroup = PackedWeights::kGroup;
constexpr int64_t kPanelBytes = PackedWeights::kGroupSize;  // one group of a panel: 4 zmm

// The portable kernel on the packed layout: per row and panel, 64 int32 sums.
void multiply_portable(const int8_t* x, int64_t rows, const PackedWeights& w, int32_t* acc) {
  const int64_t groups = w.groups(), stride = w.in_padded(), out = w.out_padded();
  for (int64_t p = 0; p * kPanel < out; ++p) {
    const int8_t* panel = w.panel(p);
    for (int64_t r = 0; r < rows; ++r) {
      const int8_t* xr = x + r * stride;
      int32_t sum[kPanel] = {};
      for (int64_t g = 0; g < groups; ++g) {
        const int8_t* wg = panel + g * kPanelBytes;
        const int32_t x0 = xr[g * 4], x1 = xr[g * 4 + 1], x2 = xr[g * 4 + 2], x3 = xr[g * 4 + 3];
        for (int64_t j = 0; j < kPanel; ++j)
          sum[j] += x0 * wg[j * 4] + x1 * wg[j * 4 + 1] + x2 * wg[j * 4 + 2] + x3 * wg[j * 4 + 3];
      }
      std::copy(sum, sum + kPanel, acc + r * out + p * kPanel);
    }
  }
}

#ifdef LITHE_BERT_HAS_VNNI_KERNEL
constexpr int64_t kTileRows = 6;  // 24 accumulators, 4 weights and a broadcast: 29 zmm registers

// One row's 64 sums, as 4 registers of 16 (named, so that the compiler keeps them in registers).
struct RowSums {
  __m512i a, b, c, d;
};

// acc += u8 u x s8 w in groups of 4. As inline assembly: GCC 12 moves and spills the accumulators
// of _mm512_dpbusd_epi32 on every step (half the speed).
LITHE_BERT_VNNI_TARGET inline __m512i dpbusd(__m512i acc, __m512i u, __m512i w) {
  asm("vpdpbusd %2, %1, %0" : "+v"(acc) : "v"(u), "v"(w));
  return acc;
}

LITHE_BERT_VNNI_TARGET inline void add_group(RowSums& s, const int8_t* x, __m512i sign, __m512i w0,
                                             __m512i w1, __m512i w2, __m512i w3) {
  int32_t four = 0;
  std::memcpy(&four, x, sizeof four);
  // vpdpbusd multiplies unsigned by signed bytes: x + 128 is x with its sign bit flipped.
  const __m512i u = _mm512_xor_si512(_mm512_set1_epi32(four), sign);
  s.a = dpbusd(s.a, u, w0);
  s.b = dpbusd(s.b, u, w1);
  s.c = dpbusd(s.c, u, w2);
  s.d = dpbusd(s.d, u, w3);
}

LITHE_BERT_VNNI_TARGET inline void store_row(const RowSums& s, const int32_t* shift, int32_t* acc) {
  _mm512_storeu_si512(acc, _mm512_sub_epi32(s.a, _mm512_loadu_si512(shift)));
  _mm512_storeu_si512(acc + 16, _mm512_sub_epi32(s.b, _mm512_loadu_si512(shift + 16)));
  _mm512_storeu_si512(acc + 32, _mm512_sub_epi32(s.c, _mm512_loadu_si512(shift + 32)));
  _mm512_storeu_si512(acc + 48, _mm512_sub_epi32(s.d, _mm512_loadu_si512(shift + 48)));
}

// 6 rows of x by one panel of 64 outputs; the shift by 128 taken back with w's shifts.
LITHE_BERT_VNNI_TARGET void vnni_tile(const int8_t* x, int64_t stride, const int8_t* panel,
                                      int64_t groups, const int32_t* shift, int32_t* acc,
                                      int64_t acc_stride) {
  const __m512i sign = _mm512_set1_epi32(static_cast<int32_t>(0x80808080u));
  const __m512i zero = _mm512_setzero_si512();
  RowSums s0{zero, zero, zero, zero}, s1 = s0, s2 = s0, s3 = s0, s4 = s0, s5 = s0;
  for (int64_t g = 0; g < groups; ++g) {
    const int8_t* wg = panel + g * kPanelBytes;
    const __m512i w0 = _mm512_loadu_si512(wg), w1 = _mm512_loadu_si512(wg + 64);
    const __m512i w2 = _mm512_loadu_si512(wg + 128), w3 = _mm512_loadu_si512(wg + 192);
    const int8_t* xg = x + g * kGroup;
    add_group(s0, xg, sign, w0, w1, w2, w3);
    add_group(s1, xg + stride, sign, w0, w1, w2, w3);
    add_group(s2, xg + 2 * stride, sign, w0, w1, w2, w3);
    add_group(s3, xg + 3 * stride, sign, w0, w1, w2, w3);
    add_group(s4, xg + 4 * stride, sign, w0, w1, w2, w3);
    add_group(s5, xg + 5 * stride, sign, w0, w1, w2, w3);
  }
  store_row(s0, shift, acc);
  store_row(s1, shift, acc + acc_stride);
  store_row(s2, shift, acc + 2 * acc_stride);
  store_row(s3, shift, acc + 3 * acc_stride);
  store_row(s4, shift, acc + 4 * acc_stride);
  store_row(s5, shift, acc + 5 * acc_stride);
}

// Row tiles of 6; the last rows through a zero-padded copy of 6 rows.
LITHE_BERT_VNNI_TARGET void multiply_vnni(const int8_t* x, int64_t rows, const PackedWeights& w,
                                          int32_t* acc) {
  const int64_t groups = w.groups(), stride = w.in_padded(), out = w.out_padded();
  const int64_t whole = rows / kTileRows * kTileRows, rest = rows - whole;
  std::vector<int8_t> tail_x(static_cast<size_t>(kTileRows * stride), 0);
  std::vector<int32_t> tail_acc(static_cast<size_t>(kTileRows * kPanel));
  std::copy(x + whole * stride, x + rows * stride, tail_x.begin());
  for (int64_t p = 0; p * kPanel < out; ++p) {
    const int8_t* panel = w.panel(p);
    const int32_t* s = w.shifts() + p * kPanel;
    for (int64_t r = 0; r < whole; r += kTileRows)
      vnni_tile(x + r * stride, stride, panel, groups, s, acc + r * out + p * kPanel, out);
    if (rest == 0) continue;
    vnni_tile(tail_x.data(), stride, panel, groups, s, tail_acc.data(), kPanel);
    for (int64_t r = 0; r < rest; ++r)
      std::copy_n(tail_acc.data() + r * kPanel, kPanel, acc + (whole + r) * out + p * kPanel);
  }
}
#endif

}  // namespace

bool cpu_has_vnni() {
#ifdef LITHE_BERT_HAS_VNNI_KERNEL
  static const bool has = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                          __builtin_cpu_supports("avx512vnni");
  return has;
#else
  return false;
#endif
}

Kernel default_kernel() {
#if defined(LITHE_BERT_HAS_VNNI_KERNEL) && defined(__AVX512F__)
  return cpu_has_vnni() ? Kernel::Vnni : Kernel::Portable;
#else
  return Kernel::Portable;
#endif
}

PackedWeights::PackedWeights(const int8_t* w, int64_t out, int64_t in)
    : Panels(w, out, in), shifts_(static_cast<size_t>(out_padded()), 0) {
  if (in >= (int64_t{1} << 16)) throw std::invalid_argument("int8: 2^16 inputs or more");
  for (int64_t o = 0; o < out; ++o)
    for (int64_t k = 0; k < in; ++k) shifts_[static_cast<size_t>(o)] += 128 * w[o * in + k];
}

void multiply(const int8_t* x, int64_t rows, const PackedWeights& w, int32_t* acc, Kernel kernel) {
  if (kernel == Kernel::Vnni) {
#ifdef LITHE_BERT_HAS_VNNI_KERNEL
    if (!cpu_has_vnni()) throw std::logic_error("int8: the VNNI kernel on a CPU without VNNI");
    multiply_vnni(x, rows, w, acc);
    return;
#else
    throw std::logic_error("int8: no VNNI kernel in this build");
#endif
  }
  multiply_portable(x, rows, w, acc);
}

namespace {

// Symmetric quantization of n floats with the scale max |v| / 127 (0 for a row of zeros),
// rounding half away from zero; vectorised (Eigen's max, a truncating conversion).
float quantize(const float* v, int64_t n, int8_t* q) {
  const Eigen::Map<const Eigen::ArrayXf> a(v, n);
  const float top = a.abs().maxCoeff();
  if (top == 0) {
    std::fill(q, q + n, int8_t{0});
    return 0;
  }
  const float inv = 127.0f / top;
  for (int64_t i = 0; i < n; ++i) {
    const float t = v[i] * inv;
    const auto r = static_cast<int32_t>(t + (t < 0 ? -0.5f : 0.5f));
    q[i] = static_cast<int8_t>(std::clamp(r, -127, 127));
  }
  return top / 127.0f;
}

PackedWeights quantized_weights(const QuantizedLinear::Matrix& w, std::vector<float>& scale) {
  std::vector<int8_t> q(static_cast<size_t>(w.size()));
  scale.resize(static_cast<size_t>(w.rows()));
  for (Eigen::Index o = 0; o < w.rows(); ++o)
    scale[static_cast<size_t>(o)] = quantize(w.row(o).data(), w.cols(), q.data() + o * w.cols());
  return {q.data(), w.rows(), w.cols()};
}

}  // namespace

QuantizedLinear::QuantizedLinear(const Matrix& w, const Eigen::RowVectorXf& b)
    : w_(quantized_weights(w, scale_)), b_(b) {}  // NOLINT: scale_ is constructed before w_

// In chunks of rows, so that the int8 rows and the sums stay in cache between the steps.
void QuantizedLinear::apply(const Matrix& x, Matrix& y, Scratch& scratch) const {
  if (x.cols() != w_.in()) throw std::logic_error("int8: input width differs from the weights'");
  constexpr Eigen::Index kChunk = 96;
  const Eigen::Index rows = x.rows(), in = w_.in(), out = w_.out(), stride = w_.in_padded();
  scratch.x.resize(static_cast<size_t>(kChunk * stride));
  scratch.row_scale.resize(static_cast<size_t>(kChunk));
  scratch.acc.resize(static_cast<size_t>(kChunk * w_.out_padded()));
  y.resize(rows, out);
  for (Eigen::Index first = 0; first < rows; first += kChunk) {
    const Eigen::Index n = std::min(kChunk, rows - first);
    for (Eigen::Index r = 0; r < n; ++r) {
      int8_t* q = scratch.x.data() + r * stride;
      scratch.row_scale[static_cast<size_t>(r)] = quantize(x.row(first + r).data(), in, q);
      std::fill(q + in, q + stride, int8_t{0});
    }
    multiply(scratch.x.data(), n, w_, scratch.acc.data());
    const Eigen::Map<const Eigen::ArrayXf> scale(scale_.data(), out);
    for (Eigen::Index r = 0; r < n; ++r) {
      const Eigen::Map<const Eigen::ArrayXi> a(scratch.acc.data() + r * w_.out_padded(), out);
      Eigen::Map<Eigen::ArrayXf>(y.row(first + r).data(), out) =
          a.cast<float>() * (scale * scratch.row_scale[static_cast<size_t>(r)]) +
          b_.transpose().array();
    }
  }
}

}  // namespace lithe::plugins::bert::int8
