// The loader refuses broken plugins with messages that say which check failed, and keeps a
// library loaded for as long as an instance from it lives.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "lithe/host/library.h"
#include "lithe/host/registry.h"
#include "lithe/host/spec_error.h"

namespace fs = std::filesystem;
using lithe::host::LoadError;
using lithe::host::PluginLibrary;
using lithe::host::Registry;

namespace {

fs::path fixture(const std::string& name) {
  return fs::path(LITHE_FIXTURE_DIR) / name / ("lib" + name + ".so");
}

std::string refusal(const fs::path& path) {
  try {
    PluginLibrary::open(path);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "";
}

bool mapped(const fs::path& path) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  const std::string needle = fs::canonical(path).string();
  while (std::getline(maps, line))
    if (line.find(needle) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("loader refuses a plugin built against another SDK ABI version", "[host][loader]") {
  std::string msg = refusal(fixture("bad_abi_version"));
  CHECK_THAT(msg, Catch::Contains("libbad_abi_version.so"));
  CHECK_THAT(msg, Catch::Contains("ABI version 999"));
  CHECK_THAT(msg,
             Catch::Contains("this lithe has version " + std::to_string(LITHE_SDK_ABI_VERSION)));
}

TEST_CASE("loader refuses a descriptor of the wrong size", "[host][loader]") {
  std::string msg = refusal(fixture("bad_descriptor_size"));
  CHECK_THAT(msg, Catch::Contains("descriptor size/alignment"));
  CHECK_THAT(msg, Catch::Contains(std::to_string(sizeof(lithe_plugin_descriptor) + 8)));
}

TEST_CASE("loader refuses an unknown plugin kind and lists the valid ones", "[host][loader]") {
  std::string msg = refusal(fixture("bad_kind"));
  CHECK_THAT(msg, Catch::Contains("unknown plugin kind 42"));
  CHECK_THAT(msg, Catch::Contains("1 (simulator)"));
  CHECK_THAT(msg, Catch::Contains("4 (learner)"));
}

TEST_CASE("loader refuses a library without the entry point, without loading it",
          "[host][loader]") {
  fs::path lib = fixture("no_entry");
  std::string msg = refusal(lib);
  CHECK_THAT(msg, Catch::Contains("does not export lithe_plugin_entry"));
  CHECK_FALSE(mapped(lib));  // read from the ELF file, never dlopen'ed
}

TEST_CASE("loader refuses a plugin whose info() throws", "[host][loader]") {
  CHECK_THAT(refusal(fixture("null_descriptor")), Catch::Contains("returned no descriptor"));
}

TEST_CASE("loader refuses files that are not libraries", "[host][loader]") {
  fs::path tmp = fs::temp_directory_path() / "lithe_loader_test_garbage.so";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << "\x7f"
           "ELF but not really, just some garbage bytes";
  }
  CHECK_THAT(refusal(tmp), Catch::Contains("not a shared library"));
  CHECK_THAT(refusal(tmp.string() + ".missing"), Catch::Contains("no such file"));
  fs::remove(tmp);
}

TEST_CASE("registry refuses a duplicate short name and names both libraries", "[host][loader]") {
  Registry reg;
  try {
    reg.scan({fs::path(LITHE_FIXTURE_DIR) / "twins"});
    FAIL("no error for a duplicate");
  } catch (const LoadError& e) {
    std::string msg = e.what();
    CHECK_THAT(msg, Catch::Contains("libtwin_a.so"));
    CHECK_THAT(msg, Catch::Contains("libtwin_b.so"));
    CHECK_THAT(msg, Catch::Contains("duplicate encoder 'twin'"));
  }
}

TEST_CASE("registry records broken libraries as problems and keeps loading the rest",
          "[host][loader]") {
  Registry reg;
  reg.scan({fixture("bad_kind").parent_path(), fixture("throwing_factory").parent_path(),
            LITHE_PLUGIN_DIR});
  REQUIRE(reg.problems().size() == 1);
  CHECK_THAT(reg.problems()[0].message, Catch::Contains("unknown plugin kind"));
  CHECK(reg.find(lithe::Kind::Encoder, "throwing_factory") != nullptr);
  CHECK(reg.find(lithe::Kind::Encoder, "hashing") != nullptr);
}

TEST_CASE("a factory that throws is reported with the plugin's own message", "[host][loader]") {
  Registry reg;
  reg.scan({fixture("throwing_factory").parent_path()});
  try {
    reg.make_encoder("throwing_factory", {});
    FAIL("no error from a throwing factory");
  } catch (const lithe::PluginError& e) {
    CHECK(e.code() == LITHE_ERROR_INVALID_ARGUMENT);
    CHECK_THAT(std::string(e.what()), Catch::Contains("encoder 'throwing_factory'"));
    CHECK_THAT(std::string(e.what()), Catch::Contains("refuses to be created"));
  }
  // A non-lithe exception thrown later by the same plugin arrives as a runtime failure.
  lithe::Params p;
  p.set("fail_in_constructor", false);
  auto enc = reg.make_encoder("throwing_factory", p);
  try {
    enc->encode_one("text");
    FAIL("no error from a throwing encode");
  } catch (const lithe::PluginError& e) {
    CHECK(e.code() == LITHE_ERROR_RUNTIME);
    CHECK_THAT(std::string(e.what()), Catch::Contains("exploded on purpose"));
  }
}

TEST_CASE("an unknown name lists the available plugins with a did-you-mean", "[host][loader]") {
  Registry reg;
  reg.scan({LITHE_PLUGIN_DIR});
  try {
    reg.make_encoder("hashin", {});
    FAIL("no error for an unknown name");
  } catch (const lithe::host::UnknownPlugin& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("unknown encoder 'hashin'"));
    CHECK_THAT(std::string(e.what()), Catch::Contains("did you mean 'hashing'?"));
    CHECK_THAT(std::string(e.what()), Catch::Contains("--plugin-path FOLDER, plugin_path: in"));
  }
  try {
    reg.make_learner("hashing", {});
    FAIL("no error for a name of another kind");
  } catch (const lithe::host::UnknownPlugin& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("is the encoder 'hashing'"));
  }
}

