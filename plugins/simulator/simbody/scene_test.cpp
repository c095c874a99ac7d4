// The physical scene on a hand-built kitchen: initial literals realised and measured, the
// primitives acting physically, determinism, and clear errors.
#include <catch2/catch.hpp>
#include <type_traits>
#include <utility>

#include "lithe/sdk/error.h"
#include "measure.h"
#include "scene.h"
#include "test_scenes.h"

using namespace lithe;
using namespace lithe::simbody;
using lithe::simbody::test::Kitchen;
using lithe::world::GraspOutcome;
using lithe::world::Placement;
using lithe::world::PlaceOutcome;
using lithe::world::Relations;

// The scene's indices do not mix: no implicit conversion between them or from int.
static_assert(!std::is_convertible_v<ObjectIndex, BodyIndex>);
static_assert(!std::is_convertible_v<BodyIndex, ObjectIndex>);
static_assert(!std::is_convertible_v<RoomIndex, BodyIndex>);
static_assert(!std::is_convertible_v<int, ObjectIndex>);
static_assert(!std::is_convertible_v<BodyIndex, int>);
template <class C, class I, class = void>
struct Subscripts : std::false_type {};
template <class C, class I>
struct Subscripts<C, I, std::void_t<decltype(std::declval<C&>()[std::declval<I>()])>>
    : std::true_type {};
static_assert(Subscripts<Bodies, BodyIndex>::value);
static_assert(!Subscripts<Bodies, ObjectIndex>::value);
static_assert(!Subscripts<Bodies, int>::value);
static_assert(!Subscripts<Bodies, size_t>::value);

namespace {

// Grasps that always hold: these tests are about the geometry, not the grasp model.
SceneConfig sure_grasps() {
  SceneConfig cfg;
  cfg.grasp_success = 1.0;
  return cfg;
}

Relations measured(const Scene& s) {
  Relations r;
  s.measure(r);
  return r;
}

}  // namespace

TEST_CASE("reset realises the initial literals as measured") {
  Kitchen k;
  Scene scene(k.act.data, k.act.specs, SceneConfig{});
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    Rng rng(seed);
    scene.reset(rng);
    const Relations r = measured(scene);
    for (int i : k.items) {
      CHECK(r.holds(Predicate::OnTop, i, k.counter));
      CHECK(r.holds(Predicate::Touching, i, k.counter));
      CHECK_FALSE(r.holds(Predicate::Inside, i, k.cabinet));
    }
    CHECK(r.holds(Predicate::Under, k.shoe, k.table));
    CHECK(r.holds(Predicate::OnFloor, k.shoe, k.floor));
    CHECK_FALSE(r.holds(Predicate::OnTop, k.shoe, k.table));
    // The robot starts in its room, and its floor is in reach there.
    CHECK(scene.robot_room() == 0);
    CHECK((r.in_reach >> k.floor) & 1u);
  }
}

TEST_CASE("objects come to rest on their support") {
  Kitchen k;
  Scene scene(k.act.data, k.act.specs, SceneConfig{});
  Rng rng(5);
  scene.reset(rng);
  for (int i : k.items) {
    const Body& b = scene.bodies()[scene.body_of(i)];
    const double bottom = b.world_aabb().lo.z;
    // Penalty contact sinks a fraction of a millimetre into the 0.9 m countertop.
    CHECK(bottom == Approx(0.9).margin(0.002));
    CHECK(b.pose.R.r[2].z > 0.99);  // still upright
  }
}

TEST_CASE("same seed, same scene, bit for bit") {
  Kitchen k;
  Scene a(k.act.data, k.act.specs, SceneConfig{});
  Scene b(k.act.data, k.act.specs, SceneConfig{});
  Rng ra(11), rb(11);
  a.reset(ra);
  b.reset(rb);
  for (BodyIndex i : indices<BodyIndex>(a.bodies())) {
    const Frame &fa = a.bodies()[i].pose, &fb = b.bodies()[i].pose;
    for (int c = 0; c < 3; ++c) CHECK(fa.p[c] == fb.p[c]);
    for (size_t r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) CHECK(fa.R.r[r][c] == fb.R.r[r][c]);
  }
  Rng rc(12);
  Scene c(k.act.data, k.act.specs, SceneConfig{});
  c.reset(rc);
  bool differs = false;
  for (int i : k.items)
    differs |= c.bodies()[c.body_of(i)].pose.p.x != a.bodies()[a.body_of(i)].pose.p.x;
  CHECK(differs);
}

