#include "fp32_linear.h"

#include <algorithm>
#include <stdexcept>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define LITHE_BERT_HAS_AVX512_KERNEL 1
// Compiled in every variant (so the tests of the portable build run it too) and run only where
// cpu_has_avx512() says the CPU has it.
#define LITHE_BERT_AVX512_TARGET __attribute__((target("avx512f")))
#endif

namespace lithe::plugins::bert::fp32 {

namespace {

#ifdef LITHE_BERT_HAS_AVX512_KERNEL
constexpr int64_t kPanel = Weights::kPanel;
constexpr int64_t kTileRows = 6;     // 24 accumulators, 4 weights and a broadcast: 29 registers
constexpr int64_t kDepth = 128;      // inputs per block: 128 x 64 floats of a panel, 32 KB
constexpr int64_t kChunkRows = 288;  // rows a pass over the weights serves (a text, mostly)

// Which of a panel's 64 outputs exist, per register of 16.
struct Lanes {
  __mmask16 m[4];
};

Lanes lanes(int64_t valid) {
  Lanes l{};
  for (int j = 0; j < 4; ++j) {
    const int64_t n = std::clamp<int64_t>(valid - 16 * j, 0, 16);
    l.m[j] = static_cast<__mmask16>((1u << n) - 1u);
  }
  return l;
}

// R rows (R <= 6) by one panel over `depth` inputs: the sums start from init (row r at
// init + r * init_stride: the bias with stride 0, or y's partial sums) and go to y.
template <int R>
LITHE_BERT_AVX512_TARGET void tile(const float* x, int64_t x_stride, const float* w, int64_t depth,
                                   const float* init, int64_t init_stride, float* y,
                                   int64_t y_stride, const Lanes& l) {
  __m512 acc[R][4];
  for (int r = 0; r < R; ++r)
    for (int j = 0; j < 4; ++j)
      acc[r][j] = _mm512_maskz_loadu_ps(l.m[j], init + r * init_stride + 16 * j);
  for (int64_t k = 0; k < depth; ++k, w += kPanel) {
    const __m512 w0 = _mm512_load_ps(w), w1 = _mm512_load_ps(w + 16);
    const __m512 w2 = _mm512_load_ps(w + 32), w3 = _mm512_load_ps(w + 48);
    for (int r = 0; r < R; ++r) {
      const __m512 a = _mm512_set1_ps(x[r * x_stride + k]);
      acc[r][0] = _mm512_fmadd_ps(a, w0, acc[r][0]);
      acc[r][1] = _mm512_fmadd_ps(a, w1, acc[r][1]);
      acc[r][2] = _mm512_fmadd_ps(a, w2, acc[r][2]);
      acc[r][3] = _mm512_fmadd_ps(a, w3, acc[r][3]);
    }
  }
  for (int r = 0; r < R; ++r)
    for (int j = 0; j < 4; ++j) _mm512_mask_storeu_ps(y + r * y_stride + 16 * j, l.m[j], acc[r][j]);
}

using Tile = void (*)(const float*, int64_t, const float*, int64_t, const float*, int64_t, float*,
                      int64_t, const Lanes&);
constexpr Tile kTiles[kTileRows + 1] = {nullptr,  &tile<1>, &tile<2>, &tile<3>,
                                        &tile<4>, &tile<5>, &tile<6>};

// One chunk of rows by every panel, block of inputs by block.
LITHE_BERT_AVX512_TARGET void chunk(const float* x, int64_t x_stride, int64_t rows,
                                    const Weights& w, const float* bias, float* y,
                                    int64_t y_stride) {
  alignas(64) static const float kZeros[kPanel] = {};
  for (int64_t p = 0; p < w.panels(); ++p) {
    const Lanes l = lanes(w.out() - p * kPanel);
    for (int64_t k0 = 0; k0 < w.in(); k0 += kDepth) {
      const int64_t depth = std::min(kDepth, w.in() - k0);
      const float* panel = w.panel(p) + k0 * kPanel;
      float* yp = y + p * kPanel;
      const float* init = k0 > 0 ? yp : bias ? bias + p * kPanel : kZeros;
      const int64_t init_stride = k0 > 0 ? y_stride : 0;
      for (int64_t r = 0; r < rows; r += kTileRows) {
        const int64_t n = std::min(kTileRows, rows - r);
        kTiles[n](x + r * x_stride + k0, x_stride, panel, depth, init + r * init_stride,
                  init_stride, yp + r * y_stride, y_stride, l);
      }
    }
  }
}
#endif

}  // namespace

bool cpu_has_avx512() {
#ifdef LITHE_BERT_HAS_AVX512_KERNEL
  static const bool has = __builtin_cpu_supports("avx512f");
  return has;
#else
  return false;
#endif
}

Kernel default_kernel() {
#if defined(LITHE_BERT_HAS_AVX512_KERNEL) && defined(__AVX512F__)
  return cpu_has_avx512() ? Kernel::Avx512 : Kernel::Eigen;
#else
  return Kernel::Eigen;
#endif
}

void multiply(const float* x, int64_t x_stride, int64_t rows, const Weights& w, const float* bias,
              float* y, int64_t y_stride) {
#ifdef LITHE_BERT_HAS_AVX512_KERNEL
  if (!cpu_has_avx512()) throw std::logic_error("fp32: the AVX-512 kernel on a CPU without it");
  for (int64_t r = 0; r < rows; r += kChunkRows)
    chunk(x + r * x_stride, x_stride, std::min(kChunkRows, rows - r), w, bias, y + r * y_stride,
          y_stride);
#else
  throw std::logic_error("fp32: no AVX-512 kernel in this build");
#endif
}

PackedLinear::PackedLinear(const Matrix& w, const Eigen::RowVectorXf& b)
    : w_(w.data(), w.rows(), w.cols()), b_(b) {}

void PackedLinear::apply(const Matrix& x, Matrix& y) const {
  if (x.cols() != w_.in()) throw std::logic_error("fp32: input width differs from the weights'");
  y.resize(x.rows(), w_.out());
  multiply(x.data(), x.cols(), x.rows(), w_, b_.data(), y.data(), y.cols());
}

}  // namespace lithe::plugins::bert::fp32
