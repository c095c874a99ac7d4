#include "wordnet_encoder.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>

namespace lithe::plugins {

namespace {

namespace fs = std::filesystem;

constexpr const char* kPosName[] = {"noun", "verb", "adj"};
constexpr char kPosChar[] = {'n', 'v', 'a'};
constexpr const char* kDefaultFolder = "/usr/share/wordnet";  // Debian's wordnet-base

// WordNet's detachment rules (morphy): suffix -> replacement, per part of speech.
const std::vector<std::pair<std::string, std::string>> kRules[] = {
    {{"s", ""},
     {"ses", "s"},
     {"xes", "x"},
     {"zes", "z"},
     {"ches", "ch"},
     {"shes", "sh"},
     {"men", "man"},
     {"ies", "y"}},
    {{"s", ""},
     {"ies", "y"},
     {"es", "e"},
     {"es", ""},
     {"ed", "e"},
     {"ed", ""},
     {"ing", "e"},
     {"ing", ""}},
    {{"er", ""}, {"est", ""}, {"er", "e"}, {"est", "e"}}};

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw InvalidArgument("wordnet: cannot read " + p.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

uint64_t fnv1a(std::string_view s) {
  uint64_t h = 14695981039346656037ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// One process-wide copy of each database: several encoders (and tests) share it.
std::shared_ptr<WordNet> open_database(const std::string& folder) {
  static std::mutex mutex;
  static std::map<std::string, std::weak_ptr<WordNet>> open;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto db = open[folder].lock()) return db;
  auto db = std::make_shared<WordNet>(folder);
  open[folder] = db;
  return db;
}

constexpr size_t kWordMemo = 1 << 16;  // words whose concepts are kept

std::mutex hypernym_mutex;  // the lazily filled hypernym table of shared databases

}  // namespace

WordNet::WordNet(const std::string& folder) : folder_(folder) {
  for (int p = 0; p < kPosCount; ++p) {
    const fs::path index = fs::path(folder) / (std::string("index.") + kPosName[p]);
    if (!fs::exists(index))
      throw InvalidArgument("wordnet: no WordNet database in '" + folder + "' (" + index.string() +
                            " is missing): install Debian's wordnet-base (scripts/setup.sh does), "
                            "or name the dict folder with the parameter 'database' or "
                            "LITHE_WORDNET_DIR");
    std::istringstream lines(read_file(index));
    std::string line;
    while (std::getline(lines, line)) {
      if (line.empty() || line[0] == ' ') continue;  // the licence header
      std::istringstream f(line);
      std::string lemma, pos, word;
      size_t synsets = 0, pointers = 0;
      f >> lemma >> pos >> synsets >> pointers;
      for (size_t i = 0; i < pointers; ++i) f >> word;
      size_t senses = 0, tagged = 0;
      f >> senses >> tagged;
      auto& list = index_[p][lemma];
      for (size_t i = 0; i < synsets; ++i) {
        uint32_t offset = 0;
        if (f >> offset) list.push_back({static_cast<Pos>(p), offset});
      }
      if (!f) throw InvalidArgument("wordnet: " + index.string() + ": malformed line: " + line);
    }
    data_[p] = read_file(fs::path(folder) / (std::string("data.") + kPosName[p]));
    const fs::path exc = fs::path(folder) / (std::string(kPosName[p]) + ".exc");
    std::istringstream exc_lines(read_file(exc));
    while (std::getline(exc_lines, line)) {
      std::istringstream f(line);
      std::string inflected, base;
      f >> inflected;
      while (f >> base) exceptions_[p][inflected].push_back(base);
    }
  }
}

const std::vector<WordNet::Synset>& WordNet::lookup(Pos pos, const std::string& lemma) const {
  static const std::vector<Synset> none;
  auto it = index_[pos].find(lemma);
  return it == index_[pos].end() ? none : it->second;
}

std::vector<std::string> WordNet::base_forms(Pos pos, const std::string& word) const {
  std::vector<std::string> forms;
  auto add = [&](const std::string& f) {
    if (!lookup(pos, f).empty() && std::find(forms.begin(), forms.end(), f) == forms.end())
      forms.push_back(f);
  };
  add(word);
  if (auto it = exceptions_[pos].find(word); it != exceptions_[pos].end())
    for (const auto& base : it->second) add(base);
  for (const auto& [suffix, replacement] : kRules[pos])
    if (word.size() > suffix.size() &&
        word.compare(word.size() - suffix.size(), suffix.size(), suffix) == 0)
      add(word.substr(0, word.size() - suffix.size()) + replacement);
  return forms;
}

const std::vector<WordNet::Synset>& WordNet::hypernyms(const Synset& s) {
  std::lock_guard<std::mutex> lock(hypernym_mutex);
  auto [it, fresh] = hypernyms_.try_emplace(s);
  if (!fresh) return it->second;
  const std::string& data = data_[s.pos];
  if (s.offset >= data.size())
    throw InvalidArgument("wordnet: synset offset " + std::to_string(s.offset) + " outside data." +
                          kPosName[s.pos] + " in " + folder_);
  const size_t end = data.find('\n', s.offset);
  std::istringstream f(data.substr(s.offset, end - s.offset));
  // offset lex_filenum ss_type w_cnt (word lex_id)... p_cnt (symbol offset pos source/target)...
  std::string offset, lexfile, type, word, lexid;
  f >> offset >> lexfile >> type;
  unsigned words = 0;
  f >> std::hex >> words >> std::dec;
  for (unsigned i = 0; i < words; ++i) f >> word >> lexid;
  size_t pointers = 0;
  f >> pointers;
  for (size_t i = 0; i < pointers; ++i) {
    std::string symbol, pos, source_target;
    uint32_t target = 0;
    f >> symbol >> target >> pos >> source_target;
    if (symbol == "@" || symbol == "@i") it->second.push_back({s.pos, target});
  }
  return it->second;
}

PluginInfo WordNetEncoder::info() {
  return {/*short_name=*/"wordnet",
          /*long_name=*/"WordNet concepts with hypernyms, TF-IDF",
          /*version=*/"1.0.0",
          /*description=*/
          "Words and object names to WordNet 3.0 synsets and their hypernym "
          "ancestors, TF-IDF weighted, hashed; needs Debian's wordnet-base.",
          /*params=*/table().specs()};
}

const ParamTable<WordNetEncoder::Config>& WordNetEncoder::table() {
  static const ParamTable<Config> declared = [] {
    ParamTable<Config> t;
    t.add(param_string("database", "",
                       "WordNet dict folder; empty = $LITHE_WORDNET_DIR, else /usr/share/wordnet"),
          &Config::database);
    t.add(param_int("dim", 16384, "number of hash buckets (vector dimension)", 1, 1 << 24),
          &Config::dim);
    t.add(param_float("decay", 0.5, "weight factor per hypernym step", 0, 1), &Config::decay);
    t.add(param_int("max_depth", 20, "hypernym steps followed", 0, 100), &Config::max_depth);
    return t;
  }();
  return declared;
}

WordNetEncoder::WordNetEncoder(const Params& p) : cfg_(table().read(p)) {
  std::string folder = cfg_.database;
  if (folder.empty()) {
    const char* env = std::getenv("LITHE_WORDNET_DIR");
    folder = env && *env ? env : kDefaultFolder;
  }
  wordnet_ = open_database(folder);
}

void WordNetEncoder::add_synset(const WordNet::Synset& s, double weight,
                                std::map<std::string, double>& out) {
  // Breadth first: an ancestor reached on several paths counts once, at its nearest distance.
  std::set<WordNet::Synset> seen{s};
  std::vector<WordNet::Synset> level{s};
  double w = weight;
  for (int depth = 0; !level.empty() && depth <= cfg_.max_depth; ++depth, w *= cfg_.decay) {
    std::vector<WordNet::Synset> next;
    for (const auto& x : level) {
      char key[16];
      std::snprintf(key, sizeof key, "%c%08u", kPosChar[x.pos], x.offset);
      out[key] += w;
      for (const auto& h : wordnet_->hypernyms(x))
        if (seen.insert(h).second) next.push_back(h);
    }
    level = std::move(next);
  }
}

const std::map<std::string, double>& WordNetEncoder::word_concepts(std::string token) {
  // Texts repeat their words: each word is looked up and expanded once.
  if (auto it = word_memo_.find(token); it != word_memo_.end()) return it->second;
  if (word_memo_.size() >= kWordMemo) word_memo_.clear();
  const std::string key = token;
  std::map<std::string, double>& out = word_memo_[key];
  // An object name: <category>_<number> is its category's first noun sense.
  const size_t cut = token.find_last_of('_');
  if (cut != std::string::npos && cut > 0 && cut + 1 < token.size() &&
      std::all_of(token.begin() + static_cast<long>(cut) + 1, token.end(),
                  [](unsigned char c) { return std::isdigit(c); })) {
    const auto& senses = wordnet_->lookup(WordNet::Noun, token.substr(0, cut));
    if (!senses.empty()) {
      add_synset(senses[0], 1.0, out);
      return out;
    }
    token.resize(cut);
  }
  // A word: its senses in every part of speech, weighted 1/rank, one unit of weight in all.
  std::vector<std::pair<WordNet::Synset, double>> senses;
  for (int pos = 0; pos < WordNet::kPosCount; ++pos) {
    std::set<WordNet::Synset> seen;
    for (const auto& form : wordnet_->base_forms(static_cast<WordNet::Pos>(pos), token)) {
      const auto& list = wordnet_->lookup(static_cast<WordNet::Pos>(pos), form);
      for (size_t r = 0; r < list.size(); ++r)
        if (seen.insert(list[r]).second) senses.emplace_back(list[r], 1.0 / double(r + 1));
    }
  }
  if (senses.empty()) {  // numbers, names, function words: the word itself
    if (std::any_of(token.begin(), token.end(), [](unsigned char c) { return std::isalpha(c); }))
      out["w:" + token] += 1.0;
    return out;
  }
  double total = 0;
  for (const auto& s : senses) total += s.second;
  for (const auto& [synset, w] : senses) add_synset(synset, w / total, out);
  return out;
}

std::map<std::string, double> WordNetEncoder::concepts(std::string_view text) {
  std::map<std::string, double> out;
  size_t i = 0;
  auto word_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '\'';
  };
  while (i < text.size()) {
    while (i < text.size() && !word_char(text[i])) ++i;
    size_t j = i;
    while (j < text.size() && word_char(text[j])) ++j;
    std::string token(text.substr(i, j - i));
    i = j;
    std::transform(token.begin(), token.end(), token.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    while (!token.empty() && !std::isalnum(static_cast<unsigned char>(token.back())))
      token.pop_back();
    if (token.empty()) continue;
    for (const auto& [id, w] : word_concepts(token)) out[id] += w;
  }
  return out;
}

void WordNetEncoder::fit(const std::string_view* texts, size_t n) {
  std::unordered_map<std::string, double> df;
  for (size_t i = 0; i < n; ++i)
    for (const auto& c : concepts(texts[i])) df[c.first] += 1.0;
  idf_.clear();
  // Smoothed IDF (as scikit-learn): ln((1 + N) / (1 + df)) + 1, never zero.
  for (const auto& [id, count] : df) idf_[id] = std::log((1.0 + double(n)) / (1.0 + count)) + 1.0;
  unseen_idf_ = std::log(1.0 + double(n)) + 1.0;
}

SparseVector WordNetEncoder::vectorize(std::string_view text) {
  std::map<uint32_t, double> buckets;
  for (const auto& [id, tf] : concepts(text)) {
    double idf = 1.0;
    if (!idf_.empty()) {
      auto it = idf_.find(id);
      idf = it == idf_.end() ? unseen_idf_ : it->second;
    }
    buckets[static_cast<uint32_t>(fnv1a(id) % cfg_.dim)] += tf * idf;
  }
  double norm = 0;
  for (const auto& b : buckets) norm += b.second * b.second;
  SparseVector v;
  for (const auto& [bucket, w] : buckets) {
    v.indices.push_back(bucket);
    v.values.push_back(static_cast<float>(w / std::sqrt(norm)));
  }
  return v;
}

void WordNetEncoder::encode(const std::string_view* texts, size_t n, float* out) {
  std::fill(out, out + n * cfg_.dim, 0.0f);
  for (size_t i = 0; i < n; ++i) {
    const SparseVector v = vectorize(texts[i]);
    for (size_t k = 0; k < v.indices.size(); ++k) out[i * cfg_.dim + v.indices[k]] = v.values[k];
  }
}

SparseVector WordNetEncoder::encode_sparse(std::string_view text) { return vectorize(text); }

}  // namespace lithe::plugins

LITHE_ENCODER_PLUGIN(lithe::plugins::WordNetEncoder)
