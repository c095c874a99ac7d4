// The category table of the household world: size, mass and roles of every object category
// (core/world/data/categories.yaml, compiled into the library), with what a simulator's
// `categories` file and the activity itself add over it. The world model reads the roles
// (surface, container, floor, ...); the Simbody backend reads the shapes.
#ifndef LITHE_WORLD_CATEGORIES_H_
#define LITHE_WORLD_CATEGORIES_H_

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "lithe/sdk/activity.h"

namespace lithe::world {

// The SDK's category record: activities declare new categories with the same fields.
using Category = lithe::CategoryInfo;
using lithe::SourceZone;

class CategoryTable {
 public:
  // Parses YAML text (`categories: {name: {size: [x, y, z], mass: m, ...}}`); errors name
  // `origin`, the category and the key.
  static CategoryTable parse(std::string_view yaml_text, const std::string& origin);
  static CategoryTable load(const std::filesystem::path& path);
  // The table shipped with lithe (core/world/data/categories.yaml, installed as
  // share/lithe/categories.yaml).
  static const CategoryTable& builtin();
  // The table a simulator uses for `activity`: the built-in one, then the entries of
  // `file` (a simulator's `categories` parameter; "" = none), then the categories the
  // activity introduces, each added over what came before. Entries replaced on the way are
  // listed in overrides(). Throws InvalidArgument for an unreadable file or a bad entry.
  static CategoryTable for_activity(const ActivityData& activity, const std::string& file);

  // This table with `entries` added over it, `origin` naming where they come from.
  void add(const std::vector<Category>& entries, const std::string& origin);

  // The entry, or InvalidArgument saying the category is missing and the fields it needs.
  const Category& at(std::string_view name) const;
  const Category* find(std::string_view name) const;
  std::vector<std::string> names() const;
  std::vector<Category> entries() const;  // by name
  size_t size() const { return entries_.size(); }
  const std::string& origin() const { return origin_; }
  // One line per replaced entry: "category 'x' of <origin> overrides the one of <origin>".
  const std::vector<std::string>& overrides() const { return overrides_; }

 private:
  std::map<std::string, Category, std::less<>> entries_;
  std::map<std::string, std::string, std::less<>> entry_origin_;
  std::string origin_;  // every source, "a + b + c"
  std::vector<std::string> overrides_;
};

// The activity's object categories missing from `table`, one message each naming the
// objects and the fields the entry needs (empty: every category is known).
std::vector<std::string> missing_categories(const ActivityData& activity,
                                            const CategoryTable& table);
// The same in one line, every missing category named with its objects (empty: none is
// missing): the text of unhostable_reason, and so of every command refusing the activity.
std::string missing_categories_reason(const ActivityData& activity, const CategoryTable& table);

}  // namespace lithe::world

#endif  // LITHE_WORLD_CATEGORIES_H_
