// The bridge's error paths and ownership: every failure arrives with the plugin's own message
// and label, sizes other than this SDK's are refused, proxies dispose of their handles once,
// and pass their own handles through to learners (lifetime: loader_test.cpp).
#include <catch2/catch.hpp>
#include <filesystem>
#include <functional>
#include <string>
#include <type_traits>

#include "lithe/host/library.h"
#include "lithe/host/registry.h"
#include "lithe/host/spec_error.h"
#include "lithe/sdk/bridge.h"
#include "lithe/sdk/detail/c_views.h"
#include "lithe/sdk/detail/proxy.h"
#include "lithe/testing/switches.h"

namespace fs = std::filesystem;
using namespace lithe;
using lithe::host::Registry;

namespace {

fs::path fixture_dir(const std::string& name) { return fs::path(LITHE_FIXTURE_DIR) / name; }

template <class F>
PluginError plugin_error(F&& f) {
  try {
    f();
  } catch (const PluginError& e) {
    return e;
  }
  FAIL("no PluginError");
  return PluginError("", "", LITHE_OK);
}

// A raw instance and never-raw handles: Registry offers no make_simulator_ref any more.
template <class R, class = void>
struct HasRawSimulatorRef : std::false_type {};
template <class R>
struct HasRawSimulatorRef<R, std::void_t<decltype(&R::make_simulator_ref)>> : std::true_type {};
static_assert(!HasRawSimulatorRef<Registry>::value,
              "a raw simulator handle would not keep its library loaded");

}  // namespace

TEST_CASE("an encoder whose dim() or has_sparse() throws fails create with its own message",
          "[bridge][errors]") {
  Registry reg;
  reg.scan({fixture_dir("throwing_encoder")});
  const PluginError dim = plugin_error([&] { reg.make_encoder("throwing_encoder", {}); });
  CHECK(dim.plugin() == "encoder 'throwing_encoder'");
  CHECK(dim.plugin_message() == "dim() failed on purpose: no model loaded");
  CHECK(dim.code() == LITHE_ERROR_RUNTIME);

  Params p;
  p.set("fail_in", std::string("capabilities"));
  const PluginError caps = plugin_error([&] { reg.make_encoder("throwing_encoder", p); });
  CHECK(caps.plugin_message() == "has_sparse() failed on purpose: not configured");
  CHECK(caps.code() == LITHE_ERROR_STATE);
}

TEST_CASE("a broken activity description is refused with the plugin's label and what is wrong",
          "[bridge][errors][abi]") {
  Registry reg;
  reg.scan({fixture_dir("broken_activity")});
  auto make = [&](const std::string& fault) {
    Params p;
    p.set("fault", fault);
    return reg.make_activity("broken_activity", p);
  };
  CHECK(make("none")->data().name == "broken");

  // Built with headers whose activity description is 16 bytes wider, under the right version.
  const PluginError size = plugin_error([&] { make("struct_size"); });
  CHECK(size.plugin() == "activity 'broken_activity'");
  CHECK_THAT(size.plugin_message(),
             Catch::Contains("activity description of " +
                             std::to_string(sizeof(lithe_activity_desc) + 16) + " bytes") &&
                 Catch::Contains(std::to_string(sizeof(lithe_activity_desc))) &&
                 Catch::Contains("rebuild it against this SDK"));
  CHECK(size.code() == LITHE_ERROR_INVALID_ARGUMENT);

  const PluginError goal = plugin_error([&] { make("trailing_goal_nodes"); });
  CHECK(goal.plugin_message() == "goal formula: 1 nodes after the root's subtree");
  CHECK(goal.code() == LITHE_ERROR_INVALID_ARGUMENT);

  // The plugin's own failure keeps its own message and status.
  const PluginError failed = plugin_error([&] { make("describe_fails"); });
  CHECK(failed.plugin_message() == "broken_activity: the data file is locked");
  CHECK(failed.code() == LITHE_ERROR_STATE);
}