TEST_CASE("grasp, then place inside the open cabinet") {
  Kitchen k;
  Scene scene(k.act.data, k.act.specs, sure_grasps());
  Rng rng(3);
  scene.reset(rng);
  scene.navigate(k.cabinet);
  scene.set_open(k.cabinet, true);
  for (int item : k.items) {
    scene.navigate(item);
    REQUIRE(scene.grasp(item, rng) == GraspOutcome::Held);
    Relations r = measured(scene);
    CHECK((r.carried >> item) & 1u);
    CHECK((r.in_reach >> item) & 1u);
    CHECK_FALSE(r.holds(Predicate::OnTop, item, k.counter));
    scene.navigate(k.cabinet);
    CHECK(scene.place(item, k.cabinet, Placement::Inside, rng) == PlaceOutcome::Placed);
    r = measured(scene);
    CHECK(r.holds(Predicate::Inside, item, k.cabinet));
    CHECK_FALSE(r.holds(Predicate::OnTop, item, k.cabinet));
  }
  // Closing the door leaves everything inside.
  scene.set_open(k.cabinet, false);
  const Relations r = measured(scene);
  for (int item : k.items) CHECK(r.holds(Predicate::Inside, item, k.cabinet));
}

TEST_CASE("place on the floor beside the robot and beneath the table") {
  Kitchen k;
  Scene scene(k.act.data, k.act.specs, sure_grasps());
  Rng rng(4);
  scene.reset(rng);
  const int item = k.items[1];
  scene.navigate(item);
  REQUIRE(scene.grasp(item, rng) == GraspOutcome::Held);
  CHECK(scene.place(item, k.floor, Placement::OnFloor, rng) == PlaceOutcome::Placed);
  Relations r = measured(scene);
  CHECK(r.holds(Predicate::OnFloor, item, k.floor));
  REQUIRE(scene.grasp(item, rng) == GraspOutcome::Held);
  scene.navigate(k.table);
  CHECK(scene.place(item, k.table, Placement::Beneath, rng) == PlaceOutcome::Placed);
  r = measured(scene);
  CHECK(r.holds(Predicate::Under, item, k.table));
}

TEST_CASE("a stack travels with the object under it") {
  Kitchen k;
  Scene scene(k.act.data, k.act.specs, sure_grasps());
  Rng rng(8);
  scene.reset(rng);
  const int plate = k.items[3], apple = k.items[2];
  scene.navigate(apple);
  REQUIRE(scene.grasp(apple, rng) == GraspOutcome::Held);
  scene.navigate(plate);
  REQUIRE(scene.place(apple, plate, Placement::OnTop, rng) == PlaceOutcome::Placed);
  REQUIRE(scene.grasp(plate, rng) == GraspOutcome::Held);
  Relations r = measured(scene);
  CHECK((r.carried >> apple) & 1u);
  CHECK(r.holds(Predicate::OnTop, apple, plate));
  scene.navigate(k.table);
  CHECK(scene.place(plate, k.table, Placement::OnTop, rng) == PlaceOutcome::Placed);
  r = measured(scene);
  CHECK(r.holds(Predicate::OnTop, plate, k.table));
  CHECK(r.holds(Predicate::OnTop, apple, plate));
}

TEST_CASE("the window's sash opens and closes its 5% band") {
  Kitchen k;
  Scene scene(k.act.data, k.act.specs, SceneConfig{});
  Rng rng(2);
  scene.reset(rng);
  auto window = [&]() -> const Body& { return scene.bodies()[scene.body_of(k.window)]; };
  CHECK_FALSE(window().joints[0].is_open());
  const double closed_z = window().part_frame(1).p.z;
  scene.set_open(k.window, true);
  CHECK(window().joints[0].is_open());
  // The sash (part 1) slides up with its joint.
  CHECK(window().part_frame(1).p.z > closed_z + 0.1);
  scene.set_open(k.window, false);
  CHECK_FALSE(window().joints[0].is_open());
  CHECK(window().part_frame(1).p.z == Approx(closed_z));
}

