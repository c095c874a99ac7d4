// lithe::ParamTable (sdk/param_table.h): one declaration gives the specs and the typed config.
#include <catch2/catch.hpp>

#include "lithe/sdk/error.h"
#include "lithe/sdk/param_table.h"

using namespace lithe;

namespace {

enum class Mode { Fast, Exact };

struct Inner {
  double accuracy = 0;
  int tries = 0;
};

struct Settings {
  Inner inner;  // filled through its members
  double rate = 0;
  int32_t width = 0;  // from an int parameter
  uint64_t seed = 0;  // from an int parameter
  std::vector<int32_t> widths;
  bool flag = false;
  Mode mode = Mode::Fast;
  std::string name;
  int twice = 0;  // read by a function
};

ParamTable<Settings> table() {
  ParamTable<Settings> t;
  t.add(param_float("rate", 0.5, "a rate", 0, 1), &Settings::rate);
  t.add(param_int("width", 3, "a width", 1), &Settings::width);
  t.add(param_int("seed", 7, "a seed", 0), &Settings::seed);
  t.add(param_int_list("widths", {64, 32}, "widths", 1), &Settings::widths);
  t.add(param_bool("flag", true, "a flag"), &Settings::flag);
  t.add(param_string("mode", "exact", "a mode", {"fast", "exact"}), &Settings::mode,
        {Mode::Fast, Mode::Exact});
  t.add(param_string("name", "x", "a name"), &Settings::name);
  t.add(param_int("twice", 2, "doubled"), [](Settings& s, const ParamValue& v) {
    s.twice = 2 * static_cast<int>(std::get<int64_t>(v));
  });
  return t;
}

}  // namespace

TEST_CASE("ParamTable: the specs in declaration order, the config read from them", "[params]") {
  const ParamTable<Settings> t = table();
  std::vector<std::string> names;
  for (const auto& s : t.specs()) names.push_back(s.name);
  CHECK(names == std::vector<std::string>{"rate", "width", "seed", "widths", "flag", "mode", "name",
                                          "twice"});
  const Settings d = t.read(Params::with_defaults(t.specs()));
  CHECK(d.rate == 0.5);
  CHECK(d.width == 3);
  CHECK(d.seed == 7);
  CHECK(d.widths == std::vector<int32_t>{64, 32});
  CHECK(d.flag);
  CHECK(d.mode == Mode::Exact);
  CHECK(d.name == "x");
  CHECK(d.twice == 4);
  Params given;
  given.set("mode", std::string("fast"));
  given.set("width", int64_t{9});
  given.set("widths", std::vector<int64_t>{5});
  const Settings s = t.read(Params::checked(t.specs(), given, "test"));
  CHECK(s.mode == Mode::Fast);
  CHECK(s.width == 9);
  CHECK(s.widths == std::vector<int32_t>{5});
}

TEST_CASE("ParamTable: a spec bound to a member of another type is refused when declared",
          "[params]") {
  ParamTable<Settings> t;
  CHECK_THROWS_WITH(t.add(param_string("rate", "0.5", "a rate"), &Settings::rate),
                    Catch::Contains("'rate'"));
  CHECK_THROWS_WITH(t.add(param_string("mode", "fast", "a mode", {"fast", "exact"}),
                          &Settings::mode, {Mode::Fast}),
                    Catch::Contains("one value per choice"));
}

TEST_CASE("ParamTable: a parameter fills a member of a member", "[params]") {
  ParamTable<Settings> t;
  t.add(param_float("accuracy", 0.01, "accuracy", 1e-6, 1), &Settings::inner, &Inner::accuracy);
  t.add(param_int("tries", 20, "tries", 1), &Settings::inner, &Inner::tries);
  t.add(param_float("rate", 0.5, "a rate", 0, 1), &Settings::rate);
  const Settings d = t.read(Params::with_defaults(t.specs()));
  CHECK(d.inner.accuracy == 0.01);
  CHECK(d.inner.tries == 20);
  CHECK(d.rate == 0.5);
  Params given;
  given.set("tries", int64_t{3});
  given.set("accuracy", 0.5);
  const Settings s = t.read(Params::checked(t.specs(), given, "test"));
  CHECK(s.inner.tries == 3);
  CHECK(s.inner.accuracy == 0.5);
  CHECK_THROWS_WITH(t.add(param_string("bad", "x", "a string"), &Settings::inner, &Inner::tries),
                    Catch::Contains("'bad'"));
}
