// The simbody plugin: the SDK contract (conformance), every shared activity's initial state
// realised physically, the category table's shapes, and agreement with the world model's
// plans on the paper's seven activities.
#include "simbody_simulator.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include "lithe/host/test/plugin_under_test.h"
#include "lithe/sdk/error.h"
#include "lithe/testing/conformance.h"
#include "lithe/world/planner.h"
#include "lithe/world/symbolic.h"
#include "lithe/world/test/fixtures.h"
#include "lithe/world/test/shared_activities.h"
#include "shapes.h"

using namespace lithe;
using lithe::plugins::SimbodySimulator;
using lithe::world::fixtures::shared_activity;

namespace {

Params defaults(Params given = {}) {
  return Params::with_defaults(SimbodySimulator::info().params, given);
}

// Why a goal literal that holds in the symbolic world does not hold in simbody (or the other
// way round), in terms of the measured geometry: kinematic literals by their parts, unary ones
// by the contacts of the cleaning tools that act on them.
std::string why(SimbodySimulator& sim, const Literal& l) {
  const world::World& w = sim.world();
  const simbody::Scene& scene = sim.scene();
  if (is_kinematic(l.predicate)) return scene.explain(l.predicate, l.a, l.b);
  std::string out;
  for (int t = 0; t < w.n(); ++t)
    if (world::test(w.cleaning_tools, t))
      out += (out.empty() ? "" : "; ") + scene.explain(Predicate::Touching, t, l.a);
  return out.empty() ? "no geometry decides it" : out;
}

// The random play of "random play keeps every object above the floors" on
// putting_away_Halloween_decorations (where a first run once saw sheet_1 elsewhere at step 37),
// recorded bit for bit: after every step the reward, the flags and every body's pose and joint
// positions. Two equal records are two identical trajectories.
class RandomPlay {
 public:
  static constexpr int kSteps = 300;

  RandomPlay()
      : sim_(shared_activity("putting_away_Halloween_decorations"), defaults()),
        rng_(7),
        r_(&sim_.reset(1)) {}

  // One step; appends what it recorded to `out`.
  void step(int step, std::vector<uint64_t>& out) {
    if (r_->terminated || r_->truncated) r_ = &sim_.reset(static_cast<uint64_t>(step));
    std::vector<int32_t> executable;
    for (size_t i = 0; i < r_->info.action_mask.size(); ++i)
      if (r_->info.action_mask[i]) executable.push_back(static_cast<int32_t>(i));
    r_ = &sim_.step(sim_.spaces().unflat(executable[rng_() % executable.size()]));
    record(r_->reward, out);
    out.push_back((r_->terminated ? 1u : 0u) | (r_->truncated ? 2u : 0u));
    for (const simbody::Body& b : sim_.scene().bodies()) {
      for (int i = 0; i < 3; ++i) record(b.pose.p[i], out);
      for (const simbody::V3& row : b.pose.R.r)
        for (int i = 0; i < 3; ++i) record(row[i], out);
      for (const simbody::Joint& j : b.joints) record(j.q, out);
    }
  }
  // Values recorded per step (the same every step: the scene's bodies are fixed).
  size_t per_step() {
    size_t n = 2;
    for (const simbody::Body& b : sim_.scene().bodies()) n += 12 + b.joints.size();
    return n;
  }

  static std::vector<uint64_t> run() {
    RandomPlay play;
    std::vector<uint64_t> out;
    for (int step = 0; step < kSteps; ++step) play.step(step, out);
    return out;
  }

 private:
  static void record(double x, std::vector<uint64_t>& out) {
    uint64_t bits = 0;
    std::memcpy(&bits, &x, sizeof bits);
    out.push_back(bits);
  }

  SimbodySimulator sim_;
  std::mt19937_64 rng_;
  const StepResult* r_;
};

// The first step at which two records differ, or -1.
int first_difference(const std::vector<uint64_t>& a, const std::vector<uint64_t>& b,
                     size_t per_step) {
  const size_t n = std::min(a.size(), b.size());
  for (size_t i = 0; i < n; ++i)
    if (a[i] != b[i]) return static_cast<int>(i / per_step);
  return a.size() == b.size() ? -1 : static_cast<int>(n / per_step);
}

}  // namespace

