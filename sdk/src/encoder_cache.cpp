#include "lithe/sdk/encoder_cache.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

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

ParamSpec encoder_cache_folder_param() {
  return param_string(kEncoderCacheFolderParam, "",
                      "folder keeping the vectors for other processes of the same configuration "
                      "(MPI ranks, later studies); empty = none");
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

namespace {

constexpr char kVectorMagic[8] = {'l', 'i', 't', 'h', 'e', 'v', 'e', 'c'};

// The file of a text in a cache folder: its 64-bit FNV-1a hash (the text itself is in the file).
std::string vector_file(const std::string& folder, std::string_view text) {
  uint64_t h = 14695981039346656037ull;
  for (char c : text) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.vec", static_cast<unsigned long long>(h));
  return folder + "/" + name;
}

}  // namespace

EncodingStore::EncodingStore(size_t dim, size_t capacity, std::string folder)
    : dim_(dim), folder_(std::move(folder)), lru_(capacity) {
  std::error_code ec;
  if (!folder_.empty()) std::filesystem::create_directories(folder_, ec);
}

StoredVector EncodingStore::find_locked(std::string_view text) {
  StoredVector v = lru_.find(text);
  if (!v && !folder_.empty() && (v = read_file(text))) {
    ++folder_hits_;
    lru_.insert(text, v);
  }
  return v;
}

StoredVector EncodingStore::find(std::string_view text) {
  std::lock_guard<std::mutex> lock(mutex_);
  StoredVector v = find_locked(text);
  ++(v ? hits_ : misses_);
  return v;
}

EncodingStore::Lookup EncodingStore::lookup(std::string_view text, StoredVector& v) {
  std::lock_guard<std::mutex> lock(mutex_);
  if ((v = find_locked(text))) {
    ++hits_;
    return Lookup::Found;
  }
  if (claimed_.count(std::string(text))) return Lookup::Busy;
  claimed_.emplace(text);
  ++misses_;
  return Lookup::Claimed;
}

EncodingStore::Lookup EncodingStore::wait(std::string_view text, StoredVector& v) {
  std::unique_lock<std::mutex> lock(mutex_);
  const std::string key(text);
  done_.wait(lock, [&] { return claimed_.count(key) == 0; });
  if ((v = find_locked(text))) {
    ++hits_;
    return Lookup::Found;
  }
  claimed_.insert(key);  // the other sharer failed, or the vector was evicted: ours to encode
  ++misses_;
  return Lookup::Claimed;
}

void EncodingStore::release(std::string_view text) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    claimed_.erase(std::string(text));
  }
  done_.notify_all();
}

StoredVector EncodingStore::insert(std::string_view text, std::vector<float> v) {
  StoredVector stored;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    claimed_.erase(std::string(text));
    if (!(stored = lru_.find(text))) {
      stored = std::make_shared<const std::vector<float>>(std::move(v));
      lru_.insert(text, stored);
      if (!folder_.empty()) write_file(text, *stored);
    }
  }
  done_.notify_all();
  return stored;
}

// A vector file: the magic, the dimension and the text's length (uint64 each), the text, the
// floats. Anything else (another text under the same hash, a short file) is a miss.
StoredVector EncodingStore::read_file(std::string_view text) {
  std::ifstream in(vector_file(folder_, text), std::ios::binary);
  if (!in) return nullptr;
  char magic[8];
  uint64_t dim = 0, length = 0;
  in.read(magic, 8);
  in.read(reinterpret_cast<char*>(&dim), 8);
  in.read(reinterpret_cast<char*>(&length), 8);
  if (!in || std::memcmp(magic, kVectorMagic, 8) != 0 || dim != dim_ || length != text.size())
    return nullptr;
  std::string stored(length, '\0');
  auto v = std::make_shared<std::vector<float>>(dim_);
  in.read(stored.data(), static_cast<std::streamsize>(length));
  in.read(reinterpret_cast<char*>(v->data()), static_cast<std::streamsize>(dim_ * sizeof(float)));
  if (!in || stored != text || in.peek() != std::char_traits<char>::eof()) return nullptr;
  return v;
}

