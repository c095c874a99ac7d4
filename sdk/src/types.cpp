#include "lithe/sdk/types.h"

#include <array>

namespace lithe {
namespace {

constexpr std::array<std::string_view, 4> kKindNames = {"simulator", "activity", "encoder",
                                                        "learner"};

// Indexed by lithe_predicate.
constexpr std::array<std::string_view, kNumPredicates> kPredicateNames = {"inside",
                                                                          "nextto",
                                                                          "ontop",
                                                                          "under",
                                                                          "onfloor",
                                                                          "touching",
                                                                          "inroom",
                                                                          "open",
                                                                          "toggled_on",
                                                                          "dusty",
                                                                          "stained",
                                                                          "soaked",
                                                                          "cooked",
                                                                          "frozen",
                                                                          "sliced",
                                                                          "burnt",
                                                                          "broken",
                                                                          "perished",
                                                                          "screwed",
                                                                          "timeset",
                                                                          "in_reach_of_robot",
                                                                          "in_same_room_as_robot",
                                                                          "in_fov_of_robot",
                                                                          "in_hand_of_robot"};

// Indexed by bit position of lithe_ability; spelled as in the BEHAVIOR taxonomy.
constexpr std::array<std::string_view, kNumAbilities> kAbilityNames = {
    "breakable",  "burnable",  "cleaningTool", "coldSource", "cookable",   "dustyable", "freezable",
    "heatSource", "liquid",    "openable",     "perishable", "screwable",  "sliceable", "slicer",
    "soakable",   "stainable", "timeSetable",  "toggleable", "waterSource"};

constexpr std::array<std::string_view, kNumPrimitives> kPrimitiveNames = {
    "GRASP", "TOGGLE_ON", "TOGGLE_OFF", "OPEN", "CLOSE", "PLACE_INSIDE", "PLACE_ON_TOP"};

}  // namespace

std::string_view kind_name(Kind kind) {
  auto i = static_cast<uint32_t>(kind);
  return (i >= 1 && i <= kKindNames.size()) ? kKindNames[i - 1] : std::string_view("unknown");
}

std::optional<Kind> kind_from_name(std::string_view name) {
  for (size_t i = 0; i < kKindNames.size(); ++i)
    if (kKindNames[i] == name) return static_cast<Kind>(i + 1);
  return std::nullopt;
}

std::string_view predicate_name(Predicate p) {
  auto i = static_cast<size_t>(p);
  return i < kPredicateNames.size() ? kPredicateNames[i] : std::string_view("unknown");
}

std::optional<Predicate> predicate_from_name(std::string_view name) {
  for (size_t i = 0; i < kPredicateNames.size(); ++i) {
    auto p = static_cast<Predicate>(i);
    if (!is_robot_relation(p) && kPredicateNames[i] == name) return p;
  }
  return std::nullopt;
}

int predicate_arity(Predicate p) {
  switch (p) {
    case Predicate::Inside:
    case Predicate::NextTo:
    case Predicate::OnTop:
    case Predicate::Under:
    case Predicate::OnFloor:
    case Predicate::Touching:
    case Predicate::InRoom:
      return 2;
    default:
      return 1;
  }
}

bool is_kinematic(Predicate p) {
  switch (p) {
    case Predicate::Inside:
    case Predicate::NextTo:
    case Predicate::OnTop:
    case Predicate::Under:
    case Predicate::OnFloor:
    case Predicate::Touching:
      return true;
    default:
      return false;
  }
}

bool is_robot_relation(Predicate p) {
  return p == Predicate::InReachOfRobot || p == Predicate::InSameRoomAsRobot ||
         p == Predicate::InFovOfRobot || p == Predicate::InHandOfRobot;
}

std::string_view ability_name(int bit) {
  return (bit >= 0 && bit < kNumAbilities) ? kAbilityNames[bit] : std::string_view("unknown");
}

std::optional<int> ability_from_name(std::string_view name) {
  for (int i = 0; i < kNumAbilities; ++i)
    if (kAbilityNames[i] == name) return i;
  return std::nullopt;
}

std::string abilities_to_string(Abilities set) {
  std::string out;
  for (int i = 0; i < kNumAbilities; ++i) {
    if ((set >> i) & 1u) {
      if (!out.empty()) out += ", ";
      out += kAbilityNames[i];
    }
  }
  return out;
}

std::string_view primitive_name(Primitive p) {
  auto i = static_cast<size_t>(p);
  return i < kPrimitiveNames.size() ? kPrimitiveNames[i] : std::string_view("UNKNOWN");
}

std::optional<Primitive> primitive_from_name(std::string_view name) {
  for (size_t i = 0; i < kPrimitiveNames.size(); ++i)
    if (kPrimitiveNames[i] == name) return static_cast<Primitive>(i);
  return std::nullopt;
}

}  // namespace lithe
