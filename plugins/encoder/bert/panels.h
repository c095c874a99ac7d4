// The layout bert's own kernels read weights in (fp32_linear.h, int8_linear.h), packed once at
// load: a weight matrix [out, in] (torch's layout) as panels of 64 outputs; a panel holds its
// inputs in groups of G, and a group the 64 outputs' G inputs one output after another (G = 1
// for fp32: one 16-float register per 16 outputs; G = 4 for int8: four bytes per 32-bit lane, as
// vpdpbusd reads them). A kernel so reads a panel front to back, a group as whole registers.
// Outputs and inputs are padded with zeros; every panel starts on a 64-byte cache line.
#ifndef LITHE_PLUGINS_ENCODER_BERT_PANELS_H_
#define LITHE_PLUGINS_ENCODER_BERT_PANELS_H_

#include <cstdint>
#include <memory>
#include <new>

namespace lithe::plugins::bert {

template <typename T, int64_t G>
class Panels {
 public:
  static constexpr int64_t kPanel = 64, kGroup = G;
  static constexpr int64_t kGroupSize = kPanel * kGroup;  // elements of one group of a panel

  // w[o * stride + k] for o < out, k < in.
  Panels(const T* w, int64_t out, int64_t in, int64_t stride) : Panels(out, in) {
    for (int64_t o = 0; o < out; ++o)
      for (int64_t k = 0; k < in; ++k) at(o, k) = w[o * stride + k];
  }
  Panels(const T* w, int64_t out, int64_t in) : Panels(w, out, in, in) {}
  // The same from the transpose, wt[k * stride + o], read row by row (attention's values).
  static Panels transposed(const T* wt, int64_t out, int64_t in, int64_t stride) {
    Panels p(out, in);
    for (int64_t k = 0; k < in; ++k)
      for (int64_t o = 0; o < out; ++o) p.at(o, k) = wt[k * stride + o];
    return p;
  }

  int64_t out() const { return out_; }
  int64_t in() const { return in_; }
  int64_t groups() const { return groups_; }
  int64_t panels() const { return panels_; }
  int64_t in_padded() const { return groups_ * kGroup; }
  int64_t out_padded() const { return panels_ * kPanel; }
  const T* panel(int64_t p) const { return data_.get() + p * groups_ * kGroupSize; }

 private:
  Panels(int64_t out, int64_t in)  // zeros
      : out_(out),
        in_(in),
        groups_((in + kGroup - 1) / kGroup),
        panels_((out + kPanel - 1) / kPanel),
        data_(new (std::align_val_t{64}) T[static_cast<size_t>(panels_ * groups_ * kGroupSize)]()) {
  }
  T& at(int64_t o, int64_t k) {
    const int64_t p = o / kPanel, j = o % kPanel, g = k / kGroup;
    return data_[static_cast<size_t>(((p * groups_ + g) * kPanel + j) * kGroup + k % kGroup)];
  }
  struct Free {
    void operator()(T* p) const { ::operator delete[](p, std::align_val_t{64}); }
  };
  int64_t out_, in_, groups_, panels_;
  std::unique_ptr<T[], Free> data_;
};

}  // namespace lithe::plugins::bert

#endif  // LITHE_PLUGINS_ENCODER_BERT_PANELS_H_