TEST_CASE("the loader refuses an api table of another struct_size, naming both sizes",
          "[host][loader][abi]") {
  const fs::path lib = fixture_dir("bad_api_size") / "libbad_api_size.so";
  try {
    host::PluginLibrary::open(lib);
    FAIL("loaded an api table of the wrong size");
  } catch (const host::LoadError& e) {
    CHECK_THAT(std::string(e.what()),
               Catch::Contains(lib.string()) && Catch::Contains("api table") &&
                   Catch::Contains(std::to_string(sizeof(lithe_encoder_api))) &&
                   Catch::Contains("rebuild the plugin"));
  }
}

TEST_CASE("the bridge refuses C structs of any size but its own", "[bridge][abi]") {
  ActivityData a;
  a.name = "one";
  a.objects = {{"lamp.n.02_1", "lamp.n.02", "lamp_1", -1, 0}};
  a.goal = Formula::atom(Predicate::ToggledOn, 0);
  bridge::CActivity c(a);
  for (uint32_t size :
       {uint32_t(sizeof(lithe_activity_desc) - 8), uint32_t(sizeof(lithe_activity_desc) + 8)}) {
    lithe_activity_desc d = *c.get();
    d.struct_size = size;
    CHECK_THROWS_WITH(bridge::from_c(d), Catch::Contains("of " + std::to_string(size) + " bytes"));
  }
  CHECK(bridge::from_c(*c.get()).name == "one");

  bridge::CSpaces s;
  s.assign(testing::Switches().spaces());
  lithe_spaces wide = *s.get();
  wide.struct_size += 8;
  CHECK_THROWS_WITH(bridge::from_c(wide), Catch::Contains("spaces of"));
}

namespace {

// A C simulator that counts how often it is destroyed, and may fail spaces().
struct CountingSim {
  int destroyed = 0;
  bool fail_spaces = false;
};
lithe_simulator_api counting_api() {
  lithe_simulator_api a = bridge::simulator_api_base();
  a.destroy = [](lithe_simulator* s) { ++reinterpret_cast<CountingSim*>(s)->destroyed; };
  a.spaces = [](lithe_simulator* s, const lithe_spaces**, lithe_error_sink err) -> lithe_status {
    if (reinterpret_cast<CountingSim*>(s)->fail_spaces) {
      bridge::report(err, LITHE_ERROR_RUNTIME, "spaces are not ready: the scene failed to load");
      return LITHE_ERROR_RUNTIME;
    }
    return LITHE_ERROR_RUNTIME;  // no report: the proxy says so itself
  };
  return a;
}

}  // namespace

TEST_CASE("a proxy disposes of its handle exactly once, also when its constructor fails",
          "[bridge][ownership]") {
  static const lithe_simulator_api api = counting_api();
  CountingSim sim;
  sim.fail_spaces = true;
  lithe_simulator_ref ref{reinterpret_cast<lithe_simulator*>(&sim), &api};
  const PluginError e = plugin_error([&] {
    bridge::SimulatorProxy proxy(bridge::Owned<lithe_simulator_ref>::destroyed(ref),
                                 "simulator 'c'");
  });
  CHECK(e.plugin_message() == "spaces are not ready: the scene failed to load");
  CHECK(sim.destroyed == 1);

  sim = CountingSim{};
  const PluginError silent = plugin_error([&] {
    bridge::SimulatorProxy proxy(bridge::Owned<lithe_simulator_ref>::destroyed(ref),
                                 "simulator 'c'");
  });
  CHECK(silent.plugin_message() == "failed without saying why");
  CHECK(sim.destroyed == 1);

  // Handed back to its maker instead, and borrowed: never destroyed through the api.
  sim = CountingSim{};
  int released = 0;
  {
    auto owned = bridge::Owned<lithe_simulator_ref>::released(
        ref, [&](const lithe_simulator_ref& r) { released += r.self == ref.self ? 1 : 100; });
    auto moved = std::move(owned);  // a moved-from handle disposes of nothing
  }
  { auto view = bridge::Owned<lithe_simulator_ref>::borrowed(ref); }
  CHECK(released == 1);
  CHECK(sim.destroyed == 0);
}

