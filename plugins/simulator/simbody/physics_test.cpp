// The settling core on bare bodies: resting heights, no tunnelling through thin panels,
// spheres that stop rolling, waking by pushes but not by weight, determinism.
#include <catch2/catch.hpp>

#include <algorithm>

#include "physics.h"
#include "test_bodies.h"

using namespace lithe::simbody;
using namespace lithe::simbody::test;

namespace {

SettleReport run(std::vector<Body>& bodies, std::vector<int> awake,
                 PhysicsConfig config = PhysicsConfig{}) {
  return settle(bodies, awake, std::vector<bool>(bodies.size(), false), config);
}

}  // namespace

TEST_CASE("a box dropped onto a table rests on it, upright") {
  std::vector<Body> bodies{slab({0, 0, 0.73}, {0.5, 0.3, 0.02}),
                           box({0.04, 0.03, 0.08}, 0.4, {0, 0, 0.85})};
  const SettleReport r = run(bodies, {1});
  CHECK(r.at_rest);
  CHECK(bodies[1].pose.p.z == Approx(0.75 + 0.08).margin(0.002));
  CHECK(bodies[1].pose.R.r[2].z > 0.999);
}

TEST_CASE("a fall from three metres does not sink into a 2 cm shelf") {
  // Without the step cap (max_travel) the box ends 2 cm deep in the shelf. The fall alone
  // takes 0.7 s, longer than primitives ever need (they release 1 mm above the support), so
  // this settle gets more time than the default cap.
  PhysicsConfig config;
  config.max_time = 3.0;
  for (double mass : {0.05, 0.5, 4.0}) {
    std::vector<Body> bodies{slab({0, 0, 0.44}, {0.4, 0.3, 0.01}),
                             box({0.05, 0.05, 0.05}, mass, {0, 0, 3.5})};
    const SettleReport r = run(bodies, {1}, config);
    INFO("mass " << mass);
    CHECK(r.at_rest);
    CHECK(bodies[1].pose.p.z == Approx(0.45 + 0.05).margin(0.003));
  }
}

TEST_CASE("a ball comes to rest instead of rolling on") {
  std::vector<Body> bodies{slab({0, 0, -0.1}, {5, 5, 0.1}), ball(0.1, 4, {0, 0, 0.15})};
  const SettleReport r = run(bodies, {1});
  CHECK(r.at_rest);
  CHECK(bodies[1].pose.p.z == Approx(0.1).margin(0.003));
  CHECK(std::hypot(bodies[1].pose.p.x, bodies[1].pose.p.y) < 0.01);
}

TEST_CASE("an object over the edge falls off, one over its support stays") {
  // Centre of mass 3 cm beyond the table edge at x = 0.5, then 3 cm inside it.
  std::vector<Body> off{slab({0, 0, 0.73}, {0.5, 0.3, 0.02}), slab({0, 0, -0.1}, {5, 5, 0.1}),
                        box({0.1, 0.05, 0.02}, 0.3, {0.53, 0, 0.771})};
  run(off, {2});
  CHECK(off[2].pose.p.z < 0.2);
  std::vector<Body> on{slab({0, 0, 0.73}, {0.5, 0.3, 0.02}), slab({0, 0, -0.1}, {5, 5, 0.1}),
                       box({0.1, 0.05, 0.02}, 0.3, {0.47, 0, 0.771})};
  run(on, {2});
  CHECK(on[2].pose.p.z == Approx(0.77).margin(0.003));
}

TEST_CASE("a push wakes a sleeping body, weight from above does not") {
  // Sideways: a box slid into another one wakes it.
  std::vector<Body> side{slab({0, 0, -0.1}, {5, 5, 0.1}),
                         box({0.05, 0.05, 0.05}, 0.5, {0, 0, 0.05}),
                         box({0.05, 0.05, 0.05}, 0.5, {0.0995, 0, 0.05})};
  side[2].pose.p.x = 0.098;  // already pressing into it from the side
  const SettleReport pushed = run(side, {2});
  CHECK(std::find(pushed.awake.begin(), pushed.awake.end(), 1) != pushed.awake.end());
  // From above: a box set down on another one leaves it asleep.
  std::vector<Body> top{slab({0, 0, -0.1}, {5, 5, 0.1}), box({0.1, 0.1, 0.05}, 0.5, {0, 0, 0.05}),
                        box({0.05, 0.05, 0.05}, 0.5, {0, 0, 0.151})};
  const SettleReport pressed = run(top, {2});
  CHECK(pressed.awake == std::vector<int>{2});
  CHECK(top[2].pose.p.z == Approx(0.15).margin(0.002));
}

TEST_CASE("settling is deterministic, bit for bit") {
  auto make = [] {
    return std::vector<Body>{slab({0, 0, -0.1}, {5, 5, 0.1}),
                             box({0.05, 0.03, 0.08}, 0.4, {0, 0, 0.2}),
                             ball(0.05, 0.2, {0.02, 0.01, 0.5})};
  };
  std::vector<Body> a = make(), b = make();
  run(a, {1, 2});
  run(b, {1, 2});
  for (size_t i = 1; i < a.size(); ++i)
    for (int c = 0; c < 3; ++c) CHECK(a[i].pose.p[c] == b[i].pose.p[c]);
}
