// The C boundary: what goes in comes out, errors survive the crossing, and the conformance
// suite accepts a correct simulator and catches broken ones.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "lithe/host/registry.h"
#include "lithe/sdk/bridge.h"
#include "lithe/sdk/detail/c_views.h"
#include "lithe/sdk/detail/proxy.h"
#include "lithe/testing/conformance.h"
#include "lithe/testing/switches.h"

using namespace lithe;
using lithe::testing::Switches;

TEST_CASE("bridge: parameters round-trip through the C structs", "[bridge]") {
  Params p;
  p.set("b", true);
  p.set("i", int64_t{-7});
  p.set("f", 0.25);
  p.set("s", std::string("text with spaces"));
  p.set("il", std::vector<int64_t>{64, 64});
  p.set("fl", std::vector<double>{1.5});
  p.set("sl", std::vector<std::string>{"a", "", "c"});
  bridge::CParams c(p);
  CHECK(bridge::from_c(c.get()) == p);
  CHECK(bridge::from_c(nullptr).empty());
}

TEST_CASE("bridge: an activity round-trips through the C description", "[bridge]") {
  ActivityData a;
  a.name = "switching_lights";
  a.problem_name = "switching_lights_0";
  a.source = "test";
  a.rooms = {"kitchen"};
  a.objects = {{"lamp.n.02_1", "lamp.n.02", "lamp_1", -1, LITHE_ABILITY_TOGGLEABLE},
               {"floor.n.01_1", "floor.n.01", "floor_1", 0, 0}};
  a.init = {{Predicate::InRoom, 1, 0, 0}, {Predicate::ToggledOn, 0, -1, 1}};
  a.variables = {"?lamp.n.02"};
  a.goal = Formula::make(
      Op::And, {Formula::quantifier(Op::ForAll, 0, "lamp.n.02",
                                    Formula::atom(Predicate::ToggledOn, variable_term(0))),
                Formula::negate(Formula::atom(Predicate::OnFloor, 0, 1))});
  a.goal.children[0].line = 12;
  a.options = {{{Predicate::ToggledOn, 0, -1, 0}, {Predicate::OnFloor, 0, 1, 1}}};
  a.goal_text = "goal";
  a.init_text = "init";
  a.description_text = "both";
  bridge::CActivity c(a);
  ActivityData back = bridge::from_c(*c.get());
  CHECK(back.name == a.name);
  CHECK(back.objects.size() == 2);
  CHECK(back.objects[0].abilities == LITHE_ABILITY_TOGGLEABLE);
  CHECK(back.objects[1].room == 0);
  CHECK(back.init == a.init);
  CHECK(back.goal == a.goal);
  CHECK(back.goal.children[0].line == 12);
  CHECK(back.options == a.options);
  CHECK(back.variables == a.variables);
  CHECK(back.description_text == "both");
}

TEST_CASE("bridge: an activity's own categories cross the C description with every field",
          "[bridge]") {
  ActivityData a;
  a.name = "watering";
  CategoryInfo can;
  can.name = "watering_can.n.01";
  can.size = {0.4, 0.15, 0.3};
  can.mass = 0.8;
  can.container = true;
  can.shape = "open_box";
  CategoryInfo stove;
  stove.name = "camp_stove.n.01";
  stove.size = {0.5, 0.3, 0.2};
  stove.mass = 4;
  stove.surface = stove.under_space = stove.floor = stove.agent = true;
  stove.source = SourceZone::OnTop;
  a.introduced_categories = {can, stove};
  bridge::CActivity c(a);
  const ActivityData back = bridge::from_c(*c.get());
  REQUIRE(back.introduced_categories.size() == 2);
  const CategoryInfo& b0 = back.introduced_categories[0];
  const CategoryInfo& b1 = back.introduced_categories[1];
  CHECK(b0.name == "watering_can.n.01");
  CHECK(b0.size == can.size);
  CHECK(b0.mass == 0.8);
  CHECK(b0.container);
  CHECK_FALSE(b0.surface);
  CHECK(b0.source == SourceZone::None);
  CHECK(b0.shape == "open_box");
  CHECK((b1.surface && b1.under_space && b1.floor && b1.agent && !b1.container));
  CHECK(b1.source == SourceZone::OnTop);
  CHECK(b1.shape.empty());
}

