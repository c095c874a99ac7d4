// lithe SDK: encoders turn text (state, goal, activity descriptions) into vectors of a fixed
// dimension: dense always, sparse (sorted index/value pairs) optionally. Encoding must be
// deterministic, and a batch must give exactly the rows single calls give.
//
// Writing an encoder plugin: derive from lithe::Encoder with a constructor
// `MyEncoder(const lithe::Params&)` and a static info(), then LITHE_ENCODER_PLUGIN(MyEncoder).
#ifndef LITHE_SDK_ENCODER_H_
#define LITHE_SDK_ENCODER_H_

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "lithe/sdk/error.h"
#include "lithe/sdk/params.h"

namespace lithe {

struct SparseVector {
  std::vector<uint32_t> indices;  // strictly increasing
  std::vector<float> values;
};

class Encoder {
 public:
  virtual ~Encoder() = default;

  virtual size_t dim() const = 0;

  // Encodes texts[0..n) into out[n * dim()], row-major.
  virtual void encode(const std::string_view* texts, size_t n, float* out) = 0;

  // Sparse form of one text; only if has_sparse().
  virtual bool has_sparse() const { return false; }
  virtual SparseVector encode_sparse(std::string_view /*text*/) {
    throw Unsupported("this encoder has no sparse form");
  }

  // Some encoders learn from a corpus first (a vocabulary, IDF weights). Fitting twice on the
  // same corpus gives the same encoder.
  virtual bool needs_fit() const { return false; }
  virtual void fit(const std::string_view* /*texts*/, size_t /*n*/) {}

  // The plugin instance behind this object when it is a proxy for one: the bridge hands it
  // to learner plugins directly instead of wrapping the proxy again. Plugins leave it alone.
  virtual lithe_encoder_ref plugin_handle() const { return {nullptr, nullptr}; }

  // Convenience: one text.
  std::vector<float> encode_one(std::string_view text) {
    std::vector<float> v(dim());
    encode(&text, 1, v.data());
    return v;
  }
};

}  // namespace lithe

#endif  // LITHE_SDK_ENCODER_H_
