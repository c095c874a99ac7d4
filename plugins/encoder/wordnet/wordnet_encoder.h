// wordnet: concept vectors from the WordNet 3.0 database (Debian's wordnet-base), no download.
//
// Each word of a text is mapped to its noun, verb and adjective synsets: through WordNet's
// exception lists and detachment rules (morphy) for inflected forms, and an object name
// `<category>_<n>` (cabinet_1, electric_refrigerator_2) straight to its category's first noun
// synset, since BEHAVIOR categories are WordNet synsets (cabinet.n.01). A word's weight is
// shared over its senses in proportion to 1/rank (WordNet lists senses by frequency), and every
// synset passes its weight on to its hypernym ancestors, times `decay` per step. Concept weights
// are TF-IDF, with IDF from the corpus given to fit (before any fit every IDF is 1); concepts are
// hashed (FNV-1a) into `dim` buckets and the vector is L2-normalised. So "cup" and "bowl" meet in
// crockery, tableware and artifact, where word overlap gives nothing. Words WordNet lacks are
// kept as words of their own, so that such texts still differ.
//
// Parameters: declared once in the .cpp (`lithe plugins`, docs/encoders.md's table).
//
// Version history: 1.0.0 first version.
#ifndef LITHE_PLUGINS_ENCODER_WORDNET_WORDNET_ENCODER_H_
#define LITHE_PLUGINS_ENCODER_WORDNET_WORDNET_ENCODER_H_

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "lithe/sdk/encoder.h"
#include "lithe/sdk/param_table.h"
#include "lithe/sdk/plugin.h"

namespace lithe::plugins {

// The parts of the WordNet database the encoder reads: lemma index, exception lists, and the
// hypernyms of a synset (read from the data file at the synset's byte offset on first use).
class WordNet {
 public:
  enum Pos { Noun, Verb, Adj, kPosCount };
  struct Synset {
    Pos pos;
    uint32_t offset;
    bool operator<(const Synset& o) const { return pos != o.pos ? pos < o.pos : offset < o.offset; }
    bool operator==(const Synset& o) const { return pos == o.pos && offset == o.offset; }
  };
  explicit WordNet(const std::string& folder);  // throws naming the folder and the fix

  // Synsets of a lemma as written in the index (lower case, '_' between words), by sense rank.
  const std::vector<Synset>& lookup(Pos pos, const std::string& lemma) const;
  // Base forms of a word (itself included) that the index has for pos: morphy.
  std::vector<std::string> base_forms(Pos pos, const std::string& word) const;
  const std::vector<Synset>& hypernyms(const Synset& s);

 private:
  std::string folder_;
  std::unordered_map<std::string, std::vector<Synset>> index_[kPosCount];
  std::unordered_map<std::string, std::vector<std::string>> exceptions_[kPosCount];
  std::string data_[kPosCount];  // the data files, read whole: a synset's id is its offset
  std::map<Synset, std::vector<Synset>> hypernyms_;
};

class WordNetEncoder : public Encoder {
 public:
  static PluginInfo info();
  explicit WordNetEncoder(const Params& params);

  size_t dim() const override { return cfg_.dim; }
  void encode(const std::string_view* texts, size_t n, float* out) override;
  bool has_sparse() const override { return true; }
  SparseVector encode_sparse(std::string_view text) override;
  bool needs_fit() const override { return true; }
  void fit(const std::string_view* texts, size_t n) override;

  // Concept (e.g. "n03147509", or "w:<word>") -> weight of one text before IDF: for tests and docs.
  std::map<std::string, double> concepts(std::string_view text);

 private:
  struct Config {
    std::string database;  // "" = $LITHE_WORDNET_DIR, else /usr/share/wordnet
    size_t dim = 0;
    double decay = 0;
    int max_depth = 0;
  };
  static const ParamTable<Config>& table();

  const std::map<std::string, double>& word_concepts(std::string token);
  void add_synset(const WordNet::Synset& s, double weight, std::map<std::string, double>& out);
  SparseVector vectorize(std::string_view text);
  const Config cfg_;
  std::shared_ptr<WordNet> wordnet_;
  std::unordered_map<std::string, double> idf_;  // empty before fit
  double unseen_idf_ = 1.0;
  std::unordered_map<std::string, std::map<std::string, double>> word_memo_;
};

}  // namespace lithe::plugins

#endif  // LITHE_PLUGINS_ENCODER_WORDNET_WORDNET_ENCODER_H_
