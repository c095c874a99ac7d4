// A bounded, thread-safe cache of an encoder's vectors, keyed by text: states repeat a great
// deal, and an encoder such as bert costs milliseconds a text. The host wraps every encoder it
// makes in one (parameter `cache_size`, which the host adds to every encoder's parameters), and
// a plugin may use it for encoders of its own.
//
// Misses of one encode call are encoded together in one call to the wrapped encoder (so
// batching still pays), and a hit returns exactly the vector stored, so a deterministic encoder
// stays deterministic and a batch still equals single calls. Least recently used texts go
// first. fit() clears the cache: the vectors change. encode_sparse() is passed through.
//
// Several CachedEncoders of one encoder configuration can share an EncodingStore (the host's
// registry hands one out per plugin, parameters and content digest of the files they name): a
// text one of them encoded is then never encoded again by another, on any thread. Each
// CachedEncoder still counts its hits and misses against its own least-recently-used view of
// the texts it was asked for, so its counters (and a study's results) are the same whatever
// the others did; the store's counters say what the sharing saved.
//
// A store may also keep its vectors in a folder (the host's `cache_folder` parameter), one file
// a text, for other processes of the same configuration: MPI ranks, the next study. A file is
// written to a temporary name and renamed, so concurrent writers (all writing the same bytes)
// never leave a partial one, and it is used only when it names the same text and dimension.
#ifndef LITHE_SDK_ENCODER_CACHE_H_
#define LITHE_SDK_ENCODER_CACHE_H_

#include <algorithm>
#include <condition_variable>
#include <cstdint>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "lithe/sdk/encoder.h"
#include "lithe/sdk/params.h"

namespace lithe {

// The parameter the host adds to every encoder: name, default, bounds.
inline constexpr const char* kEncoderCacheParam = "cache_size";
ParamSpec encoder_cache_param();
// And whether the cache is shared with the process's other encoders of the same configuration.
inline constexpr const char* kEncoderCacheSharedParam = "cache_shared";
ParamSpec encoder_cache_shared_param();
// And a folder keeping the vectors for other processes ("" = none).
inline constexpr const char* kEncoderCacheFolderParam = "cache_folder";
ParamSpec encoder_cache_folder_param();

using StoredVector = std::shared_ptr<const std::vector<float>>;

// Texts and their vectors in least-recently-used order, bounded (not thread-safe by itself).
class TextLru {
 public:
  explicit TextLru(size_t capacity) : capacity_(std::max<size_t>(capacity, 1)) {}
  StoredVector find(std::string_view text);  // null when absent; marks it recent
  void insert(std::string_view text, StoredVector v);
  void clear();
  size_t size() const { return lru_.size(); }
  size_t capacity() const { return capacity_; }
  size_t text_bytes() const { return text_bytes_; }

 private:
  struct Entry {
    std::string text;
    StoredVector vector;
  };
  size_t capacity_, text_bytes_ = 0;
  std::list<Entry> lru_;  // most recently used first
  std::unordered_map<std::string_view, std::list<Entry>::iterator> index_;  // views into lru_
};

// One encoder configuration's vectors, shared by the CachedEncoders made for it; thread-safe.
class EncodingStore {
 public:
  struct Stats {
    uint64_t hits = 0, misses = 0;  // lookups by every sharer (a miss is then encoded)
    size_t size = 0, capacity = 0;
    size_t bytes = 0;                                                // texts and vectors held
    uint64_t folder_hits = 0, folder_writes = 0, folder_errors = 0;  // of the cache folder
  };
  // folder: "" for none, else created when missing.
  EncodingStore(size_t dim, size_t capacity, std::string folder = "");
  StoredVector find(std::string_view text);
  // Stores v unless the text is there already (encoded meanwhile by a sharer); returns the stored.
  // Ends the caller's claim on the text.
  StoredVector insert(std::string_view text, std::vector<float> v);

  // A text's vector for a sharer that will encode it when missing: Found (v set), Claimed (the
  // caller encodes it and insert()s or release()s it; sharers asking meanwhile are told Busy),
  // or Busy (another sharer is encoding it: wait() for it after encoding your own claims, so
  // that nobody waits while holding a claim). Sharers stepping in lockstep (runs of the same
  // seeds) so encode a text once, not once each.
  enum class Lookup { Found, Claimed, Busy };
  Lookup lookup(std::string_view text, StoredVector& v);
  Lookup wait(std::string_view text, StoredVector& v);  // Found or Claimed
  void release(std::string_view text);                  // a claim given up (encoding failed)
  Stats stats() const;

 private:
  StoredVector read_file(std::string_view text);
  void write_file(std::string_view text, const std::vector<float>& v);

  StoredVector find_locked(std::string_view text);

  size_t dim_;
  std::string folder_;
  mutable std::mutex mutex_;
  std::condition_variable done_;             // a claimed text was inserted or released
  std::unordered_set<std::string> claimed_;  // texts a sharer is encoding now
  TextLru lru_;
  uint64_t hits_ = 0, misses_ = 0, folder_hits_ = 0, folder_writes_ = 0, folder_errors_ = 0;
};

class CachedEncoder final : public Encoder {
 public:
  struct Stats {
    uint64_t hits = 0, misses = 0;
    size_t size = 0, capacity = 0;
    size_t bytes = 0;  // the texts and vectors this cache's view holds (shared ones counted too)
    double hit_rate() const { return hits + misses ? double(hits) / double(hits + misses) : 0.0; }
  };

  // capacity: texts kept (at least 1). store: shared with other CachedEncoders of the same
  // configuration (null: none); ignored for an encoder that needs fit (its vectors change).
  CachedEncoder(std::unique_ptr<Encoder> inner, size_t capacity,
                std::shared_ptr<EncodingStore> store = nullptr);

  size_t dim() const override { return dim_; }
  void encode(const std::string_view* texts, size_t n, float* out) override;
  bool has_sparse() const override { return inner_->has_sparse(); }
  SparseVector encode_sparse(std::string_view text) override;
  bool needs_fit() const override { return inner_->needs_fit(); }
  void fit(const std::string_view* texts, size_t n) override;

  Stats stats() const;
  // The shared store, or null.
  const EncodingStore* store() const { return store_.get(); }
  Encoder& inner() { return *inner_; }

 private:
  std::vector<StoredVector> encode_missing(const std::vector<std::string_view>& texts);
  void encode_claimed(const std::vector<std::string_view>& texts, const std::vector<size_t>& which,
                      std::vector<StoredVector>& got);

  std::unique_ptr<Encoder> inner_;
  std::shared_ptr<EncodingStore> store_;
  size_t dim_;
  mutable std::mutex mutex_;
  TextLru own_;
  uint64_t hits_ = 0, misses_ = 0;
};

}  // namespace lithe

#endif  // LITHE_SDK_ENCODER_CACHE_H_
