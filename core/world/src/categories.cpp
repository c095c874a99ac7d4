#include "lithe/world/categories.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <set>

#include "lithe/host/yaml_params.h"
#include "lithe/sdk/error.h"

namespace lithe::world {

extern const char* const kBuiltinCategoriesYaml;  // generated from data/categories.yaml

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
  if (const std::string problem = c.problem(); !problem.empty()) throw fail(problem);
  return c;
}

}  // namespace

namespace {

CategoryTable table_of(const YAML::Node& root, const std::string& origin) {
  const YAML::Node cats = root["categories"];
  if (!cats || !cats.IsMap()) throw InvalidArgument(origin + ": no 'categories' mapping");
  std::vector<Category> entries;
  for (const auto& kv : cats) {
    const auto name = kv.first.as<std::string>();
    entries.push_back(parse_entry(name, kv.second, origin));
  }
  CategoryTable t;
  t.add(entries, origin);
  return t;
}

}  // namespace

// Through lithe's one YAML reader (size, alias and document limits, duplicate keys), its
// SpecError ("file:line:col: ...") passed on as this table's InvalidArgument.
CategoryTable CategoryTable::parse(std::string_view text, const std::string& origin) {
  try {
    return table_of(host::load_yaml_string(std::string(text), origin).root, origin);
  } catch (const host::SpecError& e) {
    throw InvalidArgument(e.what());
  }
}

void CategoryTable::add(const std::vector<Category>& entries, const std::string& origin) {
  for (const Category& c : entries) {
    if (const std::string problem = c.problem(); !problem.empty())
      throw InvalidArgument(origin + ": category '" + c.name + "': " + problem);
    if (auto it = entry_origin_.find(c.name); it != entry_origin_.end()) {
      // Within one source a repeated name is a mistake; across sources it is an override.
      if (it->second == origin)
        throw InvalidArgument(origin + ": category '" + c.name + "' is listed twice");
      overrides_.push_back("category '" + c.name + "' of " + origin + " overrides the one of " +
                           it->second);
    }
    entries_.insert_or_assign(c.name, c);
    entry_origin_.insert_or_assign(c.name, origin);
  }
  origin_ += (origin_.empty() ? "" : " + ") + origin;
}

CategoryTable CategoryTable::for_activity(const ActivityData& activity, const std::string& file) {
  CategoryTable t = builtin();
  if (!file.empty()) {
    t.add(load(file).entries(), file);
  }
  if (!activity.introduced_categories.empty())
    t.add(activity.introduced_categories, "activity '" + activity.name + "'");
  return t;
}

CategoryTable CategoryTable::load(const std::filesystem::path& path) {
  try {
    return table_of(host::load_yaml_file(path.string()).root, path.string());
  } catch (const host::SpecError& e) {
    throw InvalidArgument(std::string("category table ") + e.what());
  }
}

const CategoryTable& CategoryTable::builtin() {
  static const CategoryTable table =
      parse(kBuiltinCategoriesYaml, "lithe's built-in table (share/lithe/categories.yaml)");
  return table;
}

const Category* CategoryTable::find(std::string_view name) const {
  auto it = entries_.find(name);
  return it == entries_.end() ? nullptr : &it->second;
}

namespace {

// How to add a category the table lacks: the end of every message about one.
const char* const kHowToDeclare =
    "in the activity (ActivityData::introduced_categories) or in a simulator's `categories` file "
    "with size: [x, y, z] (m), mass (kg) and the roles that apply (surface, container, "
    "under_space, floor, source: inside|ontop, shape); docs/world.md";

// `named` is the category as the message names it: quoted, perhaps with its objects.
std::string missing_message(const std::string& named, const std::string& origin) {
  return "category " + named + " is not in the category table (" + origin + "); declare it " +
         kHowToDeclare;
}

// "'<category>' (objects <name>, <name>)"
std::string with_objects(const ActivityData& activity, const std::string& category) {
  std::string objects;
  for (int32_t i : activity.objects_of(category))
    objects +=
        (objects.empty() ? " (objects " : ", ") + activity.objects[static_cast<size_t>(i)].name;
  return "'" + category + "'" + objects + ")";
}

}  // namespace

const Category& CategoryTable::at(std::string_view name) const {
  if (const Category* c = find(name)) return *c;
  throw InvalidArgument(missing_message("'" + std::string(name) + "'", origin_));
}

std::vector<std::string> CategoryTable::names() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : entries_) out.push_back(k);
  return out;
}

std::vector<Category> CategoryTable::entries() const {
  std::vector<Category> out;
  for (const auto& [k, v] : entries_) out.push_back(v);
  return out;
}

std::vector<std::string> missing_categories(const ActivityData& activity,
                                            const CategoryTable& table) {
  std::vector<std::string> out;
  for (const std::string& category : activity.categories())
    if (!table.find(category))
      out.push_back(missing_message(with_objects(activity, category), table.origin()));
  return out;
}

std::string missing_categories_reason(const ActivityData& activity, const CategoryTable& table) {
  std::set<std::string> missing;  // sorted: the same text whatever the objects' order
  for (const std::string& category : activity.categories())
    if (!table.find(category)) missing.insert(category);
  if (missing.empty()) return "";
  std::string named;
  for (const auto& category : missing)
    named += (named.empty() ? "" : ", ") + with_objects(activity, category);
  const bool one = missing.size() == 1;
  return std::string(one ? "category" : "categories") + " not in the category table (" +
         table.origin() + "): " + named + (one ? "; declare it " : "; declare each ") +
         kHowToDeclare;
}

}  // namespace lithe::world