TEST_CASE("an unrealisable initial state is a clear error") {
  Kitchen k;
  // A cabinet stands on its plinth: nothing fits beneath it.
  k.act.init(Predicate::Under, k.items[0], k.cabinet);
  SceneConfig cfg;
  cfg.reset_tries = 3;
  Scene scene(k.act.data, k.act.specs, cfg);
  Rng rng(1);
  try {
    scene.reset(rng);
    FAIL("reset succeeded");
  } catch (const Error& e) {
    CHECK_THAT(e.what(), Catch::Contains("oatmeal_1") && Catch::Contains("3 samples"));
  }
}

TEST_CASE("a grasp is blocked with no headroom above and something in front") {
  Kitchen k;
  Scene scene(k.act.data, k.act.specs, sure_grasps());
  Rng rng(6);
  scene.reset(rng);
  const int chip = k.items[1], oatmeal = k.items[0], plate = k.items[3];
  scene.navigate(chip);
  const Frame at = scene.bodies()[scene.body_of(chip)].pose;
  const V3 robot = scene.robot();
  // A plate hovering just above the chip, and the oatmeal between the chip and the robot.
  scene.teleport(plate, Frame::at(at.p + V3{0, 0, 0.17}));
  V3 towards{robot.x - at.p.x, robot.y - at.p.y, 0};
  towards = (1.0 / norm(towards)) * towards;
  scene.teleport(oatmeal, Frame::at(at.p + 0.2 * towards + V3{0, 0, -0.04}));
  CHECK(scene.grasp(chip, rng) == GraspOutcome::Blocked);
  // With the way to the robot clear it can be taken from the side.
  scene.teleport(oatmeal, Frame::at(at.p + V3{0, 0, 1.0}));
  CHECK(scene.grasp(chip, rng) == GraspOutcome::Held);
}

TEST_CASE("the initial plan places supports first and refuses what it cannot sample") {
  // 0 counter (fixed), 1 bowl, 2 apple, 3 agent.
  IndexedVector<ObjectIndex, bool> f(4, false);
  f[ObjectIndex{0}] = true;
  IndexedVector<ObjectIndex, std::string> names;
  for (const char* n : {"counter_1", "bowl_1", "apple_1", "agent_1"}) names.push_back(n);
  const ObjectIndex agent{3};
  // The apple comes first in the literals but rests on the bowl; the bowl's inside literal
  // outranks its ontop one.
  const std::vector<Literal> init{
      {Predicate::OnTop, 2, 1, 0}, {Predicate::OnTop, 1, 0, 0}, {Predicate::Inside, 1, 0, 0}};
  const InitialPlan plan = plan_initial(init, f, agent, names);
  REQUIRE(plan.order.size() == 2);
  CHECK(plan.order[0] == ObjectIndex{1});
  CHECK(plan.order[1] == ObjectIndex{2});
  CHECK(plan.primary[ObjectIndex{1}] == &init[2]);
  CHECK(plan.primary[ObjectIndex{2}] == &init[0]);
  CHECK(plan.primary[ObjectIndex{0}] == nullptr);

  const std::vector<Literal> cycle{{Predicate::OnTop, 1, 2, 0}, {Predicate::OnTop, 2, 1, 0}};
  CHECK_THROWS_WITH(plan_initial(cycle, f, agent, names), Catch::Contains("in a cycle"));
  const std::vector<Literal> beside{{Predicate::NextTo, 2, 0, 0}};
  CHECK_THROWS_WITH(plan_initial(beside, f, agent, names),
                    Catch::Contains("(nextto apple_1 counter_1)") &&
                        Catch::Contains("samples only inside, ontop, under and onfloor"));
  const std::vector<Literal> moves_furniture{{Predicate::OnTop, 0, 1, 0}};
  CHECK_THROWS_WITH(plan_initial(moves_furniture, f, agent, names),
                    Catch::Contains("fixed furniture does not move"));
}
