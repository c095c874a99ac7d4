// lithe SDK value types shared by every plugin kind: predicates, abilities, primitives,
// actions, observations and step results. Layouts of Action, Fact and Literal match their C
// counterparts in abi.h so the bridge can pass arrays of them without copying.
//
// This header (like every SDK header) compiles as C++17 (sdk/CMakeLists.txt says why).
#ifndef LITHE_SDK_TYPES_H_
#define LITHE_SDK_TYPES_H_

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lithe/sdk/abi.h"

namespace lithe {

enum class Kind : uint32_t {
  Simulator = LITHE_KIND_SIMULATOR,
  Activity = LITHE_KIND_ACTIVITY,
  Encoder = LITHE_KIND_ENCODER,
  Learner = LITHE_KIND_LEARNER,
};
std::string_view kind_name(Kind kind);  // "simulator", "activity", "encoder", "learner"
std::optional<Kind> kind_from_name(std::string_view name);
constexpr Kind kAllKinds[] = {Kind::Simulator, Kind::Activity, Kind::Encoder, Kind::Learner};

// Predicates. BDDL tokens are the names ("ontop", "toggled_on"); robot relations are state
// facts only ("in_reach_of_robot"), never written in BDDL.
enum class Predicate : int32_t {
  Inside = LITHE_PRED_INSIDE,
  NextTo = LITHE_PRED_NEXTTO,
  OnTop = LITHE_PRED_ONTOP,
  Under = LITHE_PRED_UNDER,
  OnFloor = LITHE_PRED_ONFLOOR,
  Touching = LITHE_PRED_TOUCHING,
  InRoom = LITHE_PRED_INROOM,
  Open = LITHE_PRED_OPEN,
  ToggledOn = LITHE_PRED_TOGGLED_ON,
  Dusty = LITHE_PRED_DUSTY,
  Stained = LITHE_PRED_STAINED,
  Soaked = LITHE_PRED_SOAKED,
  Cooked = LITHE_PRED_COOKED,
  Frozen = LITHE_PRED_FROZEN,
  Sliced = LITHE_PRED_SLICED,
  Burnt = LITHE_PRED_BURNT,
  Broken = LITHE_PRED_BROKEN,
  Perished = LITHE_PRED_PERISHED,
  Screwed = LITHE_PRED_SCREWED,
  TimeSet = LITHE_PRED_TIMESET,
  InReachOfRobot = LITHE_PRED_IN_REACH_OF_ROBOT,
  InSameRoomAsRobot = LITHE_PRED_IN_SAME_ROOM_AS_ROBOT,
  InFovOfRobot = LITHE_PRED_IN_FOV_OF_ROBOT,
  InHandOfRobot = LITHE_PRED_IN_HAND_OF_ROBOT,
};
constexpr int kNumPredicates = LITHE_PRED_COUNT;
std::string_view predicate_name(Predicate p);
std::optional<Predicate> predicate_from_name(std::string_view name);  // BDDL tokens only
// Number of object arguments in BDDL (inroom counts its room argument).
int predicate_arity(Predicate p);
// ontop, inside, nextto, under, onfloor, touching: relations decided by where things are.
bool is_kinematic(Predicate p);
// Predicates that only describe the robot's relation to an object.
bool is_robot_relation(Predicate p);

// Abilities from the BEHAVIOR taxonomy ("openable", "cleaningTool", ...), as bit masks.
using Abilities = uint64_t;
constexpr int kNumAbilities = LITHE_ABILITY_COUNT;
std::string_view ability_name(int bit);  // taxonomy spelling, e.g. "heatSource"
std::optional<int> ability_from_name(std::string_view name);
inline bool has_ability(Abilities set, lithe_ability a) { return (set & a) != 0; }
std::string abilities_to_string(Abilities set);  // "openable, toggleable"

// The paper's seven action primitives.
enum class Primitive : int32_t {
  Grasp = LITHE_PRIM_GRASP,
  ToggleOn = LITHE_PRIM_TOGGLE_ON,
  ToggleOff = LITHE_PRIM_TOGGLE_OFF,
  Open = LITHE_PRIM_OPEN,
  Close = LITHE_PRIM_CLOSE,
  PlaceInside = LITHE_PRIM_PLACE_INSIDE,
  PlaceOnTop = LITHE_PRIM_PLACE_ON_TOP,
};
constexpr int kNumPrimitives = LITHE_PRIM_COUNT;
std::string_view primitive_name(Primitive p);  // "GRASP", "TOGGLE_ON", ...
std::optional<Primitive> primitive_from_name(std::string_view name);

// Observation parts a caller asks for (bits, see LITHE_OBS_* in abi.h).
constexpr uint32_t kObsText = LITHE_OBS_TEXT;
constexpr uint32_t kObsFacts = LITHE_OBS_FACTS;
constexpr uint32_t kObsMask = LITHE_OBS_MASK;
constexpr uint32_t kObsAll = LITHE_OBS_ALL;

struct Action {
  int32_t primitive = 0;
  int32_t object = 0;
  bool operator==(const Action& o) const { return primitive == o.primitive && object == o.object; }
  bool operator!=(const Action& o) const { return !(*this == o); }
};

// A true relation predicate(a[, b]) over action-object indices; b = -1 for unary ones.
struct Fact {
  Predicate predicate = Predicate::Inside;
  int32_t a = 0;
  int32_t b = -1;
  bool operator==(const Fact& o) const { return predicate == o.predicate && a == o.a && b == o.b; }
  bool operator!=(const Fact& o) const { return !(*this == o); }
};

struct Metric {
  std::string key;
  double value = 0.0;
};

struct Observation {
  std::string state_text;  // Fig. 1 style; empty unless kObsText was asked for
  std::string goal_text;   // Fig. 2 style; empty unless kObsText was asked for
  std::vector<Fact> facts;
};

struct Info {
  std::vector<uint8_t> action_mask;  // 1 = executable; index primitive * n_objects + object
  bool action_executable = true;
  bool action_succeeded = true;
  std::string feedback;
  int32_t subgoals_satisfied = 0;
  int32_t subgoals_total = 0;
  bool success = false;
  int32_t episode_step = 0;
  std::vector<Metric> metrics;
};

struct StepResult {
  Observation observation;
  double reward = 0.0;
  bool terminated = false;
  bool truncated = false;
  Info info;
};

enum class AutoReset : uint32_t { Disabled = LITHE_AUTORESET_DISABLED };

struct Spaces {
  int32_t n_primitives = kNumPrimitives;
  int32_t n_objects = 0;
  std::vector<std::string> primitive_names;
  std::vector<std::string> object_names;
  std::vector<int32_t> activity_object;  // action object -> activity object index
  int32_t max_episode_steps = 0;
  AutoReset autoreset = AutoReset::Disabled;

  int32_t n_actions() const { return n_primitives * n_objects; }
  int32_t flat(Action a) const { return a.primitive * n_objects + a.object; }
  Action unflat(int32_t index) const { return {index / n_objects, index % n_objects}; }
};

}  // namespace lithe

#endif  // LITHE_SDK_TYPES_H_
