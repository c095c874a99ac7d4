#include "lithe/activity/taxonomy.h"

#include <algorithm>
#include <bit>
#include <deque>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "lithe/sdk/error.h"

namespace lithe::activity {

namespace {

using nlohmann::json;

class Loader {
 public:
  Loader(std::unordered_map<std::string, Taxonomy::Synset>& out, const std::string& source)
      : out_(out), source_(source) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InvalidArgument(source_ + ": " + what);
  }

  // Iterative: hierarchy files are 14 levels deep, but a hostile one need not be.
  std::string walk(const json& root) {
    std::string root_name;
    std::vector<std::pair<const json*, std::string>> todo{{&root, ""}};
    while (!todo.empty()) {
      auto [node, parent] = todo.back();
      todo.pop_back();
      if (!node->is_object() || !node->contains("name") || !(*node)["name"].is_string()) {
        fail("expected every node to be an object with a \"name\" string");
      }
      const std::string name = (*node)["name"].get<std::string>();
      if (root_name.empty()) root_name = name;
      auto [it, first] = out_.try_emplace(name);
      Taxonomy::Synset& s = it->second;
      if (!parent.empty() &&
          std::find(s.parents.begin(), s.parents.end(), parent) == s.parents.end()) {
        s.parents.push_back(parent);
        auto& siblings = out_[parent].children;
        if (std::find(siblings.begin(), siblings.end(), name) == siblings.end())
          siblings.push_back(name);
      }
      if (!first) continue;  // a repeated synset has an identical subtree: read it once
      s.name = name;
      read_fields(*node, s);
      if (auto c = node->find("children"); c != node->end()) {
        if (!c->is_array()) fail("expected \"children\" of '" + name + "' to be an array");
        for (auto k = c->rbegin(); k != c->rend(); ++k) todo.emplace_back(&*k, name);
      }
    }
    return root_name;
  }

 private:
  void read_fields(const json& node, Taxonomy::Synset& s) const {
    if (auto c = node.find("igibson_categories"); c != node.end()) {
      if (!c->is_array()) fail("expected \"igibson_categories\" of '" + s.name + "' to be a list");
      for (const auto& x : *c) {
        if (!x.is_string())
          fail("expected the igibson_categories of '" + s.name + "' to be strings");
        s.igibson_categories.push_back(x.get<std::string>());
      }
    }
    if (auto a = node.find("abilities"); a != node.end()) {
      if (!a->is_object()) fail("expected \"abilities\" of '" + s.name + "' to be an object");
      for (const auto& [ability, params] : a->items()) {
        const auto bit = ability_from_name(ability);
        if (!bit) fail("unknown ability '" + ability + "' for '" + s.name + "'");
        s.abilities |= Abilities{1} << *bit;
        auto& values = s.parameters[*bit];
        if (!params.is_object()) continue;
        for (const auto& [key, v] : params.items()) {
          if (v.is_boolean()) {
            values[key] = v.get<bool>() ? 1.0 : 0.0;
          } else if (v.is_number()) {
            values[key] = v.get<double>();
          }
        }
      }
    }
  }

  std::unordered_map<std::string, Taxonomy::Synset>& out_;
  const std::string& source_;
};

}  // namespace

Taxonomy Taxonomy::parse(std::string_view json_text, const std::string& source) {
  json doc;
  try {
    doc = json::parse(json_text.begin(), json_text.end());
  } catch (const json::parse_error& e) {
    throw InvalidArgument(source + ": expected a JSON taxonomy: " + e.what());
  }
  Taxonomy t;
  t.source_ = source;
  t.root_ = Loader(t.synsets_, source).walk(doc);
  return t;
}

Taxonomy Taxonomy::load(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InvalidArgument(file.string() + ": cannot read the taxonomy file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), file.string());
}

const Taxonomy::Synset* Taxonomy::find(std::string_view synset) const {
  auto it = synsets_.find(std::string(synset));
  return it == synsets_.end() ? nullptr : &it->second;
}

Abilities Taxonomy::abilities(std::string_view synset) const {
  const Synset* s = find(synset);
  return s ? s->abilities : 0;
}

const std::map<std::string, double>* Taxonomy::ability_parameters(std::string_view synset,
                                                                  lithe_ability ability) const {
  const Synset* s = find(synset);
  if (!s || !(s->abilities & ability)) return nullptr;
  auto it = s->parameters.find(std::countr_zero(static_cast<Abilities>(ability)));
  return it == s->parameters.end() ? nullptr : &it->second;
}

std::vector<std::string> Taxonomy::ancestors(std::string_view synset) const {
  std::vector<std::string> out;
  std::set<std::string, std::less<>> seen{std::string(synset)};
  std::deque<std::string> queue{std::string(synset)};
  while (!queue.empty()) {
    const Synset* s = find(queue.front());
    queue.pop_front();
    if (!s) continue;
    for (const auto& p : s->parents) {
      if (seen.insert(p).second) {
        out.push_back(p);
        queue.push_back(p);
      }
    }
  }
  return out;
}

bool Taxonomy::is_a(std::string_view synset, std::string_view ancestor) const {
  if (synset == ancestor) return contains(synset);
  const auto all = ancestors(synset);
  return std::find(all.begin(), all.end(), ancestor) != all.end();
}

std::vector<std::string> Taxonomy::subtree_igibson_categories(std::string_view synset) const {
  std::set<std::string> cats, seen;
  std::vector<std::string> todo{std::string(synset)};
  while (!todo.empty()) {
    const std::string name = todo.back();
    todo.pop_back();
    const Synset* s = find(name);
    if (!s || !seen.insert(name).second) continue;
    cats.insert(s->igibson_categories.begin(), s->igibson_categories.end());
    todo.insert(todo.end(), s->children.begin(), s->children.end());
  }
  return {cats.begin(), cats.end()};
}

}  // namespace lithe::activity