// Not run by itself: the next test runs it in a child process, which writes its record to
// LITHE_SIMBODY_TRAJECTORY.
TEST_CASE("simbody random play record for another process", "[.][simbody_trajectory]") {
  const char* path = std::getenv("LITHE_SIMBODY_TRAJECTORY");
  REQUIRE(path != nullptr);
  const std::vector<uint64_t> record = RandomPlay::run();
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(record.data()),
            static_cast<std::streamsize>(record.size() * sizeof(uint64_t)));
  REQUIRE(out.good());
}

TEST_CASE("fresh simbody simulators give bit-identical trajectories for a seed",
          "[simulator][simbody]") {
  // One instance alone, then two alive at once stepped in turn (shared or static state would
  // leak between them), then a fresh process (another heap and address layout: uninitialised
  // memory or pointer order would show).
  const std::vector<uint64_t> alone = RandomPlay::run();
  RandomPlay a, b;
  std::vector<uint64_t> in_a, in_b;
  for (int step = 0; step < RandomPlay::kSteps; ++step) {
    a.step(step, in_a);
    b.step(step, in_b);
  }
  const size_t per_step = a.per_step();
  REQUIRE(alone.size() == RandomPlay::kSteps * per_step);
  CHECK(first_difference(alone, in_a, per_step) == -1);
  CHECK(first_difference(alone, in_b, per_step) == -1);

  const std::string path = std::string(LITHE_BINARY_DIR) + "/simbody_trajectory.bin";
  std::remove(path.c_str());
  // This test binary again (in the shell, /proc/self/exe would be the shell).
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  const std::string cmd = "LITHE_SIMBODY_TRAJECTORY='" + path + "' '" + self +
                          "' '[simbody_trajectory]' >/dev/null 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  std::vector<uint64_t> child(bytes.size() / sizeof(uint64_t));
  if (!child.empty()) std::memcpy(child.data(), bytes.data(), child.size() * sizeof(uint64_t));
  CHECK(first_difference(alone, child, per_step) == -1);
}

TEST_CASE("simbody passes the simulator conformance suite", "[simulator][simbody]") {
  std::vector<ActivityData> activities = {world::fixtures::microwave(), world::fixtures::pantry()};
  for (const char* name : {"storing_food", "locking_every_window"})
    activities.push_back(shared_activity(name));
  const auto plugin = lithe::host::test::plugin_under_test();
  for (const auto& activity : activities) {
    testing::SimulatorCheck check;
    check.episodes = 3;
    check.expect_seed_variation = true;
    auto report = testing::check_simulator(
        [&] { return plugin.make_simulator("simbody", defaults(), activity); }, check);
    INFO(activity.name << ": " << report.text());
    REQUIRE(report.ok());
  }
}

TEST_CASE("every shared activity starts in a physical scene where its initial literals hold",
          "[simulator][simbody]") {
  std::vector<std::string> failures;
  for (const std::string& name : world::fixtures::shared_activity_names()) {
    const ActivityData a = shared_activity(name);
    try {
      SimbodySimulator sim(a, defaults());
      for (uint64_t seed = 1; seed <= 2; ++seed) sim.reset(seed);
    } catch (const std::exception& e) {
      failures.push_back(name + ": " + e.what());
    }
  }
  for (const auto& f : failures) UNSCOPED_INFO(f);
  CHECK(failures.empty());
}

TEST_CASE("plans found on the world model reach their goal in simbody", "[simulator][simbody]") {
  // Three seeds per paper activity here; `lithe bench simulator --plan` and docs/simbody.md
  // give the 20-seed figures. A literal on which the backends end up disagreeing is reported
  // with what the geometry measured.
  for (const std::string& name : world::fixtures::paper_activities()) {
    const ActivityData a = shared_activity(name);
    const world::World model(a, world::CategoryTable::builtin(), world::Config{});
    SimbodySimulator sim(a, defaults());
    world::HouseholdSimulator symbolic(a, world::Config{}, [](const world::World& w) {
      return std::make_unique<world::SymbolicKinematics>(w, world::SymbolicConfig{});
    });
    for (uint64_t seed = 1; seed <= 3; ++seed) {
      const world::PlanResult plan = world::plan(model, seed);
      REQUIRE(plan.found);
      const world::Execution physical = world::execute(sim, seed, plan.actions);
      world::execute(symbolic, seed, plan.actions);
      std::vector<Literal> literals;
      for (const auto& option : a.options)
        for (const Literal& l : option)
          if (std::find(literals.begin(), literals.end(), l) == literals.end())
            literals.push_back(l);
      std::string disagreements;
      for (const Literal& l : literals)
        if (sim.episode().literal(l) != symbolic.episode().literal(l))
          disagreements += "\n  " + model.literal_text(l) + " is " +
                           (sim.episode().literal(l) ? "true" : "false") +
                           " in simbody: " + why(sim, l);
      INFO(name << " seed " << seed << ": " << physical.failures << " failed actions repaired"
                << disagreements);
      CHECK(physical.success);
    }
  }
}

