// The BEHAVIOR object taxonomy (bddl's hierarchy_owned.json / hierarchy_all.json): a WordNet
// synset tree rooted at entity.n.01 whose nodes carry iGibson model categories and abilities
// (openable, toggleable, cleaningTool, heatSource with its parameters, ...). A synset listed
// under several parents (milk.n.01, pot.n.01, ...) is one node with several parents, as in
// upstream's ObjectTaxonomy. Simulators use the abilities to decide which states an object has.
#ifndef LITHE_ACTIVITY_TAXONOMY_H_
#define LITHE_ACTIVITY_TAXONOMY_H_

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "lithe/sdk/types.h"

namespace lithe::activity {

class Taxonomy {
 public:
  struct Synset {
    std::string name;
    std::vector<std::string> igibson_categories;
    Abilities abilities = 0;
    // Ability parameters by ability bit, e.g. heatSource: temperature 1000, requires_closed 1
    // (booleans as 0/1).
    std::map<int, std::map<std::string, double>> parameters;
    std::vector<std::string> parents;   // in file order
    std::vector<std::string> children;  // in file order
  };

  // Parses a hierarchy file. Throws InvalidArgument naming the file and what is wrong
  // (unreadable, not JSON, a node without a name, an ability lithe does not know).
  static Taxonomy load(const std::filesystem::path& file);
  static Taxonomy parse(std::string_view json_text, const std::string& source);

  const std::string& source() const { return source_; }
  size_t size() const { return synsets_.size(); }
  const std::string& root() const { return root_; }
  // nullptr if the synset is not in the taxonomy (e.g. agent.n.01).
  const Synset* find(std::string_view synset) const;
  bool contains(std::string_view synset) const { return find(synset) != nullptr; }
  // 0 for an unknown synset.
  Abilities abilities(std::string_view synset) const;
  // nullptr unless the synset has the ability.
  const std::map<std::string, double>* ability_parameters(std::string_view synset,
                                                          lithe_ability ability) const;
  // Every ancestor once, nearest first (breadth-first over parents), the root last.
  std::vector<std::string> ancestors(std::string_view synset) const;
  // True if `ancestor` is `synset` or one of its ancestors.
  bool is_a(std::string_view synset, std::string_view ancestor) const;
  // The iGibson categories of the synset and all its descendants, sorted and unique (what
  // upstream's get_subtree_igibson_categories samples models from).
  std::vector<std::string> subtree_igibson_categories(std::string_view synset) const;

 private:
  std::string source_;
  std::string root_;
  std::unordered_map<std::string, Synset> synsets_;
};

}  // namespace lithe::activity

#endif  // LITHE_ACTIVITY_TAXONOMY_H_
