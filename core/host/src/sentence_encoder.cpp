#include "lithe/host/sentence_encoder.h"

#include <cctype>
#include <string>
#include <unordered_map>

namespace lithe::host {

ParamSpec encoder_text_unit_param() {
  return param_string(kEncoderTextUnitParam, "text",
                      "text = encode each text whole, sentence = encode each sentence and take the "
                      "mean of their vectors (docs/encoders.md)",
                      {"text", "sentence"});
}

namespace {

bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

}  // namespace

std::vector<std::string_view> split_sentences(std::string_view text) {
  std::vector<std::string_view> out;
  size_t begin = 0;
  auto emit = [&](size_t end) {
    while (begin < end && is_space(text[begin])) ++begin;
    size_t last = end;
    while (last > begin && is_space(text[last - 1])) --last;
    if (last > begin) out.push_back(text.substr(begin, last - begin));
    begin = end;
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const bool full_stop = text[i] == '.' && (i + 1 == text.size() || is_space(text[i + 1]));
    if (full_stop)
      emit(i + 1);
    else if (text[i] == '\n')
      emit(i);
  }
  emit(text.size());
  if (out.empty()) out.push_back(text);
  return out;
}

SentenceEncoder::SentenceEncoder(std::unique_ptr<Encoder> inner) : inner_(std::move(inner)) {}

void SentenceEncoder::encode(const std::string_view* texts, size_t n, float* out) {
  // Each text's sentences as indices into the call's distinct sentences.
  std::vector<std::string_view> distinct;
  std::unordered_map<std::string_view, size_t> index;
  std::vector<std::vector<size_t>> rows(n);
  for (size_t i = 0; i < n; ++i)
    for (std::string_view s : split_sentences(texts[i])) {
      auto [it, added] = index.try_emplace(s, distinct.size());
      if (added) distinct.push_back(s);
      rows[i].push_back(it->second);
    }
  const size_t d = dim();
  std::vector<float> vectors(distinct.size() * d);
  inner_->encode(distinct.data(), distinct.size(), vectors.data());
  std::vector<double> sum(d);
  for (size_t i = 0; i < n; ++i) {
    std::fill(sum.begin(), sum.end(), 0.0);
    for (size_t r : rows[i])
      for (size_t k = 0; k < d; ++k) sum[k] += vectors[r * d + k];
    const double count = static_cast<double>(rows[i].size());
    for (size_t k = 0; k < d; ++k) out[i * d + k] = static_cast<float>(sum[k] / count);
  }
}

void SentenceEncoder::fit(const std::string_view* texts, size_t n) {
  std::vector<std::string_view> sentences;
  for (size_t i = 0; i < n; ++i)
    for (std::string_view s : split_sentences(texts[i])) sentences.push_back(s);
  inner_->fit(sentences.data(), sentences.size());
}

const CachedEncoder* encoder_cache(const Encoder& e) {
  if (const auto* s = dynamic_cast<const SentenceEncoder*>(&e)) return encoder_cache(s->inner());
  return dynamic_cast<const CachedEncoder*>(&e);
}

CachedEncoder* encoder_cache(Encoder& e) {
  return const_cast<CachedEncoder*>(encoder_cache(static_cast<const Encoder&>(e)));
}

}  // namespace lithe::host