TEST_CASE("a plugin instance outliving its registry stays valid, and the library unloads after",
          "[host][loader]") {
  fs::path lib = fs::path(LITHE_PLUGIN_DIR) / "liblithe_encoder_hashing.so";
  std::unique_ptr<lithe::Encoder> enc;
  {
    Registry reg;
    reg.scan({LITHE_PLUGIN_DIR});
    enc = reg.make_encoder("hashing", {});
    REQUIRE(mapped(lib));
  }  // the registry and its handles are gone; the instance keeps the library loaded
  REQUIRE(mapped(lib));
  auto v = enc->encode_one("bowl_1 is inside cabinet_1");
  CHECK(v.size() == 512);
  enc.reset();
  CHECK_FALSE(mapped(lib));
}

TEST_CASE("a simulator outliving its registry runs, trains a learner, then unloads its library",
          "[host][loader][lifetime]") {
  const fs::path lib = fixture("switches");
  const fs::path random_lib = fs::path(LITHE_PLUGIN_DIR) / "liblithe_learner_random.so";
  std::unique_ptr<lithe::Simulator> sim;
  std::unique_ptr<lithe::Learner> learner;
  std::unique_ptr<lithe::Encoder> encoder;
  {
    Registry reg;
    reg.scan({fixture("switches").parent_path(), LITHE_PLUGIN_DIR});
    sim = reg.make_simulator("switches", {}, lithe::ActivityData{});
    learner = reg.make_learner("random", {});
    encoder = reg.make_encoder("hashing", {});
  }  // the registry is unloaded; the instances keep their libraries mapped
  REQUIRE(mapped(lib));
  const lithe::StepResult& first = sim->reset(7, {}, lithe::kObsAll);
  CHECK_FALSE(first.observation.state_text.empty());
  sim->step({0, 0}, lithe::kObsAll);

  // The learner plugin gets the live simulator's own handle, from a library no registry holds.
  struct Handover : lithe::EnvSource {
    std::unique_ptr<lithe::Simulator> next;
    std::unique_ptr<lithe::Simulator> make() override {
      if (!next) throw lithe::StateError("this source has one simulator");
      return std::move(next);
    }
  };
  Handover envs;
  envs.next = std::move(sim);
  struct CountEpisodes : lithe::TrainCallbacks {
    int episodes = 0;
    bool on_episode(const lithe::EpisodeSummary&) override { return ++episodes < 100; }
  } cb;
  learner->train(envs, *encoder, lithe::Budget{0, 3}, cb);
  CHECK(cb.episodes == 3);

  learner.reset();
  encoder.reset();
  CHECK_FALSE(mapped(lib));  // its last instance died with train()'s env source
  CHECK_FALSE(mapped(random_lib));
}

TEST_CASE("plugin parameters are checked against the specification", "[host][params]") {
  Registry reg;
  reg.scan({LITHE_PLUGIN_DIR});
  lithe::Params p;
  p.set("dimm", int64_t{3});
  CHECK_THROWS_WITH(reg.make_encoder("hashing", p),
                    Catch::Contains("unknown parameter 'dimm'") &&
                        Catch::Contains("did you mean 'dim'?") &&
                        Catch::Contains("Valid parameters: dim, ngrams"));
  lithe::Params wrong;
  wrong.set("dim", 3.5);
  CHECK_THROWS_WITH(reg.make_encoder("hashing", wrong),
                    Catch::Contains("'dim' must be an int, got float 3.5"));
  lithe::Params range;
  range.set("ngrams", int64_t{7});
  CHECK_THROWS_WITH(reg.make_encoder("hashing", range), Catch::Contains("out of range [1, 3]"));
}
