// lithe run --trace: every step a learner takes, in steps.csv, without changing what it learns.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "run_lithe.h"

using lithe::test::read_file;
using lithe::test::run_lithe;
namespace fs = std::filesystem;

namespace {

std::vector<std::vector<std::string>> read_csv(const fs::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> row;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) row.push_back(cell);
    if (!line.empty() && line.back() == ',') row.emplace_back();
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST_CASE("lithe run --trace writes each step and changes no result", "[cli][study][trace]") {
  const fs::path dir = fs::temp_directory_path() / "lithe_trace_cli";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path spec = dir / "spec.yaml";
  std::ofstream(spec) << "lithe: 1\nname: traced\nactivities: [cleaning_microwave_oven]\n"
                         "simulator: {name: symbolic}\nencoder: {name: hashing, dim: 64}\n"
                         "learner: {name: ppo, n_steps: 64, batch_size: 32, n_epochs: 2}\n"
                         "train: {episodes: 12, runs: 1}\n";
  const auto plain = run_lithe("-q run " + spec.string() + " --out " + (dir / "plain").string());
  const auto traced =
      run_lithe("-q run " + spec.string() + " --out " + (dir / "traced").string() + " --trace");
  REQUIRE(plain.exit_code == 0);
  REQUIRE(traced.exit_code == 0);
  const fs::path run = fs::path("runs") / "cleaning_microwave_oven" / "run_0";
  CHECK_FALSE(fs::exists(dir / "plain" / run / "steps.csv"));
  // The learner saw what it asked for: the same episodes, the same policy, the same results.
  for (const char* file : {"episodes.csv", "policy"})
    CHECK(read_file(dir / "plain" / run / file) == read_file(dir / "traced" / run / file));
  auto result = [&](const char* out) {  // but its wall time
    auto j = nlohmann::json::parse(read_file(dir / out / run / "result.json"));
    j.erase("wall_seconds");
    return j;
  };
  CHECK(result("plain") == result("traced"));
  CHECK(read_file(dir / "plain" / "results.json") == read_file(dir / "traced" / "results.json"));

  const auto steps = read_csv(dir / "traced" / run / "steps.csv");
  const auto episodes = read_csv(dir / "traced" / run / "episodes.csv");
  REQUIRE(steps.size() > 1);
  CHECK(steps[0] == std::vector<std::string>{"env", "episode", "step", "primitive", "object",
                                             "executable", "succeeded", "reward",
                                             "subgoals_satisfied", "subgoals_total", "terminated",
                                             "truncated", "changes"});
  // Per episode, the steps add up to episodes.csv's row: length, reward, invalid actions.
  std::map<int, int> length, invalid;
  std::map<int, double> reward;
  int last_subgoals = 0;
  for (size_t i = 1; i < steps.size(); ++i) {
    const auto& s = steps[i];
    REQUIRE(s.size() == 13);
    const int e = std::stoi(s[1]);
    ++length[e];
    CHECK(std::stoi(s[2]) == length[e]);
    invalid[e] += s[5] == "0";
    reward[e] += std::stod(s[7]);
    if (s[5] == "0") CHECK(s[12].empty());  // nothing changes
    // A subgoal gained is a stain or the dust gone, and the trace names it.
    const int subgoals = length[e] == 1 ? 0 : last_subgoals;
    if (std::stoi(s[8]) > subgoals)
      CHECK((s[12].find("-dusty(microwave_1)") != std::string::npos ||
             s[12].find("-stained(microwave_1)") != std::string::npos));
    last_subgoals = std::stoi(s[8]);
  }
  REQUIRE(episodes.size() == 13);
  for (size_t k = 1; k < episodes.size(); ++k) {
    const int e = std::stoi(episodes[k][0]);
    INFO("episode " << e);
    CHECK(length[e] == std::stoi(episodes[k][3]));
    CHECK(invalid[e] == std::stoi(episodes[k][6]));
    CHECK(reward[e] == Approx(std::stod(episodes[k][2])).margin(1e-6));
  }
}
