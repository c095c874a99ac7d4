// Parity with upstream bddl 1.0.1 on all 100 BEHAVIOR-100 activities: the fixture
// oracle_ground_options.jsonl beside this file holds what bddl computes; lithe must give the same
// values key by key, through the library and through the real `lithe activities` binary.
#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>

#include "helpers.h"
#include "lithe/activity/catalog.h"
#include "lithe/activity/summary.h"

using nlohmann::json;
namespace act = lithe::activity;

namespace {

const char* const kOracleFile = LITHE_SOURCE_DIR "/core/activity/test/oracle_ground_options.jsonl";

const char* const kKeys[] = {"activity",
                             "problem_file",
                             "problem_name",
                             "n_objects",
                             "n_categories",
                             "n_init",
                             "n_goal_conjuncts",
                             "n_options",
                             "option_sizes",
                             "goal_satisfied_at_init",
                             "option0_satisfied_at_init",
                             "options"};

std::vector<json> oracle() {
  std::ifstream in(kOracleFile);
  std::vector<json> out;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(json::parse(line));
  return out;
}

// Every key of the fixture equal; the options compared literal by literal for a readable diff.
void require_same(const json& got, const json& want) {
  const std::string name = want.at("activity");
  INFO("activity " << name);
  for (const char* key : kKeys) {
    INFO("key " << key);
    REQUIRE(got.contains(key));
    if (std::string(key) == "options") {
      REQUIRE(got[key].size() == want[key].size());
      for (size_t i = 0; i < want[key].size(); ++i) {
        INFO("option " << i);
        REQUIRE(got[key][i] == want[key][i]);
      }
    } else {
      REQUIRE(got[key] == want[key]);
    }
  }
}

std::string run(const std::string& command, int& status) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  char buf[65536];
  for (size_t n; (n = fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
  status = pclose(pipe);
  return out;
}

std::string lithe_binary() { return std::string(LITHE_BINARY_DIR) + "/bin/lithe"; }

}  // namespace

TEST_CASE("parity: the library computes what upstream bddl computes, on all 100 activities",
          "[activity][parity]") {
  const auto want = oracle();
  REQUIRE(want.size() == 100);
  const auto files = act::find_bddl_files({lithe::test::behavior100("activities")});
  REQUIRE(files.size() == want.size());
  for (size_t i = 0; i < files.size(); ++i) {
    REQUIRE(files[i].activity == want[i].at("activity"));  // both sorted by name
    lithe::ActivityData a = act::load_problem(files[i].file);
    act::complete_activity(a, nullptr);
    require_same(json::parse(act::to_json_line(act::summarize(a))), want[i]);
  }
}

TEST_CASE("parity: `lithe activities --bddl DIR --jsonl` prints the fixture, line by line",
          "[activity][parity][cli]") {
  int status = 0;
  const std::string out = run(
      lithe_binary() + " activities --bddl " + lithe::test::behavior100("activities") + " --jsonl",
      status);
  REQUIRE(status == 0);
  const auto want = oracle();
  std::vector<json> got;
  size_t start = 0;
  for (size_t end; (end = out.find('\n', start)) != std::string::npos; start = end + 1)
    got.push_back(json::parse(out.substr(start, end - start)));
  REQUIRE(got.size() == want.size());
  for (size_t i = 0; i < want.size(); ++i) require_same(got[i], want[i]);
  // Beyond equal values: the fixture's very bytes (keys in its order, spaced like Python's
  // json.dumps), as docs/bddl.md states.
  std::ifstream in(kOracleFile, std::ios::binary);
  const std::string fixture{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  REQUIRE(out == fixture);
}

TEST_CASE("cli: activity show prints the three texts and unknown names exit with 2",
          "[activity][cli]") {
  int status = 0;
  const std::string out =
      run(lithe_binary() + " activity show cleaning_kitchen_cupboard 2>&1", status);
  REQUIRE(status == 0);
  REQUIRE_THAT(out, Catch::Contains("For every cabinet, the following is NOT true: the cabinet "
                                    "is dusty."));
  REQUIRE_THAT(out, Catch::Contains("initial-state text:\n  cabinet_1 is dusty."));
  REQUIRE_THAT(out, Catch::Contains("ground goal options (2):"));
  run(lithe_binary() + " activity show cleaning_kitchen_cupbord 2>&1", status);
  REQUIRE(WEXITSTATUS(status) == 2);
  const std::string listed =
      run(lithe_binary() + " activities --activity storing_food --activity collect_misplaced_items",
          status);
  REQUIRE(status == 0);
  REQUIRE_THAT(listed,
               Catch::Contains("collect_misplaced_items") && Catch::Contains("storing_food"));
  REQUIRE(listed.find("collect_misplaced_items") < listed.find("storing_food"));
  const std::string bad =
      run(lithe_binary() + " activities --bddl " + std::string(LITHE_SOURCE_DIR) +
              "/core/activity/test/malformed 2>&1",
          status);
  REQUIRE(WEXITSTATUS(status) == 2);
  REQUIRE_THAT(bad, Catch::Contains("unbalanced_open"));
  // A valid goal over the cap is a run failure, and the plugins get the command's cap.
  const std::string capped =
      run(lithe_binary() + " activities --activity sorting_mail --option-cap 100 2>&1", status);
  REQUIRE(WEXITSTATUS(status) == 1);
  REQUIRE_THAT(capped, Catch::Contains("has 400 ground goal options, above lithe's cap of 100"));
}
