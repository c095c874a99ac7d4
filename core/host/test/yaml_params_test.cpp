// YAML -> typed parameters: strict reading, and errors that point at file, line and key.
#include <catch2/catch.hpp>
#include <cmath>

#include "lithe/host/yaml_params.h"
#include "lithe/sdk/error.h"
#include "lithe/sdk/params.h"
#include "lithe/sdk/suggest.h"

using namespace lithe;
using lithe::host::SpecError;

namespace {

const std::vector<ParamSpec> kSpecs = {
    param_bool("use_mask", false, "mask"),
    param_int("n_steps", 2048, "steps", 1),
    param_float("learning_rate", 3e-4, "lr", 0.0),
    param_string("mode", "option0", "how to count", {"option0", "best"}),
    param_int_list("net_arch", {64, 64}, "layers", 1),
    param_float_list("weights", {}, "weights"),
    param_string_list("folders", {}, "folders"),
};

Params read(const std::string& yaml) {
  auto doc = host::load_yaml_string(yaml, "spec.yaml");
  return host::params_from_yaml(doc, doc.root["learner"], "learner", kSpecs, "learner 'ppo'");
}

std::string error_of(const std::string& yaml) {
  try {
    read(yaml);
  } catch (const SpecError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("yaml params: well-typed values are read", "[host][yaml]") {
  Params p = read(
      "learner:\n"
      "  name: ppo\n"
      "  use_mask: true\n"
      "  n_steps: 512\n"
      "  learning_rate: 1e-4\n"
      "  mode: best\n"
      "  net_arch: [256, 256]\n"
      "  weights: [1, 0.5]\n"
      "  folders: [a, \"b c\"]\n");
  CHECK(p.get_bool("use_mask"));
  CHECK(p.get_int("n_steps") == 512);
  CHECK(p.get_float("learning_rate") == Approx(1e-4));
  CHECK(p.get_string("mode") == "best");
  CHECK(p.get_int_list("net_arch") == std::vector<int64_t>{256, 256});
  CHECK(p.get_float_list("weights") == std::vector<double>{1.0, 0.5});
  CHECK(p.get_string_list("folders") == std::vector<std::string>{"a", "b c"});
  CHECK_FALSE(p.has("name"));  // belongs to the caller
}

TEST_CASE("yaml params: an integer literal is accepted for a float", "[host][yaml]") {
  CHECK(read("learner:\n  learning_rate: 1\n").get_float("learning_rate") == 1.0);
}

TEST_CASE("yaml params: YAML traps are errors with file, line and key", "[host][yaml]") {
  CHECK(error_of("learner:\n  learning_rate: \"1e-4\"\n") ==
        "spec.yaml:2:18: learner.learning_rate: expected a float, got the quoted string "
        "\"1e-4\"; remove the quotes");
  CHECK(error_of("learner:\n  use_mask: no\n") ==
        "spec.yaml:2:13: learner.use_mask: 'no' is not a boolean here (YAML 1.1 spelling); "
        "write true or false");
  CHECK_THAT(error_of("learner:\n  use_mask: 1\n"), Catch::Contains("expected a bool"));
  CHECK_THAT(error_of("learner:\n  n_steps: 3.0\n"),
             Catch::Contains("spec.yaml:2:12: learner.n_steps: expected an int, got 3.0"));
  CHECK_THAT(error_of("learner:\n  n_steps: '12'\n"), Catch::Contains("remove the quotes"));
}

TEST_CASE("yaml params: unknown keys get a did-you-mean and the valid names", "[host][yaml]") {
  CHECK(error_of("learner:\n  name: ppo\n  n_step: 5\n") ==
        "spec.yaml:3:3: learner.n_step: unknown parameter of learner 'ppo'; did you mean "
        "'n_steps'? Valid parameters: use_mask, n_steps, learning_rate, mode, net_arch, weights, "
        "folders");
}

TEST_CASE("yaml params: bounds, choices and shapes", "[host][yaml]") {
  CHECK_THAT(
      error_of("learner:\n  mode: worst\n"),
      Catch::Contains("learner.mode: parameter 'mode' = \"worst\" is not one of: option0, best"));
  CHECK_THAT(error_of("learner:\n  n_steps: 0\n"), Catch::Contains("out of range [1, inf]"));
  CHECK_THAT(error_of("learner:\n  net_arch: 64\n"),
             Catch::Contains("expected a list of int like [1, 2], got a scalar"));
  CHECK_THAT(error_of("learner:\n  net_arch: [64, x]\n"),
             Catch::Contains("learner.net_arch[1]: expected an int, got x"));
  CHECK_THAT(error_of("learner:\n  n_steps: [1]\n"),
             Catch::Contains("expected an int, got a list"));
  CHECK_THAT(error_of("learner:\n  n_steps:\n"), Catch::Contains("missing value"));
  CHECK_THAT(error_of("learner: [1, 2]\n"), Catch::Contains("learner: expected a mapping"));
}

TEST_CASE("yaml params: syntax errors point at the line", "[host][yaml]") {
  try {
    host::load_yaml_string("learner:\n  a: [1, 2\n", "bad.yaml");
    FAIL("no syntax error");
  } catch (const SpecError& e) {
    CHECK_THAT(std::string(e.what()),
               Catch::StartsWith("bad.yaml:") && Catch::Contains("YAML syntax error"));
  }
}

TEST_CASE("yaml params: non-finite floats only where a parameter allows them", "[host][yaml]") {
  CHECK_THAT(error_of("learner:\n  learning_rate: .inf\n"),
             Catch::Contains("expected a finite float, got .inf"));
  CHECK_THAT(error_of("learner:\n  weights: [1, .nan]\n"),
             Catch::Contains("weights[1]") && Catch::Contains("expected a finite float"));
  ParamSpec bound = param_float("bound", 1.0, "an upper bound; .inf for none");
  bound.allow_nonfinite = true;
  ParamSpec levels = param_float_list("levels", {}, "levels");
  levels.allow_nonfinite = true;
  auto doc = host::load_yaml_string("x:\n  bound: .inf\n  levels: [-.inf, .nan, 2]\n", "s.yaml");
  const Params p = host::params_from_yaml(doc, doc.root["x"], "x", {bound, levels}, "x");
  CHECK(std::isinf(p.get_float("bound")));
  CHECK(p.get_float("bound") > 0);
  const auto l = p.get_float_list("levels");
  REQUIRE(l.size() == 3);
  CHECK((std::isinf(l[0]) && l[0] < 0));
  CHECK(std::isnan(l[1]));
  CHECK(l[2] == 2.0);
}

// The same check on values that did not come from YAML (a plugin's own parameters, a learner's
// init_from options): lithe::Params::checked, in the SDK.
std::string checked_error(const Params& given) {
  try {
    Params::checked(kSpecs, given, "learner 'ppo'");
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "";
}

TEST_CASE("Params::checked: names, values and defaults in one check", "[host][params]") {
  const Params none = Params::checked(kSpecs, {}, "learner 'ppo'");
  CHECK(none == Params::with_defaults(kSpecs));
  Params given;
  given.set("n_steps", int64_t{4});
  const Params full = Params::checked(kSpecs, given, "learner 'ppo'");
  CHECK(full.get_int("n_steps") == 4);
  CHECK(full.get_string("mode") == "option0");
  CHECK(full.size() == kSpecs.size());

  Params typo;
  typo.set("n_step", int64_t{4});
  CHECK(checked_error(typo) ==
        "unknown parameter 'n_step' for learner 'ppo'; did you mean 'n_steps'? Valid parameters: "
        "use_mask, n_steps, learning_rate, mode, net_arch, weights, folders");
  Params stranger;
  stranger.set("zzz", true);
  CHECK(checked_error(stranger) ==
        "unknown parameter 'zzz' for learner 'ppo'. Valid parameters: use_mask, n_steps, "
        "learning_rate, mode, net_arch, weights, folders");
  Params wrong_type;
  wrong_type.set("n_steps", std::string("four"));
  CHECK_THAT(checked_error(wrong_type),
             Catch::StartsWith("learner 'ppo': ") && Catch::Contains("'n_steps'"));
  Params out_of_range;
  out_of_range.set("n_steps", int64_t{0});
  CHECK_THAT(checked_error(out_of_range),
             Catch::StartsWith("learner 'ppo': ") && Catch::Contains("out of range"));
  Params not_a_choice;
  not_a_choice.set("mode", std::string("bset"));
  CHECK_THAT(checked_error(not_a_choice),
             Catch::StartsWith("learner 'ppo': ") && Catch::Contains("option0"));
}

TEST_CASE("did_you_mean: typos and prefixes, nothing for a stranger", "[host][params]") {
  const std::vector<std::string> names = {"symbolic", "simbody", "proxy"};
  CHECK(did_you_mean("simbo", names) == "simbody");
  CHECK(did_you_mean("Symbolik", names) == "symbolic");
  CHECK(did_you_mean("physics", names).empty());
  CHECK(did_you_mean_clause("proxi", names) == "; did you mean 'proxy'?");
  CHECK(did_you_mean_clause("physics", names).empty());
  CHECK(join({}) == "none");
  CHECK(join(names, " | ") == "symbolic | simbody | proxy");
}
