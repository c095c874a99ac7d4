// The category table of the household world: size, mass and roles of every object category
// (core/world/data/categories.yaml, compiled into the library). The world model reads the
// roles (surface, container, floor, ...); the Simbody backend extends entries with shapes.
#ifndef LITHE_WORLD_CATEGORIES_H_
#define LITHE_WORLD_CATEGORIES_H_

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace lithe::world {

// Where a heat or cold source acts on objects.
enum class SourceZone { None, Inside, OnTop };

struct Category {
  std::string name;                       // WordNet synset, e.g. "cabinet.n.01"
  std::array<double, 3> size{{0, 0, 0}};  // upright bounding box x, y, z in metres
  double mass = 0;                        // kg
  bool surface = false;                   // things can rest on top of it
  bool container = false;                 // a cavity with an opening
  bool under_space = false;               // stands on legs: things can be put beneath it
  bool floor = false;                     // a room floor
  bool agent = false;                     // the robot
  SourceZone source = SourceZone::None;   // heat/cold sources: where they act
  std::string shape;  // the Simbody backend's body (plugins/simulator/simbody/shapes.h)

  double volume() const { return size[0] * size[1] * size[2]; }
  double longest_side() const;
};

class CategoryTable {
 public:
  // Parses YAML text (`categories: {name: {size: [x, y, z], mass: m, ...}}`); errors name
  // `origin`, the category and the key.
  static CategoryTable parse(std::string_view yaml_text, const std::string& origin);
  static CategoryTable load(const std::filesystem::path& path);
  // The table shipped in the repository (core/world/data/categories.yaml).
  static const CategoryTable& builtin();

  // The entry, or InvalidArgument "category 'x' is not in the category table (<origin>)".
  const Category& at(std::string_view name) const;
  const Category* find(std::string_view name) const;
  std::vector<std::string> names() const;
  size_t size() const { return entries_.size(); }
  const std::string& origin() const { return origin_; }

 private:
  std::map<std::string, Category, std::less<>> entries_;
  std::string origin_;
};

}  // namespace lithe::world

#endif  // LITHE_WORLD_CATEGORIES_H_
