#include "wordpiece.h"

#include <unicode/locid.h>
#include <unicode/normalizer2.h>
#include <unicode/uchar.h>
#include <unicode/unistr.h>
#include <unicode/utypes.h>

#include <dlfcn.h>

#include <array>
#include <fstream>
#include <stdexcept>

namespace lithe::plugins::bert {

namespace {

constexpr size_t kMaxWordChars = 100;  // BertTokenizer's max_input_chars_per_word
const std::array<std::string_view, 5> kSpecials = {"[PAD]", "[UNK]", "[CLS]", "[SEP]", "[MASK]"};

std::u32string to_u32(const icu::UnicodeString& s) {
  std::u32string out(static_cast<size_t>(s.countChar32()), U'\0');
  UErrorCode err = U_ZERO_ERROR;
  s.toUTF32(reinterpret_cast<UChar32*>(out.data()), static_cast<int32_t>(out.size()), err);
  return out;
}

icu::UnicodeString to_icu(const std::u32string& s) {
  return icu::UnicodeString::fromUTF32(reinterpret_cast<const UChar32*>(s.data()),
                                       static_cast<int32_t>(s.size()));
}

std::string to_utf8(const std::u32string& s) {
  std::string out;
  to_icu(s).toUTF8String(out);
  return out;
}

// ICU keeps its normaliser singletons until u_cleanup(), which is unsafe while anything else in
// the process uses ICU. Unloading this plugin would unload ICU with them (a leak to LeakSanitizer
// and to a long-lived host that reloads plugins): keep ICU loaded for the process's lifetime.
void keep_icu_loaded() {
  static const bool pinned = [] {
    Dl_info where{};
    if (dladdr(reinterpret_cast<void*>(&u_errorName), &where) == 0 || where.dli_fname == nullptr)
      return false;
    return dlopen(where.dli_fname, RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE) != nullptr;
  }();
  (void)pinned;
}

std::u32string normalized(const std::u32string& s, bool decompose) {
  keep_icu_loaded();
  UErrorCode err = U_ZERO_ERROR;
  const icu::Normalizer2* n =
      decompose ? icu::Normalizer2::getNFDInstance(err) : icu::Normalizer2::getNFCInstance(err);
  if (U_FAILURE(err)) throw std::runtime_error("bert: ICU has no Unicode normalisation data");
  icu::UnicodeString out = n->normalize(to_icu(s), err);
  if (U_FAILURE(err)) throw std::runtime_error("bert: Unicode normalisation failed");
  return to_u32(out);
}

// Python's str.lower(): full case mapping, final sigma included, no locale.
std::u32string lowered(const std::u32string& s) {
  icu::UnicodeString u = to_icu(s);
  u.toLower(icu::Locale::getRoot());
  return to_u32(u);
}

bool is_control(char32_t c) {
  if (c == U'\t' || c == U'\n' || c == U'\r') return false;
  return (U_GET_GC_MASK(static_cast<UChar32>(c)) & U_GC_C_MASK) != 0;
}

bool is_whitespace(char32_t c) {
  return c == U' ' || c == U'\t' || c == U'\n' || c == U'\r' ||
         u_charType(static_cast<UChar32>(c)) == U_SPACE_SEPARATOR;
}

// What Python's str.split() splits at, once control characters are gone.
bool is_separator(char32_t c) { return u_isUWhiteSpace(static_cast<UChar32>(c)) != 0; }

bool is_punctuation(char32_t c) {
  if ((c >= 33 && c <= 47) || (c >= 58 && c <= 64) || (c >= 91 && c <= 96) ||
      (c >= 123 && c <= 126))
    return true;
  return (U_GET_GC_MASK(static_cast<UChar32>(c)) & U_GC_P_MASK) != 0;
}

bool is_cjk(char32_t c) {
  return (c >= 0x4E00 && c <= 0x9FFF) || (c >= 0x3400 && c <= 0x4DBF) ||
         (c >= 0x20000 && c <= 0x2A6DF) || (c >= 0x2A700 && c <= 0x2B73F) ||
         (c >= 0x2B740 && c <= 0x2B81F) || (c >= 0x2B820 && c <= 0x2CEAF) ||
         (c >= 0xF900 && c <= 0xFAFF) || (c >= 0x2F800 && c <= 0x2FA1F);
}

std::vector<std::u32string> split_whitespace(const std::u32string& s) {
  std::vector<std::u32string> out;
  std::u32string cur;
  for (char32_t c : s) {
    if (is_separator(c)) {
      if (!cur.empty()) out.push_back(std::move(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(std::move(cur));
  return out;
}

bool is_special(const std::u32string& word) {
  for (std::string_view s : kSpecials)
    if (word.size() == s.size() && std::equal(s.begin(), s.end(), word.begin())) return true;
  return false;
}

// The basic tokenizer on code points.
std::vector<std::u32string> basic_words(std::string_view text, const TokenizerOptions& o) {
  const std::u32string raw = to_u32(icu::UnicodeString::fromUTF8(
      icu::StringPiece(text.data(), static_cast<int32_t>(text.size()))));
  std::u32string clean;
  clean.reserve(raw.size());
  for (char32_t c : raw) {
    if (c == 0 || c == 0xFFFD || is_control(c)) continue;
    if (is_whitespace(c)) {
      clean += U' ';
    } else if (o.split_cjk && is_cjk(c)) {
      clean += U' ';
      clean += c;
      clean += U' ';
    } else {
      clean += c;
    }
  }
  const bool strip = o.accents == TokenizerOptions::Accents::Strip ||
                     (o.accents == TokenizerOptions::Accents::Default && o.lower_case);
  std::vector<std::u32string> out;
  for (std::u32string word : split_whitespace(normalized(clean, /*decompose=*/false))) {
    if (is_special(word)) {
      out.push_back(std::move(word));
      continue;
    }
    if (o.lower_case) word = lowered(word);
    if (strip) {
      std::u32string kept;
      for (char32_t c : normalized(word, /*decompose=*/true))
        if (u_charType(static_cast<UChar32>(c)) != U_NON_SPACING_MARK) kept += c;
      word = std::move(kept);
    }
    std::u32string cur;
    auto flush = [&] {
      for (auto& piece : split_whitespace(cur)) out.push_back(std::move(piece));
      cur.clear();
    };
    for (char32_t c : word) {
      if (is_punctuation(c)) {
        flush();
        out.emplace_back(1, c);
      } else {
        cur += c;
      }
    }
    flush();
  }
  return out;
}

}  // namespace

WordPieceTokenizer::WordPieceTokenizer(const std::string& vocab_path, TokenizerOptions options)
    : options_(options) {
  std::ifstream in(vocab_path, std::ios::binary);
  if (!in) throw std::runtime_error(vocab_path + ": cannot open the vocabulary");
  std::string line;
  int32_t next = 0;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    vocab_[line] = next++;  // a repeated token keeps its last line, as Hugging Face's loader
  }
  vocab_size_ = static_cast<size_t>(next);
  cls_ = id("[CLS]");
  sep_ = id("[SEP]");
  unk_ = id("[UNK]");
  for (auto [name, value] : {std::pair{"[CLS]", cls_}, {"[SEP]", sep_}, {"[UNK]", unk_}})
    if (value < 0)
      throw std::runtime_error(vocab_path + ": the vocabulary has no " + name +
                               " token (a BERT vocabulary needs [CLS], [SEP] and [UNK])");
}

int32_t WordPieceTokenizer::id(const std::string& token) const {
  auto it = vocab_.find(token);
  return it == vocab_.end() ? -1 : it->second;
}

std::vector<std::string> WordPieceTokenizer::basic_tokens(std::string_view text) const {
  std::vector<std::string> out;
  for (const auto& w : basic_words(text, options_)) out.push_back(to_utf8(w));
  return out;
}

void WordPieceTokenizer::wordpiece(const std::u32string& word, std::vector<int32_t>& out) const {
  if (word.size() > kMaxWordChars) {
    out.push_back(unk_);
    return;
  }
  const size_t first = out.size();
  size_t start = 0;
  while (start < word.size()) {
    int32_t found = -1;
    size_t end = word.size();
    for (; end > start; --end) {
      std::string piece = (start > 0 ? "##" : "") + to_utf8(word.substr(start, end - start));
      if ((found = id(piece)) >= 0) break;
    }
    if (found < 0) {  // one unmatched piece makes the whole word unknown
      out.resize(first);
      out.push_back(unk_);
      return;
    }
    out.push_back(found);
    start = end;
  }
}

std::vector<int32_t> WordPieceTokenizer::encode(std::string_view text, size_t max_length) const {
  std::vector<int32_t> ids{cls_};
  for (const auto& word : basic_words(text, options_)) {
    if (is_special(word)) {
      ids.push_back(id(to_utf8(word)) >= 0 ? id(to_utf8(word)) : unk_);
    } else {
      wordpiece(word, ids);
    }
    if (ids.size() >= max_length - 1) break;
  }
  if (ids.size() > max_length - 1) ids.resize(max_length - 1);
  ids.push_back(sep_);
  return ids;
}

}  // namespace lithe::plugins::bert
