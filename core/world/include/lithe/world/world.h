// The household world of one activity: its objects with category, abilities, room and roles,
// and the configuration every backend shares. Immutable once built; episodes (episode.h) run
// on it. Object indices are the activity's (the agent included); action objects are the
// activity's objects without the agent, in activity order.
//
// Objects are sets of bits (Bits, one per object), so preconditions and processes are a few
// mask operations; an activity may have at most kMaxObjects objects.
#ifndef LITHE_WORLD_WORLD_H_
#define LITHE_WORLD_WORLD_H_

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "lithe/activity/goal.h"
#include "lithe/sdk/activity.h"
#include "lithe/sdk/error.h"
#include "lithe/sdk/param_table.h"
#include "lithe/sdk/params.h"
#include "lithe/world/categories.h"

namespace lithe::world {

constexpr int kMaxObjects = 64;
using Bits = uint64_t;
inline Bits bit(int i) { return Bits{1} << i; }
inline bool test(Bits b, int i) { return (b >> i) & 1u; }

// Which grounded subgoals the reward counts (the paper: "the grounded subgoals").
enum class RewardOption { First, Best };

struct Config {
  double reward_scale = 200.0;  // the paper's c
  int max_steps = 64;           // truncation
  RewardOption reward_option = RewardOption::First;
  double grasp_max_mass = 10.0;  // kg; heavier objects cannot be grasped
  double grasp_max_size = 2.0;   // m; longest side of a graspable object
  std::string categories;        // category table YAML file added over the built-in one; "" = none
  // A failed or non-executable action's feedback sentence appended to the next state text
  // (off: the paper's observation).
  bool feedback_in_state = false;
  // How forpairs / fornpairs are read for success (upstream's cover test: the paper's).
  activity::PairsSemantics pairs = activity::PairsSemantics::Cover;

  // The parameters every household simulator shares, declared once: table().specs() in a
  // simulator's info(), table().read(params) its config.
  static const ParamTable<Config>& table();
};

struct ObjectModel {
  std::string name;     // BDDL instance, "cabinet.n.01_1"
  std::string display;  // text name, "cabinet_1"
  const Category* category = nullptr;
  Abilities abilities = 0;
  int room = -1;    // inroom room of fixed objects (floors included), else -1
  int action = -1;  // action-object index, -1 for the agent
  bool fixed = false;
  bool graspable = false;
};

// Why the world cannot host `activity` at all: more than kMaxObjects objects, or categories
// missing from the table (every one named). Empty when it can.
std::string unhostable_reason(const ActivityData& activity, const CategoryTable& categories);

// What World's constructor throws for an activity unhostable_reason refuses.
class Unhostable : public InvalidArgument {
 public:
  Unhostable(const std::string& activity, const std::string& why)
      : InvalidArgument("activity '" + activity + "': " + why), reason(why) {}
  std::string reason;  // unhostable_reason's text
};

// How reports begin the reason of an activity whose goal no primitive sequence reaches.
inline const std::string kUnsolvable = "unsolvable in the world model: ";

// Whether the world supports `activity`, for listings and reports: empty when it does, else
// "unsupported: " and unhostable_reason, or kUnsolvable and World::unsolvable_reason. Never
// throws for an activity the world cannot host.
std::string support_problem(const ActivityData& activity, const CategoryTable& categories,
                            const Config& config);

class World {
 public:
  // Throws Unhostable (unhostable_reason) or InvalidArgument for an object without display name
  // (the host completes activities before simulators see them).
  World(const ActivityData& activity, const CategoryTable& categories, const Config& config);

  const ActivityData& activity() const { return activity_; }
  const Config& config() const { return config_; }
  int n() const { return static_cast<int>(objects_.size()); }
  const ObjectModel& object(int i) const { return objects_[static_cast<size_t>(i)]; }
  int agent() const { return agent_; }
  int n_actions_objects() const { return static_cast<int>(action_objects_.size()); }
  const std::vector<int>& action_objects() const { return action_objects_; }  // -> object
  const std::array<int32_t, kMaxObjects>& action_index() const { return action_index_; }
  int n_rooms() const { return static_cast<int>(activity_.rooms.size()); }
  // The first floor object of a room, -1 if the activity has none there.
  int floor_of(int room) const {
    return room >= 0 && room < n_rooms() ? room_floor_[static_cast<size_t>(room)] : -1;
  }

  // Object sets.
  Bits all = 0, fixed = 0, movable = 0, graspable = 0, floors = 0, surfaces = 0, containers = 0,
       under_spaces = 0, openable = 0, toggleable = 0, heat_sources = 0, cold_sources = 0,
       water_sources = 0, cleaning_tools = 0, soakable = 0, slicers = 0, sliceable = 0,
       cookable = 0, freezable = 0, dustyable = 0, stainable = 0;
  Bits source_inside = 0;  // heat/cold sources acting on what is inside (else on top)
  // Flat movable things (cloths, paper, tiles): what rests on one that lies on a floor is on
  // the floor too.
  Bits thin = 0;
  static constexpr double kThinHeight = 0.03;  // m
  // Per held object h: targets PLACE_INSIDE can put it into (containers it fits, open or not)
  // and under (under_space furniture it fits beneath), and PLACE_ON_TOP targets (surfaces,
  // floors, and objects a tool acts on by contact).
  std::array<Bits, kMaxObjects> fits_inside{}, fits_under{}, on_top_targets{};

  // Goal literals no sequence of primitives can reach in this world, one line each
  // ("stained microwave_1 cannot be removed: no soakable cleaning tool"); see docs/world.md.
  // An activity whose every goal option has such a literal is unsupported.
  // Includes crowded_rows and rowless_neighbours.
  std::vector<std::string> unreachable_literals(const std::vector<Literal>& option) const;
  // Objects the option both puts in a row (ontop, under) and wants next to more than the two
  // neighbours a row gives ("(ontop plate_1 table_1): plate_1 then stands in a row, ...").
  std::vector<std::string> crowded_rows(const std::vector<Literal>& option) const;
  // Pairs the option wants next to each other inside containers, where there are no rows, with
  // neither inside the other and no surface in the containers to hold both.
  std::vector<std::string> rowless_neighbours(const std::vector<Literal>& option) const;
  // Empty when some goal option has no unreachable literal; otherwise option 0's.
  std::string unsolvable_reason() const;

  std::string literal_text(const Literal& l) const;  // "(not (dusty cabinet_1))"

 private:
  ActivityData activity_;
  Config config_;
  std::vector<ObjectModel> objects_;
  std::vector<int> action_objects_;
  std::array<int32_t, kMaxObjects> action_index_{};  // object -> action object, -1 for the agent
  std::vector<int> room_floor_;
  int agent_ = -1;
};

// A World with its category table: the built-in one, config.categories added over it, and the
// activity's introduced categories over both (CategoryTable::for_activity).
// The world points into the table, so the pair is neither copied nor moved.
class ConfiguredWorld {
 public:
  ConfiguredWorld(const ActivityData& activity, const Config& config);
  ConfiguredWorld(const ConfiguredWorld&) = delete;
  ConfiguredWorld& operator=(const ConfiguredWorld&) = delete;
  const World& world() const { return world_; }

 private:
  CategoryTable table_;  // built-in + config.categories + the activity's categories
  World world_;
};

}  // namespace lithe::world

#endif  // LITHE_WORLD_WORLD_H_
