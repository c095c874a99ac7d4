#include "lithe/sdk/encoder_cache.h"

#include <algorithm>

namespace lithe {

ParamSpec encoder_cache_param() {
  return param_int(kEncoderCacheParam, 4096,
                   "texts whose vectors the host keeps (least recently used go first; 0 = none)", 0,
                   1 << 24);
}

CachedEncoder::CachedEncoder(std::unique_ptr<Encoder> inner, size_t capacity)
    : inner_(std::move(inner)), dim_(inner_->dim()), capacity_(std::max<size_t>(capacity, 1)) {}

void CachedEncoder::encode(const std::string_view* texts, size_t n, float* out) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string_view> missing;  // distinct texts not in the cache
  std::vector<size_t> missing_rows;       // rows of `out` to fill from them
  std::unordered_map<std::string_view, size_t> missing_slot;
  for (size_t i = 0; i < n; ++i) {
    auto it = index_.find(texts[i]);
    if (it != index_.end()) {
      ++hits_;
      lru_.splice(lru_.begin(), lru_, it->second);
      std::copy(it->second->vector.begin(), it->second->vector.end(), out + i * dim_);
      continue;
    }
    ++misses_;
    if (missing_slot.emplace(texts[i], missing.size()).second) missing.push_back(texts[i]);
    missing_rows.push_back(i);
  }
  if (missing.empty()) return;
  std::vector<float> fresh(missing.size() * dim_);
  inner_->encode(missing.data(), missing.size(), fresh.data());
  for (size_t i : missing_rows) {
    const float* row = fresh.data() + missing_slot.at(texts[i]) * dim_;
    std::copy(row, row + dim_, out + i * dim_);
  }
  for (size_t k = 0; k < missing.size(); ++k) {
    lru_.push_front(
        {std::string(missing[k]),
         std::vector<float>(fresh.begin() + long(k * dim_), fresh.begin() + long((k + 1) * dim_))});
    index_[lru_.front().text] = lru_.begin();
    if (lru_.size() > capacity_) {
      index_.erase(lru_.back().text);
      lru_.pop_back();
    }
  }
}

SparseVector CachedEncoder::encode_sparse(std::string_view text) {
  std::lock_guard<std::mutex> lock(mutex_);
  return inner_->encode_sparse(text);
}

void CachedEncoder::fit(const std::string_view* texts, size_t n) {
  std::lock_guard<std::mutex> lock(mutex_);
  index_.clear();
  lru_.clear();
  inner_->fit(texts, n);
}

CachedEncoder::Stats CachedEncoder::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return {hits_, misses_, lru_.size(), capacity_};
}

}  // namespace lithe
