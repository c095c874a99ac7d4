// lithe SDK: activities.
//
// An activity is what the robot must do: the objects of the scene with their categories, the
// initial literals that hold at the start, and a goal formula in BDDL's logic (and, or, not,
// imply, forall, exists, forn, forpairs, fornpairs). From the goal, lithe derives the ground
// goal options (the DNF alternatives the reward counts) and three texts: the goal, the
// initial state and the whole description that similarity studies embed.
//
// Writing an activity plugin: derive from lithe::Activity, build an ActivityData in the
// constructor and register with LITHE_ACTIVITY_PLUGIN (plugin.h). Leave `options` and the
// texts empty and the host fills them with lithe's upstream-exact bddl semantics before any
// simulator sees the activity. Categories missing from lithe's table (docs/world.md) go into
// `introduced_categories` with their size, mass and roles. plugins/activity/breakfast is a
// worked example.
#ifndef LITHE_SDK_ACTIVITY_H_
#define LITHE_SDK_ACTIVITY_H_

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "lithe/sdk/params.h"
#include "lithe/sdk/types.h"

namespace lithe {

struct ObjectInfo {
  std::string name;          // BDDL instance, e.g. "cabinet.n.01_1"
  std::string category;      // WordNet synset, e.g. "cabinet.n.01"
  std::string display_name;  // readable, e.g. "cabinet_1"; the host fills it when empty
  int32_t room = -1;         // index into ActivityData::rooms if anchored by inroom, else -1
  Abilities abilities = 0;   // taxonomy abilities; the host fills them when zero

  // Furniture (and floors) are anchored to a room by inroom; everything else can move.
  bool fixed() const { return room >= 0; }
};

// Where a heat or cold source acts on objects.
enum class SourceZone : int32_t {
  None = LITHE_SOURCE_NONE,
  Inside = LITHE_SOURCE_INSIDE,  // a closed cavity (oven, fridge)
  OnTop = LITHE_SOURCE_ONTOP,    // a hob or grill
};

// An object category with the fields of lithe's category table (docs/world.md): what the
// household world needs to know about things of this kind. An activity lists the categories it
// introduces (ActivityData::introduced_categories); they are merged over the built-in table.
struct CategoryInfo {
  std::string name;                       // WordNet-style synset, e.g. "watering_can.n.01"
  std::array<double, 3> size{{0, 0, 0}};  // upright bounding box x, y, z in metres
  double mass = 0;                        // kg
  bool surface = false;                   // things can rest on top of it
  bool container = false;                 // a cavity with an opening
  bool under_space = false;               // stands on legs: things can be put beneath it
  bool floor = false;                     // a room floor
  bool agent = false;                     // the robot
  SourceZone source = SourceZone::None;   // heat/cold sources: where they act
  std::string shape;  // the Simbody backend's body: box, cylinder, sphere, open_box, ...

  double volume() const { return size[0] * size[1] * size[2]; }
  double longest_side() const;
  // What is wrong with the entry ("" if nothing): sizes >= 0, and a positive size and mass
  // for everything but floors and the agent.
  std::string problem() const;
};

// A ground literal predicate(a[, b]) under `negations` nots. For InRoom, b indexes rooms.
struct Literal {
  Predicate predicate = Predicate::Inside;
  int32_t a = 0;
  int32_t b = -1;
  int32_t negations = 0;

  bool operator==(const Literal& o) const {
    return predicate == o.predicate && a == o.a && b == o.b && negations == o.negations;
  }
  bool operator!=(const Literal& o) const { return !(*this == o); }
  bool operator<(const Literal& o) const;
  // The same atom without its nots.
  Literal atom() const { return {predicate, a, b, 0}; }
};

enum class Op : int32_t {
  Atom = LITHE_OP_ATOM,
  And = LITHE_OP_AND,
  Or = LITHE_OP_OR,
  Not = LITHE_OP_NOT,
  Imply = LITHE_OP_IMPLY,
  ForAll = LITHE_OP_FORALL,
  Exists = LITHE_OP_EXISTS,
  ForN = LITHE_OP_FORN,
  ForPairs = LITHE_OP_FORPAIRS,
  ForNPairs = LITHE_OP_FORNPAIRS,
};
std::string_view op_name(Op op);  // BDDL token: "and", "forall", "fornpairs", ...

// A term in an atom: an object (index >= 0) or a bound variable (stored as -(id + 1)).
inline int32_t variable_term(int32_t id) { return -(id + 1); }
inline bool is_variable_term(int32_t term) { return term < 0; }
inline int32_t term_variable(int32_t term) { return -term - 1; }

struct Formula {
  Op op = Op::And;
  // Atom
  Predicate predicate = Predicate::Inside;
  int32_t arity = 0;
  std::array<int32_t, 2> args{{0, 0}};
  // Quantifiers: var[i] ranges over the objects declared with exactly category[i].
  std::array<int32_t, 2> vars{{-1, -1}};
  std::array<std::string, 2> categories;
  int32_t count = 0;              // ForN / ForNPairs
  uint32_t line = 0, column = 0;  // where it was written, 0 if unknown
  std::vector<Formula> children;

  static Formula atom(Predicate p, int32_t a, int32_t b = -1);
  static Formula make(Op op, std::vector<Formula> children);
  static Formula negate(Formula f);
  static Formula quantifier(Op op, int32_t var, std::string category, Formula body,
                            int32_t count = 0);
  static Formula pair_quantifier(Op op, int32_t var0, std::string category0, int32_t var1,
                                 std::string category1, Formula body, int32_t count = 0);
  bool operator==(const Formula& o) const;
  bool operator!=(const Formula& o) const { return !(*this == o); }
};

struct ActivityData {
  std::string name;           // e.g. "storing_food"
  std::string problem_name;   // e.g. "storing_food_0"
  std::string source;         // file it came from, or "plugin:<short_name>"
  std::string version = "1";  // bump when objects, init or goal change (results record it)
  std::vector<ObjectInfo> objects;
  std::vector<std::string> rooms;      // room types used by inroom, e.g. "kitchen"
  std::vector<Literal> init;           // every :init literal, inroom included, in file order
  Formula goal;                        // the whole goal; a top-level And lists the conjuncts
  std::vector<std::string> variables;  // bound variable names by id, e.g. "?cabinet.n.01"
  // Ground goal options (DNF alternatives, upstream order); filled by the host when empty.
  std::vector<std::vector<Literal>> options;
  std::string goal_text, init_text, description_text;  // filled by the host when empty
  // Categories this activity introduces (or overrides), merged over the built-in table.
  std::vector<CategoryInfo> introduced_categories;

  int32_t find_object(std::string_view instance_name) const;  // -1 if absent
  // Objects declared with exactly this category, in declaration order.
  std::vector<int32_t> objects_of(std::string_view category) const;
  // Declared categories in first-appearance order.
  std::vector<std::string> categories() const;
  // The goal's top-level conjuncts (the root's children if it is an And, else the root).
  std::vector<const Formula*> conjuncts() const;
  // Index of the agent object (category agent.n.01), -1 if none.
  int32_t agent() const;
};

// The C++ interface an activity plugin implements.
class Activity {
 public:
  virtual ~Activity() = default;
  // The activity; the reference stays valid while the instance lives.
  virtual const ActivityData& data() const = 0;
};

}  // namespace lithe

#endif  // LITHE_SDK_ACTIVITY_H_
