// Hand-made activities for the world tests, shaped like BEHAVIOR-100 definitions.
#ifndef LITHE_WORLD_TEST_FIXTURES_H_
#define LITHE_WORLD_TEST_FIXTURES_H_

#include <string>
#include <vector>

#include "lithe/sdk/activity.h"

namespace lithe::world::fixtures {

// Builds an ActivityData object by object; abilities and display names as the host sets them.
class Builder {
 public:
  explicit Builder(std::string name) { a_.name = std::move(name); }
  int object(const std::string& category, int k, Abilities abilities = 0,
             const std::string& room = "") {
    ObjectInfo o;
    o.name = category + "_" + std::to_string(k);
    o.category = category;
    o.display_name = category.substr(0, category.find('.')) + "_" + std::to_string(k);
    o.abilities = abilities;
    if (!room.empty()) {
      o.room = room_index(room);
      a_.init.push_back(
          Literal{Predicate::InRoom, static_cast<int32_t>(a_.objects.size()), o.room, 0});
    }
    a_.objects.push_back(o);
    return static_cast<int>(a_.objects.size()) - 1;
  }
  void init(Predicate p, int a, int b = -1, int negations = 0) {
    a_.init.push_back(Literal{p, a, b, negations});
  }
  // A goal that is the conjunction of the literals; one option.
  ActivityData goal(const std::vector<Literal>& literals) {
    std::vector<Formula> parts;
    for (const Literal& l : literals) {
      Formula f = Formula::atom(l.predicate, l.a, l.b);
      for (int i = 0; i < l.negations; ++i) f = Formula::negate(f);
      parts.push_back(f);
    }
    a_.goal = Formula::make(Op::And, parts);
    a_.options = {literals};
    a_.goal_text = "the goal";
    a_.init_text = "the start";
    a_.description_text = "the activity";
    return a_;
  }

 private:
  int room_index(const std::string& room) {
    for (size_t i = 0; i < a_.rooms.size(); ++i)
      if (a_.rooms[i] == room) return static_cast<int>(i);
    a_.rooms.push_back(room);
    return static_cast<int>(a_.rooms.size()) - 1;
  }
  ActivityData a_;
};

inline Literal lit(Predicate p, int a, int b = -1, int negations = 0) {
  return Literal{p, a, b, negations};
}

// cleaning_microwave_oven: a dusty, stained microwave, a rag on the countertop, a sink.
inline ActivityData microwave() {
  Builder b("cleaning_microwave_oven");
  const int mw =
      b.object("microwave.n.02", 1,
               LITHE_ABILITY_DUSTYABLE | LITHE_ABILITY_STAINABLE | LITHE_ABILITY_OPENABLE |
                   LITHE_ABILITY_TOGGLEABLE | LITHE_ABILITY_HEAT_SOURCE,
               "kitchen");
  const int rag =
      b.object("rag.n.01", 1,
               LITHE_ABILITY_CLEANING_TOOL | LITHE_ABILITY_SOAKABLE | LITHE_ABILITY_STAINABLE);
  const int counter =
      b.object("countertop.n.01", 1, LITHE_ABILITY_DUSTYABLE | LITHE_ABILITY_STAINABLE, "kitchen");
  const int ashcan = b.object("ashcan.n.01", 1, LITHE_ABILITY_DUSTYABLE);
  const int floor = b.object("floor.n.01", 1, LITHE_ABILITY_DUSTYABLE, "kitchen");
  const int cabinet =
      b.object("cabinet.n.01", 1, LITHE_ABILITY_OPENABLE | LITHE_ABILITY_DUSTYABLE, "kitchen");
  const int sink =
      b.object("sink.n.01", 1, LITHE_ABILITY_TOGGLEABLE | LITHE_ABILITY_WATER_SOURCE, "kitchen");
  const int agent = b.object("agent.n.01", 1);
  (void)cabinet;
  (void)sink;
  b.init(Predicate::Dusty, mw);
  b.init(Predicate::Stained, mw);
  b.init(Predicate::OnTop, rag, counter);
  b.init(Predicate::OnFloor, ashcan, floor);
  b.init(Predicate::OnFloor, agent, floor);
  return b.goal({lit(Predicate::Dusty, mw, -1, 1), lit(Predicate::Stained, mw, -1, 1)});
}

// storing_food, smaller: three foods on the countertop go into the cabinet.
inline ActivityData pantry() {
  Builder b("pantry");
  const int counter = b.object("countertop.n.01", 1, 0, "kitchen");
  const int cabinet = b.object("cabinet.n.01", 1, LITHE_ABILITY_OPENABLE, "kitchen");
  const int floor = b.object("floor.n.01", 1, 0, "kitchen");
  std::vector<Literal> goal;
  for (int k = 1; k <= 3; ++k) {
    const int food = b.object("oatmeal.n.01", k, LITHE_ABILITY_COOKABLE);
    b.init(Predicate::OnTop, food, counter);
    goal.push_back(lit(Predicate::Inside, food, cabinet));
  }
  const int agent = b.object("agent.n.01", 1);
  b.init(Predicate::OnFloor, agent, floor);
  return b.goal(goal);
}

}  // namespace lithe::world::fixtures

#endif  // LITHE_WORLD_TEST_FIXTURES_H_
