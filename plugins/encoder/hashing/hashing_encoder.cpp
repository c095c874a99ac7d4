#include "hashing_encoder.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

namespace lithe::plugins {

PluginInfo HashingEncoder::info() {
  return {/*short_name=*/"hashing",
          /*long_name=*/"Feature-hashing bag of word n-grams",
          /*version=*/"1.0.0",
          /*description=*/
          "Signed hashing of word n-grams into a fixed number of buckets; "
          "dense and sparse, no fitting.",
          /*params=*/table().specs()};
}

const ParamTable<HashingEncoder::Config>& HashingEncoder::table() {
  static const ParamTable<Config> declared = [] {
    ParamTable<Config> t;
    t.add(param_int("dim", 512, "number of hash buckets (vector dimension)", 1, 1 << 24),
          &Config::dim);
    t.add(param_int("ngrams", 2, "longest word n-gram that is hashed", 1, 3), &Config::ngrams);
    t.add(param_bool("normalize", true, "scale every vector to unit L2 norm"), &Config::normalize);
    t.add(param_bool("sublinear_tf", true, "weight a feature by 1 + log(count)"),
          &Config::sublinear_tf);
    t.add(param_int("seed", 0, "hash salt: another seed gives another bucket layout", 0),
          &Config::seed);
    return t;
  }();
  return declared;
}

HashingEncoder::HashingEncoder(const Params& p) : cfg_(table().read(p)) {}

namespace {

uint64_t fnv1a(uint64_t h, std::string_view s) {
  for (unsigned char c : s) {
    h ^= static_cast<uint64_t>(std::tolower(c));
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

void HashingEncoder::features(std::string_view text) {
  words_.clear();
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && !std::isalnum(static_cast<unsigned char>(text[i]))) ++i;
    size_t j = i;
    while (j < text.size() && std::isalnum(static_cast<unsigned char>(text[j]))) ++j;
    if (j > i) words_.push_back(text.substr(i, j - i));
    i = j;
  }
  scratch_.clear();
  const uint64_t base = 14695981039346656037ull ^ (cfg_.seed * 0x9E3779B97F4A7C15ull);
  for (size_t w = 0; w < words_.size(); ++w) {
    uint64_t h = base;
    for (int n = 0; n < cfg_.ngrams && w + static_cast<size_t>(n) < words_.size(); ++n) {
      // n-grams of different lengths hash differently because the separator is mixed in.
      h = fnv1a(n == 0 ? h : fnv1a(h, "\x1f"), words_[w + static_cast<size_t>(n)]);
      uint64_t mixed = h ^ (static_cast<uint64_t>(n + 1) * 0xBF58476D1CE4E5B9ull);
      mixed ^= mixed >> 31;
      const auto bucket = static_cast<uint32_t>(mixed % cfg_.dim);
      const float sign = ((mixed >> 63) & 1u) ? -1.0f : 1.0f;
      scratch_.emplace_back(bucket, sign);
    }
  }
  std::sort(scratch_.begin(), scratch_.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  // Merge equal buckets: signed counts.
  size_t out = 0;
  for (size_t k = 0; k < scratch_.size(); ++k) {
    if (out > 0 && scratch_[out - 1].first == scratch_[k].first) {
      scratch_[out - 1].second += scratch_[k].second;
    } else {
      scratch_[out++] = scratch_[k];
    }
  }
  scratch_.resize(out);
  // Colliding features of opposite signs cancel; drop exact zeros so sparse == dense.
  scratch_.erase(std::remove_if(scratch_.begin(), scratch_.end(),
                                [](const auto& f) { return f.second == 0.0f; }),
                 scratch_.end());
  if (cfg_.sublinear_tf) {
    for (auto& f : scratch_) {
      const float c = std::fabs(f.second);
      f.second = std::copysign(1.0f + std::log(c), f.second);
    }
  }
  if (cfg_.normalize) {
    double norm = 0.0;
    for (const auto& f : scratch_) norm += static_cast<double>(f.second) * f.second;
    if (norm > 0.0) {
      const auto inv = static_cast<float>(1.0 / std::sqrt(norm));
      for (auto& f : scratch_) f.second *= inv;
    }
  }
}

void HashingEncoder::encode(const std::string_view* texts, size_t n, float* out) {
  std::fill(out, out + n * cfg_.dim, 0.0f);
  for (size_t i = 0; i < n; ++i) {
    features(texts[i]);
    for (const auto& [bucket, weight] : scratch_) out[i * cfg_.dim + bucket] = weight;
  }
}

SparseVector HashingEncoder::encode_sparse(std::string_view text) {
  features(text);
  SparseVector v;
  v.indices.reserve(scratch_.size());
  v.values.reserve(scratch_.size());
  for (const auto& [bucket, weight] : scratch_) {
    v.indices.push_back(bucket);
    v.values.push_back(weight);
  }
  return v;
}

}  // namespace lithe::plugins

LITHE_ENCODER_PLUGIN(lithe::plugins::HashingEncoder)