TEST_CASE("conformance: check_activity checks introduced and unknown categories", "[conformance]") {
  ActivityData a;
  a.name = "watering";
  a.objects = {{"watering_can.n.01_1", "watering_can.n.01", "", -1, 0},
               {"sink.n.01_1", "sink.n.01", "", -1, 0}};
  a.goal = Formula::make(Op::And, {Formula::atom(Predicate::Inside, 0, 1)});
  CHECK(lithe::testing::check_activity(a, false).ok());
  lithe::testing::ActivityCheck known;
  known.expect_completed = false;
  known.known_categories = {"sink.n.01"};
  const auto unknown = lithe::testing::check_activity(a, known);
  CHECK_FALSE(unknown.ok());
  CHECK_THAT(unknown.text(),
             Catch::Contains("'watering_can.n.01' is neither") && Catch::Contains("mass (kg)"));
  CategoryInfo can;
  can.name = "watering_can.n.01";
  can.size = {0.4, 0.15, 0.3};
  a.introduced_categories = {can};  // no mass
  const auto massless = lithe::testing::check_activity(a, known);
  CHECK_FALSE(massless.ok());
  CHECK_THAT(massless.text(), Catch::Contains("positive size and mass"));
  a.introduced_categories[0].mass = 0.8;
  CHECK(lithe::testing::check_activity(a, known).ok());
  a.introduced_categories.push_back(a.introduced_categories[0]);
  CHECK_THAT(lithe::testing::check_activity(a, known).text(), Catch::Contains("listed twice"));
}

TEST_CASE("bridge: malformed formula node lists are refused, not trusted", "[bridge]") {
  ActivityData a;
  a.name = "x";
  a.goal = Formula::make(Op::And, {Formula::atom(Predicate::Open, 0)});
  bridge::CActivity c(a);
  lithe_activity_desc d = *c.get();
  d.n_goal_nodes = 1;  // the root claims a child that is not there
  CHECK_THROWS_WITH(bridge::from_c(d), Catch::Contains("ends inside a subtree"));
}

TEST_CASE("conformance: a correct simulator passes, in process and through the C boundary",
          "[conformance]") {
  lithe::testing::SimulatorCheck opt;
  opt.expect_seed_variation = true;
  auto in_process =
      lithe::testing::check_simulator([] { return std::make_unique<Switches>(); }, opt);
  INFO(in_process.text());
  CHECK(in_process.ok());
  CHECK(in_process.checks() > 100);

  auto through_c = lithe::testing::check_simulator(
      [] {
        static const lithe_simulator_api api = bridge::simulator_api_base();
        lithe_simulator_ref ref{bridge::wrap_simulator(new Switches(), true), &api};
        return std::make_unique<bridge::SimulatorProxy>(
            bridge::Owned<lithe_simulator_ref>::destroyed(ref), "simulator 'switches'");
      },
      opt);
  INFO(through_c.text());
  CHECK(through_c.ok());
}

TEST_CASE("conformance: broken simulators are caught", "[conformance]") {
  auto check = [](Switches::Fault f) {
    return lithe::testing::check_simulator([f] { return std::make_unique<Switches>(4, 12, f); });
  };
  auto lying = check(Switches::Fault::LyingMask);
  CHECK_FALSE(lying.ok());
  CHECK_THAT(lying.text(), Catch::Contains("mask said executable but the step said otherwise"));
  auto no_state = check(Switches::Fault::NoStateError);
  CHECK_THAT(no_state.text(), Catch::Contains("step after the end must throw StateError"));
  auto nondet = check(Switches::Fault::Nondeterministic);
  CHECK_THAT(nondet.text(), Catch::Contains("same seed and actions gave a different trajectory"));
  auto parts = check(Switches::Fault::IgnoresParts);
  CHECK_THAT(parts.text(), Catch::Contains("facts-only reset rendered text"));
}

TEST_CASE("the random learner plugin trains on a host simulator through the C boundary",
          "[bridge][learner][random]") {
  host::Registry reg;
  reg.scan({LITHE_PLUGIN_DIR});
  auto encoder = reg.make_encoder("hashing", {});
  lithe::testing::SwitchesSource envs;
  lithe::testing::LearnerCheck opt;
  opt.scratch_dir = std::filesystem::temp_directory_path().string();
  auto report = lithe::testing::check_learner([&] { return reg.make_learner("random", {}); }, envs,
                                              *encoder, opt);
  INFO(report.text());
  CHECK(report.ok());
}

