#include "char_trigram.h"

#include <cctype>
#include <cmath>

lithe::PluginInfo CharTrigramEncoder::info() {
  return {/*short_name=*/"char_trigram",
          /*long_name=*/"Character trigram encoder (example plugin)",
          /*version=*/"1.0.0",
          /*description=*/"Hashed character trigrams, L2-normalised; built out of tree.",
          /*params=*/{lithe::param_int("dim", 256, "number of hash buckets", 8, 1 << 20)}};
}

CharTrigramEncoder::CharTrigramEncoder(const lithe::Params& p)
    : dim_(static_cast<size_t>(p.get_int("dim"))) {}

void CharTrigramEncoder::encode(const std::string_view* texts, size_t n, float* out) {
  for (size_t i = 0; i < n; ++i) {
    float* row = out + i * dim_;
    std::fill(row, row + dim_, 0.0f);
    // Normalise to lower-case letters and digits with single spaces between words.
    std::string s = " ";
    for (unsigned char c : texts[i]) {
      if (std::isalnum(c)) {
        s += static_cast<char>(std::tolower(c));
      } else if (s.back() != ' ') {
        s += ' ';
      }
    }
    if (s.back() != ' ') s += ' ';
    for (size_t k = 0; k + 3 <= s.size(); ++k) {
      uint32_t h = 2166136261u;
      for (size_t j = k; j < k + 3; ++j) h = (h ^ static_cast<unsigned char>(s[j])) * 16777619u;
      row[h % dim_] += 1.0f;
    }
    double norm = 0;
    for (size_t d = 0; d < dim_; ++d) norm += row[d] * row[d];
    if (norm > 0)
      for (size_t d = 0; d < dim_; ++d) row[d] = static_cast<float>(row[d] / std::sqrt(norm));
  }
}

LITHE_ENCODER_PLUGIN(CharTrigramEncoder)
