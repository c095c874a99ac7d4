// BERT's tokenizer as Hugging Face's BertTokenizer does it: a basic tokenizer (clean-up of
// control characters and whitespace, CJK characters split off, NFC, lower-casing and accent
// stripping when uncased, punctuation split off) and greedy longest-match-first WordPiece with
// "##" continuations, [UNK] for a word longer than 100 characters or with no match, and
// [CLS] ... [SEP] around at most max_length - 2 pieces. Unicode properties come from ICU.
//
// Special tokens ([CLS], [SEP], [UNK], [PAD], [MASK]) written in a text as words of their own
// are kept whole, as BertTokenizer's never_split does.
#ifndef LITHE_PLUGINS_ENCODER_BERT_WORDPIECE_H_
#define LITHE_PLUGINS_ENCODER_BERT_WORDPIECE_H_

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace lithe::plugins::bert {

struct TokenizerOptions {
  bool lower_case = true;
  // Hugging Face's strip_accents: unset follows lower_case.
  enum class Accents { Default, Strip, Keep } accents = Accents::Default;
  bool split_cjk = true;
};

class WordPieceTokenizer {
 public:
  // Reads vocab.txt (one token a line, id = line number). Throws std::runtime_error naming the
  // file when it cannot be read or lacks [CLS], [SEP] or [UNK].
  WordPieceTokenizer(const std::string& vocab_path, TokenizerOptions options);

  // The words of the basic tokenizer (UTF-8).
  std::vector<std::string> basic_tokens(std::string_view text) const;
  // [CLS] pieces... [SEP], at most max_length ids (max_length >= 2).
  std::vector<int32_t> encode(std::string_view text, size_t max_length) const;

  size_t vocab_size() const { return vocab_size_; }
  int32_t id(const std::string& token) const;  // -1 when absent

 private:
  void wordpiece(const std::u32string& word, std::vector<int32_t>& out) const;
  std::unordered_map<std::string, int32_t> vocab_;
  size_t vocab_size_ = 0;
  TokenizerOptions options_;
  int32_t cls_ = -1, sep_ = -1, unk_ = -1;
};

}  // namespace lithe::plugins::bert

#endif  // LITHE_PLUGINS_ENCODER_BERT_WORDPIECE_H_