namespace {

// A learner that always plays the first action and transfers by copying nothing; `Fault` breaks
// one rule of init_from on purpose.
class FirstActionLearner : public Learner {
 public:
  enum class Fault { None, AcceptsAnyOption, KeepsSourceSpace };
  explicit FirstActionLearner(Fault fault) : fault_(fault) {}
  void train(EnvSource& envs, Encoder&, const Budget& budget, TrainCallbacks& cb) override {
    auto sim = envs.make();
    n_objects_ =
        fault_ == Fault::KeepsSourceSpace && n_objects_ ? n_objects_ : sim->spaces().n_objects;
    uint64_t steps = 0;
    for (uint64_t e = 0; e < budget.max_episodes; ++e) {
      const StepResult* r = &sim->reset(e, {}, kObsFacts);
      EpisodeSummary s;
      s.episode = e;
      while (!r->terminated && !r->truncated) {
        r = &sim->step({0, 0}, kObsFacts);
        s.reward += r->reward;
        ++s.length;
      }
      s.total_steps = steps += static_cast<uint64_t>(s.length);
      if (!cb.on_episode(s)) return;
    }
  }
  Action act(const Spaces&, const Observation&, const Info&, Encoder&, bool) override {
    return {0, n_objects_ - 1};  // in range only for the space it trained on
  }
  void save(const std::string& path) override { std::ofstream(path) << n_objects_; }
  void load(const std::string& path) override {
    std::ifstream in(path);
    if (!(in >> n_objects_)) throw InvalidArgument("cannot read '" + path + "'");
  }
  void init_from(const std::string& path, const Params& options) override {
    if (fault_ != Fault::AcceptsAnyOption)
      Params::checked({param_float("scale", 1.0, "a declared option")}, options, "first");
    load(path);
  }

 private:
  Fault fault_;
  int32_t n_objects_ = 0;
};

struct TwoSwitches : EnvSource {
  std::unique_ptr<Simulator> make() override { return std::make_unique<Switches>(2); }
};

// The suite's report on the learner: trained on 4 lights, transferred to 2.
std::string check_first(FirstActionLearner::Fault fault) {
  testing::LetterCountEncoder encoder;
  testing::SwitchesSource envs;
  TwoSwitches two;
  testing::LearnerCheck opt;
  opt.scratch_dir = std::filesystem::temp_directory_path().string();
  opt.transfer_envs = &two;
  auto r = testing::check_learner([&] { return std::make_unique<FirstActionLearner>(fault); }, envs,
                                  encoder, opt);
  return r.ok() ? std::string() : r.text();
}

}  // namespace

TEST_CASE("conformance: check_learner checks init_from into another action space",
          "[conformance][learner]") {
  CHECK(check_first(FirstActionLearner::Fault::None).empty());
  CHECK_THAT(check_first(FirstActionLearner::Fault::AcceptsAnyOption),
             Catch::Contains("init_from accepted an option it does not declare"));
  CHECK_THAT(check_first(FirstActionLearner::Fault::KeepsSourceSpace),
             Catch::Contains("act returned an action outside the target's space"));
  // A learner without transfer passes unless transfer is expected of it.
  host::Registry reg;
  reg.scan({LITHE_PLUGIN_DIR});
  auto encoder = reg.make_encoder("hashing", {});
  testing::SwitchesSource envs;
  testing::LearnerCheck opt;
  opt.scratch_dir = std::filesystem::temp_directory_path().string();
  opt.expect_transfer = true;
  auto report =
      testing::check_learner([&] { return reg.make_learner("random", {}); }, envs, *encoder, opt);
  CHECK_THAT(report.text(), Catch::Contains("init_from is not supported"));
}

TEST_CASE("conformance: check_activity catches unknown ids and deep goals without crashing",
          "[conformance]") {
  ActivityData a;
  a.name = "deep";
  a.objects = {{"lamp.n.02_1", "lamp.n.02", "lamp_1", -1, 0}};
  a.goal = Formula::atom(Predicate::ToggledOn, 0);
  for (int i = 0; i < 1000; ++i) a.goal = Formula::negate(std::move(a.goal));
  auto deep = lithe::testing::check_activity(a, false);
  CHECK_THAT(deep.text(), Catch::Contains("nested deeper than 512 levels"));
  a.goal = Formula::atom(static_cast<Predicate>(77), 0);
  a.init = {{static_cast<Predicate>(-3), 0, -1, 0}};
  auto ids = lithe::testing::check_activity(a, false);
  CHECK_THAT(ids.text(), Catch::Contains("init literal with an unknown predicate") &&
                             Catch::Contains("goal atom whose predicate is not a goal predicate"));
}