TEST_CASE("every category has a shape whose geometry plays its roles", "[simulator][simbody]") {
  const world::CategoryTable& table = world::CategoryTable::builtin();
  for (const std::string& name : table.names()) {
    const world::Category& c = table.at(name);
    INFO(name);
    if (c.agent) {
      CHECK(c.shape.empty());
      continue;
    }
    REQUIRE(simbody::is_shape(c.shape));
    if (c.floor) continue;  // the layout sizes floors to their rooms
    const simbody::Body b =
        simbody::build_body(name, c.shape, {c.size[0], c.size[1], c.size[2]}, c.mass);
    // The shape fits the category's size.
    const simbody::V3 extent = b.local_aabb().size();
    for (int i = 0; i < 3; ++i) CHECK(extent[i] <= c.size[static_cast<size_t>(i)] + 1e-9);
    if (c.surface) CHECK_FALSE(b.tops.empty());
    if (c.container) CHECK_FALSE(b.cavities.empty());
    if (c.under_space) CHECK_FALSE(b.beneath.empty());
  }
}

TEST_CASE("random play keeps every object above the floors and in the house",
          "[simulator][simbody]") {
  for (const char* name : {"storing_food", "putting_away_Halloween_decorations",
                           "putting_dishes_away_after_cleaning"}) {
    SimbodySimulator sim(shared_activity(name), defaults());
    std::mt19937_64 rng(7);
    const StepResult* r = &sim.reset(1);
    for (int step = 0; step < 300; ++step) {
      if (r->terminated || r->truncated) r = &sim.reset(static_cast<uint64_t>(step));
      std::vector<int32_t> executable;
      for (size_t i = 0; i < r->info.action_mask.size(); ++i)
        if (r->info.action_mask[i]) executable.push_back(static_cast<int32_t>(i));
      r = &sim.step(sim.spaces().unflat(executable[rng() % executable.size()]));
      const simbody::Scene& scene = sim.scene();
      for (const simbody::Body& b : scene.bodies()) {
        if (!b.movable) continue;
        INFO(name << " step " << step << ": " << b.name << " at " << b.pose.p.x << ", "
                  << b.pose.p.y << ", " << b.pose.p.z);
        REQUIRE(b.world_aabb().lo.z > -0.01);
        REQUIRE(scene.layout().room_at(b.pose.p).value() >= 0);
      }
    }
  }
}

TEST_CASE("a category without a shape is a clear error", "[simulator][simbody]") {
  const std::string path = std::string(LITHE_BINARY_DIR) + "/simbody_no_shape.yaml";
  std::ofstream(path) << "categories:\n"
                         "  countertop.n.01: {size: [2, 0.65, 0.9], mass: 80, surface: true}\n"
                         "  cabinet.n.01: {size: [0.8, 0.6, 0.9], mass: 40, container: true, "
                         "shape: cabinet}\n"
                         "  floor.n.01: {size: [5, 5, 0], mass: 0, floor: true, shape: floor}\n"
                         "  oatmeal.n.01: {size: [0.13, 0.13, 0.2], mass: 0.5, shape: cylinder}\n"
                         "  agent.n.01: {size: [0.6, 0.6, 1.6], mass: 60, agent: true}\n";
  Params p;
  p.set("categories", path);
  try {
    SimbodySimulator sim(world::fixtures::pantry(), defaults(p));
    FAIL("no error");
  } catch (const InvalidArgument& e) {
    CHECK_THAT(e.what(), Catch::Contains("countertop.n.01") && Catch::Contains("no shape"));
  }
}
