#include "lithe/world/categories.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "lithe/sdk/error.h"

namespace lithe::world {

extern const char* const kBuiltinCategoriesYaml;  // generated from data/categories.yaml

double Category::longest_side() const { return std::max({size[0], size[1], size[2]}); }

namespace {

Category parse_entry(const std::string& name, const YAML::Node& node, const std::string& origin) {
  auto fail = [&](const std::string& what) -> InvalidArgument {
    return InvalidArgument(origin + ": category '" + name + "': " + what);
  };
  if (!node.IsMap()) throw fail("expected a mapping");
  Category c;
  c.name = name;
  for (const auto& kv : node) {
    const auto key = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    try {
      if (key == "size") {
        if (!v.IsSequence() || v.size() != 3) throw fail("size must be [x, y, z]");
        for (size_t i = 0; i < 3; ++i) c.size[i] = v[i].as<double>();
      } else if (key == "mass") {
        c.mass = v.as<double>();
      } else if (key == "surface") {
        c.surface = v.as<bool>();
      } else if (key == "container") {
        c.container = v.as<bool>();
      } else if (key == "under_space") {
        c.under_space = v.as<bool>();
      } else if (key == "floor") {
        c.floor = v.as<bool>();
      } else if (key == "agent") {
        c.agent = v.as<bool>();
      } else if (key == "shape") {
        c.shape = v.as<std::string>();
      } else if (key == "source") {
        const auto s = v.as<std::string>();
        if (s == "inside") {
          c.source = SourceZone::Inside;
        } else if (s == "ontop") {
          c.source = SourceZone::OnTop;
        } else {
          throw fail("source must be inside or ontop, not '" + s + "'");
        }
      }
      // Other keys are ignored: backends may add their own.
    } catch (const YAML::Exception& e) {
      throw fail("key '" + key + "': " + e.what());
    }
  }
  for (double d : c.size)
    if (!(d >= 0)) throw fail("size entries must be >= 0");
  if (!c.floor && !c.agent && (c.volume() <= 0 || !(c.mass > 0)))
    throw fail("needs a positive size and mass");
  return c;
}

}  // namespace

CategoryTable CategoryTable::parse(std::string_view text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw InvalidArgument(origin + ": " + e.what());
  }
  const YAML::Node cats = root["categories"];
  if (!cats || !cats.IsMap()) throw InvalidArgument(origin + ": no 'categories' mapping");
  CategoryTable t;
  t.origin_ = origin;
  for (const auto& kv : cats) {
    const auto name = kv.first.as<std::string>();
    t.entries_.emplace(name, parse_entry(name, kv.second, origin));
  }
  return t;
}

CategoryTable CategoryTable::load(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InvalidArgument("cannot read category table " + path.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path.string());
}

const CategoryTable& CategoryTable::builtin() {
  static const CategoryTable table =
      parse(kBuiltinCategoriesYaml, "core/world/data/categories.yaml");
  return table;
}

const Category* CategoryTable::find(std::string_view name) const {
  auto it = entries_.find(name);
  return it == entries_.end() ? nullptr : &it->second;
}

const Category& CategoryTable::at(std::string_view name) const {
  if (const Category* c = find(name)) return *c;
  throw InvalidArgument("category '" + std::string(name) + "' is not in the category table (" +
                        origin_ + "); add it with its size and mass");
}

std::vector<std::string> CategoryTable::names() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : entries_) out.push_back(k);
  return out;
}

}  // namespace lithe::world
