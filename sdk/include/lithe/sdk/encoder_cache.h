// A bounded, thread-safe cache of an encoder's vectors, keyed by text: states repeat a great
// deal, and an encoder such as bert costs milliseconds a text. The host wraps every encoder it
// makes in one (parameter `cache_size`, which the host adds to every encoder's parameters), and
// a plugin may use it for encoders of its own.
//
// Misses of one encode call are encoded together in one call to the wrapped encoder (so
// batching still pays), and a hit returns exactly the vector stored, so a deterministic encoder
// stays deterministic and a batch still equals single calls. Least recently used texts go
// first. fit() clears the cache: the vectors change. encode_sparse() is passed through.
#ifndef LITHE_SDK_ENCODER_CACHE_H_
#define LITHE_SDK_ENCODER_CACHE_H_

#include <cstdint>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

#include "lithe/sdk/encoder.h"
#include "lithe/sdk/params.h"

namespace lithe {

// The parameter the host adds to every encoder: name, default, bounds.
inline constexpr const char* kEncoderCacheParam = "cache_size";
ParamSpec encoder_cache_param();

class CachedEncoder final : public Encoder {
 public:
  struct Stats {
    uint64_t hits = 0, misses = 0;
    size_t size = 0, capacity = 0;
    double hit_rate() const { return hits + misses ? double(hits) / double(hits + misses) : 0.0; }
  };

  // capacity: texts kept (at least 1).
  CachedEncoder(std::unique_ptr<Encoder> inner, size_t capacity);

  size_t dim() const override { return dim_; }
  void encode(const std::string_view* texts, size_t n, float* out) override;
  bool has_sparse() const override { return inner_->has_sparse(); }
  SparseVector encode_sparse(std::string_view text) override;
  bool needs_fit() const override { return inner_->needs_fit(); }
  void fit(const std::string_view* texts, size_t n) override;

  Stats stats() const;
  Encoder& inner() { return *inner_; }

 private:
  struct Entry {
    std::string text;
    std::vector<float> vector;
  };
  std::unique_ptr<Encoder> inner_;
  size_t dim_, capacity_;
  mutable std::mutex mutex_;
  std::list<Entry> lru_;  // most recently used first
  std::unordered_map<std::string_view, std::list<Entry>::iterator> index_;  // views into lru_
  uint64_t hits_ = 0, misses_ = 0;
};

}  // namespace lithe

#endif  // LITHE_SDK_ENCODER_CACHE_H_
