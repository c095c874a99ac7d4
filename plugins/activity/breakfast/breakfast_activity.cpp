#include "breakfast_activity.h"

#include <string>

#include "lithe/sdk/param_table.h"

namespace lithe::plugins {

namespace {

// Adds the object "<category>_<k>" (BDDL's instance naming) and returns its index.
int32_t add_object(ActivityData& a, const std::string& category, int k, int32_t room = -1) {
  ObjectInfo o;
  o.name = category + "_" + std::to_string(k);
  o.category = category;
  o.room = room;  // anchored furniture has a room; movable objects have -1
  a.objects.push_back(o);
  return static_cast<int32_t>(a.objects.size() - 1);
}

Literal literal(Predicate p, int32_t a, int32_t b = -1, int32_t negations = 0) {
  return Literal{p, a, b, negations};
}

// (forall (?<category> - <category>) (<predicate> ?<category> <target>))
Formula all_on(ActivityData& a, const std::string& category, Predicate p, int32_t target) {
  const auto var = static_cast<int32_t>(a.variables.size());
  a.variables.push_back("?" + category);
  return Formula::quantifier(Op::ForAll, var, category,
                             Formula::atom(p, variable_term(var), target));
}

}  // namespace

namespace {

// The parameters, declared once: info() lists them, the constructor reads them.
struct Settings {
  int place_settings;
};

const ParamTable<Settings>& settings_table() {
  static const ParamTable<Settings> declared = [] {
    ParamTable<Settings> t;
    t.add(param_int("place_settings", 2, "how many plates and mugs to set out", 1, 4),
          &Settings::place_settings);
    return t;
  }();
  return declared;
}

}  // namespace

PluginInfo BreakfastActivity::info() {
  return {"breakfast", "Setting the breakfast table", "1.0.0",
          "Plates and mugs from the cabinet to the table, coffee maker on, cabinet closed.",
          settings_table().specs()};
}

BreakfastActivity::BreakfastActivity(const Params& params) {
  ActivityData& a = data_;
  a.name = "setting_the_breakfast_table";
  a.problem_name = "setting_the_breakfast_table_0";
  a.source = "plugin:breakfast";
  a.version = "1";
  a.rooms = {"kitchen", "dining_room"};
  const int32_t kitchen = 0, dining_room = 1;

  const int settings = settings_table().read(params).place_settings;
  std::vector<int32_t> dishes;
  for (int k = 1; k <= settings; ++k) dishes.push_back(add_object(a, "plate.n.04", k));
  for (int k = 1; k <= settings; ++k) dishes.push_back(add_object(a, "mug.n.04", k));
  const int32_t cabinet = add_object(a, "cabinet.n.01", 1, kitchen);
  const int32_t counter = add_object(a, "countertop.n.01", 1, kitchen);
  const int32_t coffee_maker = add_object(a, "coffee_maker.n.01", 1);
  const int32_t table = add_object(a, "table.n.02", 1, dining_room);
  const int32_t floor = add_object(a, "floor.n.01", 1, kitchen);
  add_object(a, "floor.n.01", 2, dining_room);  // where the robot walks to reach the table
  const int32_t agent = add_object(a, "agent.n.01", 1);

  // :init. Every anchored object also gets its inroom literal, as in BEHAVIOR.
  for (int32_t d : dishes) a.init.push_back(literal(Predicate::Inside, d, cabinet));
  a.init.push_back(literal(Predicate::OnTop, coffee_maker, counter));
  a.init.push_back(literal(Predicate::ToggledOn, coffee_maker, -1, /*negations=*/1));
  a.init.push_back(literal(Predicate::Open, cabinet, -1, /*negations=*/1));
  for (int32_t i = 0; i < static_cast<int32_t>(a.objects.size()); ++i) {
    if (a.objects[static_cast<size_t>(i)].room >= 0)
      a.init.push_back(literal(Predicate::InRoom, i, a.objects[static_cast<size_t>(i)].room));
  }
  a.init.push_back(literal(Predicate::OnFloor, agent, floor));

  // :goal, a top-level and whose children are the conjuncts (subgoals) rewards count.
  std::vector<Formula> goal;
  goal.push_back(all_on(a, "plate.n.04", Predicate::OnTop, table));
  goal.push_back(all_on(a, "mug.n.04", Predicate::OnTop, table));
  goal.push_back(Formula::atom(Predicate::ToggledOn, coffee_maker));
  goal.push_back(Formula::negate(Formula::atom(Predicate::Open, cabinet)));
  a.goal = Formula::make(Op::And, std::move(goal));
}

}  // namespace lithe::plugins

LITHE_ACTIVITY_PLUGIN(lithe::plugins::BreakfastActivity)
