// Small hand-built activities for the simbody tests: objects, rooms and initial literals
// written out in code, with shapes and sizes as the category table gives them.
#ifndef LITHE_PLUGINS_SIMULATOR_SIMBODY_TEST_SCENES_H_
#define LITHE_PLUGINS_SIMULATOR_SIMBODY_TEST_SCENES_H_

#include <algorithm>
#include <string>
#include <vector>

#include "lithe/sdk/activity.h"
#include "scene.h"

namespace lithe::simbody::test {

struct TestActivity {
  ActivityData data;
  std::vector<ObjectSpec> specs;

  // Adds an object; `room` anchors it (inroom) when not empty. Returns its index.
  int add(const std::string& name, const std::string& shape, V3 size, double mass,
          const std::string& room = "") {
    ObjectInfo o;
    o.name = name;
    o.display_name = name;
    o.category = name.substr(0, name.rfind('_'));
    if (!room.empty()) {
      auto it = std::find(data.rooms.begin(), data.rooms.end(), room);
      if (it == data.rooms.end()) it = data.rooms.insert(data.rooms.end(), room);
      o.room = static_cast<int32_t>(it - data.rooms.begin());
      data.init.push_back(
          {Predicate::InRoom, static_cast<int32_t>(data.objects.size()), o.room, 0});
    }
    data.objects.push_back(o);
    specs.push_back({shape, size, mass});
    return static_cast<int>(data.objects.size()) - 1;
  }
  void init(Predicate p, int a, int b) { data.init.push_back({p, a, b, 0}); }
};

// A kitchen: countertop with four items on it, a cabinet, a table with a shoe beneath it, a
// window, and the robot on the floor.
struct Kitchen {
  TestActivity act;
  int counter, cabinet, table, window, floor, agent, shoe;
  std::vector<int> items;
  Kitchen() {
    act.data.name = "test_kitchen";
    counter = act.add("countertop_1", "counter", {2, 0.65, 0.9}, 80, "kitchen");
    cabinet = act.add("cabinet_1", "cabinet", {0.8, 0.6, 0.9}, 40, "kitchen");
    table = act.add("table_1", "table", {1.5, 0.9, 0.75}, 30, "kitchen");
    window = act.add("window_1", "window", {1, 0.1, 1.2}, 15, "kitchen");
    floor = act.add("floor_1", "floor", {5, 5, 0}, 0, "kitchen");
    items.push_back(act.add("oatmeal_1", "cylinder", {0.13, 0.13, 0.2}, 0.5));
    items.push_back(act.add("chip_1", "box", {0.2, 0.08, 0.28}, 0.2));
    items.push_back(act.add("apple_1", "sphere", {0.08, 0.08, 0.08}, 0.2));
    items.push_back(act.add("plate_1", "cylinder", {0.26, 0.26, 0.02}, 0.5));
    shoe = act.add("gym_shoe_1", "box", {0.3, 0.11, 0.12}, 0.35);
    agent = act.add("agent_1", "box", {0.6, 0.6, 1.6}, 60);
    act.data.objects[static_cast<size_t>(agent)].category = "agent.n.01";
    for (int i : items) act.init(Predicate::OnTop, i, counter);
    act.init(Predicate::Under, shoe, table);
    act.init(Predicate::OnFloor, shoe, floor);
    act.init(Predicate::OnFloor, agent, floor);
  }
};

}  // namespace lithe::simbody::test

#endif  // LITHE_PLUGINS_SIMULATOR_SIMBODY_TEST_SCENES_H_