// Written whole to a name of this process and thread, then renamed over the final name: a
// reader sees no file or a complete one, whoever else writes the same text at the same time.
void EncodingStore::write_file(std::string_view text, const std::vector<float>& v) {
  const std::string path = vector_file(folder_, text);
  const std::string temp = path + ".tmp." + std::to_string(::getpid()) + "." +
                           std::to_string(std::hash<std::thread::id>()(std::this_thread::get_id()));
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    const uint64_t dim = dim_, length = text.size();
    out.write(kVectorMagic, 8);
    out.write(reinterpret_cast<const char*>(&dim), 8);
    out.write(reinterpret_cast<const char*>(&length), 8);
    out.write(text.data(), static_cast<std::streamsize>(length));
    out.write(reinterpret_cast<const char*>(v.data()),
              static_cast<std::streamsize>(v.size() * sizeof(float)));
    out.close();
    if (!out) {
      ++folder_errors_;
      std::remove(temp.c_str());
      return;
    }
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    ++folder_errors_;
    std::remove(temp.c_str());
    return;
  }
  ++folder_writes_;
}

EncodingStore::Stats EncodingStore::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return {hits_,
          misses_,
          lru_.size(),
          lru_.capacity(),
          lru_.text_bytes() + lru_.size() * dim_ * sizeof(float),
          folder_hits_,
          folder_writes_,
          folder_errors_};
}

CachedEncoder::CachedEncoder(std::unique_ptr<Encoder> inner, size_t capacity,
                             std::shared_ptr<EncodingStore> store)
    : inner_(std::move(inner)),
      store_(inner_->needs_fit() ? nullptr : std::move(store)),
      dim_(inner_->dim()),
      own_(capacity) {}

// The vectors of distinct texts this cache does not hold: from the store, else encoded here in
// one call (texts a sharer is encoding meanwhile are waited for afterwards). The wrapped encoder
// runs with only this cache's lock held, so sharers encode in parallel.
std::vector<StoredVector> CachedEncoder::encode_missing(
    const std::vector<std::string_view>& texts) {
  std::vector<StoredVector> got(texts.size());
  std::vector<size_t> mine, busy;
  for (size_t k = 0; k < texts.size(); ++k) {
    const auto found = store_ ? store_->lookup(texts[k], got[k]) : EncodingStore::Lookup::Claimed;
    if (found == EncodingStore::Lookup::Claimed) mine.push_back(k);
    if (found == EncodingStore::Lookup::Busy) busy.push_back(k);
  }
  encode_claimed(texts, mine, got);
  for (size_t k : busy)
    if (store_->wait(texts[k], got[k]) == EncodingStore::Lookup::Claimed)
      encode_claimed(texts, {k}, got);
  return got;
}

// Encodes texts[which] (claimed in the store, if any) in one call and stores them; a failure
// gives the claims up, so that sharers waiting for them encode them themselves.
void CachedEncoder::encode_claimed(const std::vector<std::string_view>& texts,
                                   const std::vector<size_t>& which,
                                   std::vector<StoredVector>& got) {
  if (which.empty()) return;
  std::vector<std::string_view> todo;
  todo.reserve(which.size());
  for (size_t k : which) todo.push_back(texts[k]);
  std::vector<float> fresh(todo.size() * dim_);
  try {
    inner_->encode(todo.data(), todo.size(), fresh.data());
  } catch (...) {
    if (store_)
      for (auto t : todo) store_->release(t);
    throw;
  }
  for (size_t j = 0; j < todo.size(); ++j) {
    std::vector<float> v(fresh.begin() + long(j * dim_), fresh.begin() + long((j + 1) * dim_));
    got[which[j]] = store_ ? store_->insert(todo[j], std::move(v))
                           : std::make_shared<const std::vector<float>>(std::move(v));
  }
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
