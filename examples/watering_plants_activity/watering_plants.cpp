#include "watering_plants.h"

#include <string>

using namespace lithe;

namespace {

// Adds "<category>_<k>" (BDDL's instance naming); anchored furniture has a room.
int32_t add_object(ActivityData& a, const std::string& category, int k, int32_t room = -1) {
  ObjectInfo o;
  o.name = category + "_" + std::to_string(k);
  o.category = category;
  o.room = room;
  a.objects.push_back(o);
  return static_cast<int32_t>(a.objects.size() - 1);
}

// The categories lithe's table does not know, with the fields the household world needs.
std::vector<CategoryInfo> new_categories() {
  CategoryInfo can;
  can.name = "watering_can.n.01";
  can.size = {0.4, 0.15, 0.3};
  can.mass = 0.8;
  can.container = true;
  can.shape = "open_box";
  CategoryInfo stand;
  stand.name = "plant_stand.n.01";
  stand.size = {1.2, 0.4, 0.7};
  stand.mass = 12;
  stand.surface = true;
  stand.shape = "counter";
  return {can, stand};
}

}  // namespace

PluginInfo WateringPlantsActivity::info() {
  return {"watering_plants",
          "Watering the plants",
          "1.0.0",
          "Both potted plants and the watering can onto the plant stand.",
          {}};
}

WateringPlantsActivity::WateringPlantsActivity(const Params&) {
  ActivityData& a = data_;
  a.name = "watering_plants";
  a.problem_name = "watering_plants_0";
  a.source = "plugin:watering_plants";
  a.rooms = {"kitchen", "living_room"};
  a.introduced_categories = new_categories();
  const int32_t kitchen = 0, living_room = 1;
  const int32_t plant1 = add_object(a, "pot_plant.n.01", 1);
  const int32_t plant2 = add_object(a, "pot_plant.n.01", 2);
  const int32_t can = add_object(a, "watering_can.n.01", 1);
  const int32_t sink = add_object(a, "sink.n.01", 1, kitchen);
  const int32_t stand = add_object(a, "plant_stand.n.01", 1, living_room);
  const int32_t kitchen_floor = add_object(a, "floor.n.01", 1, kitchen);
  const int32_t living_floor = add_object(a, "floor.n.01", 2, living_room);
  const int32_t agent = add_object(a, "agent.n.01", 1);

  a.init = {{Predicate::OnFloor, plant1, living_floor},
            {Predicate::OnFloor, plant2, living_floor},
            {Predicate::Inside, can, sink},
            {Predicate::OnFloor, agent, kitchen_floor}};
  for (int32_t i = 0; i < static_cast<int32_t>(a.objects.size()); ++i)
    if (a.objects[static_cast<size_t>(i)].room >= 0)
      a.init.push_back({Predicate::InRoom, i, a.objects[static_cast<size_t>(i)].room});

  // Every plant on the stand, and the can beside them.
  a.variables = {"?pot_plant.n.01"};
  std::vector<Formula> goal;
  goal.push_back(Formula::quantifier(Op::ForAll, 0, "pot_plant.n.01",
                                     Formula::atom(Predicate::OnTop, variable_term(0), stand)));
  goal.push_back(Formula::atom(Predicate::OnTop, can, stand));
  a.goal = Formula::make(Op::And, std::move(goal));
}

LITHE_ACTIVITY_PLUGIN(WateringPlantsActivity)