namespace {

// A C learner that records the handles train() receives and, when asked, reports an episode
// summary of the wrong size.
struct SeenByLearner {
  lithe_simulator_ref sim{};
  lithe_encoder_ref enc{};
  bool wrong_summary_size = false;
};
SeenByLearner seen;

lithe_learner_api recording_learner_api() {
  lithe_learner_api a = bridge::learner_api_base();
  a.destroy = [](lithe_learner*) {};
  a.train = [](lithe_learner*, lithe_env_source envs, lithe_encoder_ref enc, lithe_budget,
               lithe_train_callbacks cb, lithe_error_sink err) -> lithe_status {
    seen.enc = enc;
    if (envs.make(envs.ctx, &seen.sim, err) != LITHE_OK) return LITHE_ERROR_RUNTIME;
    lithe_episode_summary s{};
    s.struct_size = sizeof(s) + (seen.wrong_summary_size ? 8 : 0);
    cb.on_episode(cb.ctx, &s);
    envs.release(envs.ctx, seen.sim);
    return LITHE_OK;
  };
  return a;
}

struct OneSim : EnvSource {
  std::function<std::unique_ptr<Simulator>()> f;
  std::unique_ptr<Simulator> make() override { return f(); }
};

struct CountEpisodes : TrainCallbacks {
  int episodes = 0;
  bool on_episode(const EpisodeSummary&) override { return ++episodes < 100; }
};

}  // namespace

TEST_CASE("proxies pass their own C handle to a learner, host objects go as wrappers",
          "[bridge][ownership]") {
  static const lithe_learner_api api = recording_learner_api();
  static const lithe_simulator_api sim_api = bridge::simulator_api_base();
  int dummy = 0;
  bridge::LearnerProxy learner(
      bridge::Owned<bridge::LearnerRef>::borrowed({reinterpret_cast<lithe_learner*>(&dummy), &api}),
      "learner 'recording'");

  Registry reg;
  reg.scan({LITHE_PLUGIN_DIR});
  Params uncached;
  uncached.set("cache_size", int64_t{0});
  auto encoder_proxy = reg.make_encoder("hashing", uncached);
  REQUIRE(encoder_proxy->plugin_handle().self != nullptr);

  // A proxy for a simulator (here over an in-process handle): its own handle goes through.
  lithe_simulator_ref own{bridge::wrap_simulator(new testing::Switches(), true), &sim_api};
  OneSim proxies;
  proxies.f = [&] {
    return std::make_unique<bridge::SimulatorProxy>(
        bridge::Owned<lithe_simulator_ref>::destroyed(own), "simulator 'switches'");
  };
  CountEpisodes cb;
  seen = {};
  learner.train(proxies, *encoder_proxy, {}, cb);
  CHECK(seen.sim.self == own.self);
  CHECK(seen.enc.self == encoder_proxy->plugin_handle().self);
  CHECK(cb.episodes == 1);

  // A host simulator and a host encoder (the cache wrapper) have no handle: they are wrapped.
  OneSim host;
  host.f = [] { return std::make_unique<testing::Switches>(); };
  auto cached = reg.make_encoder("hashing", {});
  CHECK(cached->plugin_handle().self == nullptr);
  seen = {};
  learner.train(host, *cached, {}, cb);
  CHECK(seen.sim.self != nullptr);
  CHECK(seen.sim.api != nullptr);
  CHECK(seen.enc.self != nullptr);
  CHECK(seen.enc.self != encoder_proxy->plugin_handle().self);

  // A summary of another size is refused once train() has returned, naming both sizes.
  seen = {};
  seen.wrong_summary_size = true;
  CHECK_THROWS_WITH(learner.train(host, *cached, {}, cb),
                    Catch::Contains("episode summary of " +
                                    std::to_string(sizeof(lithe_episode_summary) + 8) + " bytes"));
}
