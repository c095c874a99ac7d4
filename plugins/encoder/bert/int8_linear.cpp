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
constexpr int64_t kPanelBytes = kPanel * kGroup;  // one group of a panel: 4 zmm registers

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
// R rows of u8 activations (x + 128) by one panel of 64 outputs: R x 4 accumulators, each group
// of 4 inputs one broadcast per row and 4 weight loads per panel.
template <int R>
LITHE_BERT_VNNI_TARGET void vnni_tile(const uint8_t* xu, int64_t stride, const int8_t* panel,
                                      int64_t groups, const int32_t* shift, int32_t* acc,
                                      int64_t acc_stride) {
  __m512i sum[R][4];
  for (int r = 0; r < R; ++r)
    for (int b = 0; b < 4; ++b) sum[r][b] = _mm512_setzero_si512();
  for (int64_t g = 0; g < groups; ++g) {
    const int8_t* wg = panel + g * kPanelBytes;
    const __m512i w0 = _mm512_loadu_si512(wg), w1 = _mm512_loadu_si512(wg + 64);
    const __m512i w2 = _mm512_loadu_si512(wg + 128), w3 = _mm512_loadu_si512(wg + 192);
    for (int r = 0; r < R; ++r) {
      int32_t four = 0;
      std::memcpy(&four, xu + r * stride + g * kGroup, sizeof four);
      const __m512i xb = _mm512_set1_epi32(four);
      sum[r][0] = _mm512_dpbusd_epi32(sum[r][0], xb, w0);
      sum[r][1] = _mm512_dpbusd_epi32(sum[r][1], xb, w1);
      sum[r][2] = _mm512_dpbusd_epi32(sum[r][2], xb, w2);
      sum[r][3] = _mm512_dpbusd_epi32(sum[r][3], xb, w3);
    }
  }
  for (int b = 0; b < 4; ++b) {
    const __m512i s = _mm512_loadu_si512(shift + b * 16);
    for (int r = 0; r < R; ++r)
      _mm512_storeu_si512(acc + r * acc_stride + b * 16, _mm512_sub_epi32(sum[r][b], s));
  }
}

LITHE_BERT_VNNI_TARGET void multiply_vnni(const int8_t* x, int64_t rows, const PackedWeights& w,
                                          int32_t* acc) {
  constexpr int kRows = 6;  // 24 accumulators, 4 weights and a broadcast of 32 zmm registers
  const int64_t groups = w.groups(), stride = w.in_padded(), out = w.out_padded();
  // Shifted to unsigned once: x + 128 is x with its sign bit flipped.
  std::vector<uint8_t> xu(static_cast<size_t>(rows * stride));
  for (size_t i = 0; i < xu.size(); ++i) xu[i] = static_cast<uint8_t>(x[i]) ^ 0x80u;
  std::vector<int32_t> shift(static_cast<size_t>(out));  // 128 x sum of w: what the shift adds
  for (int64_t o = 0; o < out; ++o) shift[static_cast<size_t>(o)] = 128 * w.sums()[o];
  for (int64_t p = 0; p * kPanel < out; ++p) {
    const int8_t* panel = w.panel(p);
    const int32_t* s = shift.data() + p * kPanel;
    int64_t r = 0;
    for (; r + kRows <= rows; r += kRows)
      vnni_tile<kRows>(xu.data() + r * stride, stride, panel, groups, s, acc + r * out + p * kPanel,
                       out);
    int32_t* at = acc + r * out + p * kPanel;
    const uint8_t* xr = xu.data() + r * stride;
    switch (rows - r) {
      case 5: vnni_tile<5>(xr, stride, panel, groups, s, at, out); break;
      case 4: vnni_tile<4>(xr, stride, panel, groups, s, at, out); break;
      case 3: vnni_tile<3>(xr, stride, panel, groups, s, at, out); break;
      case 2: vnni_tile<2>(xr, stride, panel, groups, s, at, out); break;
      case 1: vnni_tile<1>(xr, stride, panel, groups, s, at, out); break;
      default: break;
    }
  }
}
#endif

}  // namespace

bool cpu_has_vnni() {
#ifdef LITHE_BERT_HAS_VNNI_KERNEL
  static const bool has = __builtin_cpu_supports("avx512f") &&
                          __builtin_cpu_supports("avx512bw") &&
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
    : out_(out),
      in_(in),
      groups_((in + kGroup - 1) / kGroup),
      panels_((out + kPanel - 1) / kPanel),
      data_(static_cast<size_t>(panels_ * groups_ * kPanelBytes), 0),
      sums_(static_cast<size_t>(panels_ * kPanel), 0) {
  if (in >= (int64_t{1} << 16)) throw std::invalid_argument("int8: 2^16 inputs or more");
  for (int64_t o = 0; o < out; ++o)
    for (int64_t k = 0; k < in; ++k) {
      const int8_t v = w[o * in + k];
      const int64_t p = o / kPanel, j = o % kPanel, g = k / kGroup;
      data_[static_cast<size_t>(((p * groups_ + g) * kPanel + j) * kGroup + k % kGroup)] = v;
      sums_[static_cast<size_t>(o)] += v;
    }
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

// Symmetric quantization of n floats with the scale max |v| / 127 (0 for a row of zeros).
float quantize(const float* v, int64_t n, int8_t* q) {
  float top = 0;
  for (int64_t i = 0; i < n; ++i) top = std::max(top, std::fabs(v[i]));
  if (top == 0) {
    std::fill(q, q + n, int8_t{0});
    return 0;
  }
  const float inv = 127.0f / top;
  for (int64_t i = 0; i < n; ++i)
    q[i] = static_cast<int8_t>(std::clamp(std::nearbyint(v[i] * inv), -127.0f, 127.0f));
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

void QuantizedLinear::apply(const Matrix& x, Matrix& y) const {
  if (x.cols() != w_.in()) throw std::logic_error("int8: input width differs from the weights'");
  const Eigen::Index rows = x.rows(), out = w_.out(), stride = w_.in_padded();
  std::vector<int8_t> q(static_cast<size_t>(rows * stride), 0);
  std::vector<float> row_scale(static_cast<size_t>(rows));
  for (Eigen::Index r = 0; r < rows; ++r)
    row_scale[static_cast<size_t>(r)] = quantize(x.row(r).data(), x.cols(), q.data() + r * stride);
  std::vector<int32_t> acc(static_cast<size_t>(rows * w_.out_padded()));
  multiply(q.data(), rows, w_, acc.data());
  y.resize(rows, out);
  for (Eigen::Index r = 0; r < rows; ++r) {
    const int32_t* a = acc.data() + r * w_.out_padded();
    const float sr = row_scale[static_cast<size_t>(r)];
    float* yr = y.row(r).data();
    for (Eigen::Index o = 0; o < out; ++o)
      yr[o] = static_cast<float>(a[o]) * (sr * scale_[static_cast<size_t>(o)]) + b_[o];
  }
}

}  // namespace lithe::plugins::bert::int8
