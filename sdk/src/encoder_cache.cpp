#include "lithe/sdk/encoder_cache.h"

#include <algorithm>

namespace lithe {

ParamSpec encoder_cache_param() {
  return param_int(kEncoderCacheParam, 4096,
                   "texts whose vectors the host keeps (least recently used go first; 0 = none)", 0,
                   1 << 24);
}

ParamSpec encoder_cache_shared_param() {
  return param_bool(kEncoderCacheSharedParam, true,
                    "share the cache with the other encoders of this plugin, parameters and files "
                    "in the process (a study's runs)");
}

StoredVector TextLru::find(std::string_view text) {
  auto it = index_.find(text);
  if (it == index_.end()) return nullptr;
  lru_.splice(lru_.begin(), lru_, it->second);
  return it->second->vector;
}

void TextLru::insert(std::string_view text, StoredVector v) {
  lru_.push_front({std::string(text), std::move(v)});
  index_[lru_.front().text] = lru_.begin();
  text_bytes_ += text.size();
  if (lru_.size() > capacity_) {
    text_bytes_ -= lru_.back().text.size();
    index_.erase(lru_.back().text);
    lru_.pop_back();
  }
}

void TextLru::clear() {
  index_.clear();
  lru_.clear();
  text_bytes_ = 0;
}

StoredVector EncodingStore::find(std::string_view text) {
  std::lock_guard<std::mutex> lock(mutex_);
  StoredVector v = lru_.find(text);
  ++(v ? hits_ : misses_);
  return v;
}

StoredVector EncodingStore::insert(std::string_view text, std::vector<float> v) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (StoredVector there = lru_.find(text)) return there;
  auto stored = std::make_shared<const std::vector<float>>(std::move(v));
  lru_.insert(text, stored);
  return stored;
}

EncodingStore::Stats EncodingStore::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return {hits_, misses_, lru_.size(), lru_.capacity(),
          lru_.text_bytes() + lru_.size() * dim_ * sizeof(float)};
}

CachedEncoder::CachedEncoder(std::unique_ptr<Encoder> inner, size_t capacity,
                             std::shared_ptr<EncodingStore> store)
    : inner_(std::move(inner)),
      store_(inner_->needs_fit() ? nullptr : std::move(store)),
      dim_(inner_->dim()),
      own_(capacity) {}

// The vectors of distinct texts neither this cache nor the store holds, encoded in one call.
// The wrapped encoder runs with only this cache's lock held, so sharers encode in parallel.
std::vector<StoredVector> CachedEncoder::encode_missing(
    const std::vector<std::string_view>& texts) {
  std::vector<StoredVector> got(texts.size());
  std::vector<std::string_view> todo;
  std::vector<size_t> slot;
  for (size_t k = 0; k < texts.size(); ++k) {
    if (store_) got[k] = store_->find(texts[k]);
    if (!got[k]) {
      todo.push_back(texts[k]);
      slot.push_back(k);
    }
  }
  if (todo.empty()) return got;
  std::vector<float> fresh(todo.size() * dim_);
  inner_->encode(todo.data(), todo.size(), fresh.data());
  for (size_t j = 0; j < todo.size(); ++j) {
    std::vector<float> v(fresh.begin() + long(j * dim_), fresh.begin() + long((j + 1) * dim_));
    got[slot[j]] = store_ ? store_->insert(todo[j], std::move(v))
                          : std::make_shared<const std::vector<float>>(std::move(v));
  }
  return got;
}

void CachedEncoder::encode(const std::string_view* texts, size_t n, float* out) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string_view> missing;  // distinct texts not in this cache
  std::vector<size_t> missing_rows;       // rows of `out` to fill from them
  std::unordered_map<std::string_view, size_t> missing_slot;
  for (size_t i = 0; i < n; ++i) {
    if (StoredVector v = own_.find(texts[i])) {
      ++hits_;
      std::copy(v->begin(), v->end(), out + i * dim_);
      continue;
    }
    ++misses_;
    if (missing_slot.emplace(texts[i], missing.size()).second) missing.push_back(texts[i]);
    missing_rows.push_back(i);
  }
  if (missing.empty()) return;
  const std::vector<StoredVector> fresh = encode_missing(missing);
  for (size_t i : missing_rows) {
    const auto& v = *fresh[missing_slot.at(texts[i])];
    std::copy(v.begin(), v.end(), out + i * dim_);
  }
  for (size_t k = 0; k < missing.size(); ++k) own_.insert(missing[k], fresh[k]);
}

SparseVector CachedEncoder::encode_sparse(std::string_view text) {
  std::lock_guard<std::mutex> lock(mutex_);
  return inner_->encode_sparse(text);
}

void CachedEncoder::fit(const std::string_view* texts, size_t n) {
  std::lock_guard<std::mutex> lock(mutex_);
  own_.clear();
  inner_->fit(texts, n);
}

CachedEncoder::Stats CachedEncoder::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return {hits_, misses_, own_.size(), own_.capacity(),
          own_.text_bytes() + own_.size() * dim_ * sizeof(float)};
}

}  // namespace lithe
