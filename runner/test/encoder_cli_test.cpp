// lithe encode, lithe similarity and lithe bench encoder, run as a user runs them.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "run_lithe.h"

using lithe::test::run_lithe;

TEST_CASE("lithe encode prints one JSON line a text", "[cli][encoder]") {
  const auto r = run_lithe("encode --encoder hashing --param dim=8 cup 'bowl_1 is open'");
  REQUIRE(r.exit_code == 0);
  std::istringstream lines(r.out);
  std::string line;
  std::vector<nlohmann::json> rows;
  while (std::getline(lines, line)) rows.push_back(nlohmann::json::parse(line));
  REQUIRE(rows.size() == 2);
  CHECK(rows[1]["text"] == "bowl_1 is open");
  CHECK(rows[0]["vector"].size() == 8);
  CHECK(rows[0]["vector"] != rows[1]["vector"]);
  const auto bad = run_lithe("encode --encoder hashing --param dims=8 cup");
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("did you mean 'dim'?"));
  CHECK(run_lithe("encode --encoder hashing").exit_code == 2);
}

TEST_CASE("lithe similarity gives a symmetric matrix with ones on the diagonal", "[cli][encoder]") {
  for (const char* encoder : {"hashing", "wordnet"}) {
    INFO(encoder);
    const auto r = run_lithe(std::string("similarity --json --encoder ") + encoder);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    REQUIRE(j["activities"].size() == 7);
    CHECK(j["activities"][0] == "storing_food");
    const auto& m = j["matrix"];
    for (size_t a = 0; a < 7; ++a) {
      CHECK(std::fabs(m[a][a].get<double>() - 1.0) < 1e-5);
      for (size_t b = 0; b < 7; ++b) {
        CHECK(std::fabs(m[a][b].get<double>() - m[b][a].get<double>()) < 1e-9);
        CHECK(m[a][b].get<double>() < 1.0 + 1e-5);
      }
    }
  }
  const auto two = run_lithe(
      "similarity --encoder hashing --activity storing_food --activity locking_every_window");
  CHECK(two.exit_code == 0);
  CHECK_THAT(two.out, Catch::Contains("[2] locking_every_window"));
  CHECK(run_lithe("similarity --activity no_such_activity").exit_code == 2);
}

TEST_CASE("lithe bench encoder runs no reference and fetches nothing unless asked",
          "[cli][encoder][bench]") {
  // The tools' folder does not exist: any Python or npm step would fail the command.
  const std::string bench = std::string("bench encoder --encoder bert --param checkpoint=") +
                            BERT_FIXTURES + "/tiny_bert --texts 3 --batch 2 --no-cache " +
                            "--tools /nonexistent/lithe_tools";
  const auto r = run_lithe(bench);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["runs"].size() == 1);
  CHECK(j["runs"][0]["batch"] == 2);
  CHECK(j["runs"][0]["texts_per_second"].get<double>() > 0);
  CHECK_FALSE(j["runs"][0].contains("torch"));
  CHECK_FALSE(j["runs"][0].contains("onnxruntime"));
  CHECK_FALSE(j.contains("gemm_peak"));  // measured beside a reference's GFLOP/s only
  // Asked for, a reference runs (and here fails, naming its command).
  const auto ort = run_lithe(bench + " --ort");
  CHECK(ort.exit_code != 0);
  CHECK_THAT(ort.err, Catch::Contains("/nonexistent/lithe_tools/bench_ort.sh"));
}

TEST_CASE("lithe bench encoder --against times the encoder with one parameter changed",
          "[cli][encoder][bench]") {
  const std::string bench = std::string("bench encoder --encoder bert --param checkpoint=") +
                            BERT_FIXTURES + "/tiny_bert --param precision=int8 --texts 3 " +
                            "--batch 1 --batch 3 --no-cache";
  const auto r = run_lithe(bench + " --against precision=fp32");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["runs"].size() == 2);
  for (const auto& row : j["runs"]) {
    CHECK(row["against"]["param"] == "precision=fp32");
    CHECK(row["against"]["cpu_seconds"].get<double>() > 0);
    CHECK(row["speed_vs_against"].get<double>() > 0);
  }
  const auto bad = run_lithe(bench + " --against precision");
  CHECK(bad.exit_code != 0);
  CHECK_THAT(bad.err, Catch::Contains("expected NAME=VALUE"));
  const auto unknown = run_lithe(bench + " --against precision=int4");
  CHECK(unknown.exit_code != 0);
  CHECK_THAT(unknown.err, Catch::Contains("fp32, int8"));
}

TEST_CASE("lithe validate makes every encoder a spec names, with its parameters",
          "[cli][encoder][validate]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "lithe_encoder_cli_validate";
  fs::remove_all(dir);
  fs::create_directories(dir / "empty_dict");
  const fs::path spec = dir / "spec.yaml";
  auto write = [&](const std::string& database) {
    std::ofstream(spec) << "lithe: 1\nname: sim\nstudy: similarity\n"
                           "activities: [storing_food, locking_every_window]\n"
                           "encoders: [{name: hashing}, {name: wordnet"
                        << database << "}]\n";
  };
  write("");
  const auto good = run_lithe("validate " + spec.string());
  CHECK(good.exit_code == 0);
  // A folder that exists but holds no database passes the spec's path check; only making the
  // encoder finds out, and validate does.
  write(", database: empty_dict");
  const auto bad = run_lithe("validate " + spec.string());
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("spec.yaml:5:") && Catch::Contains("encoders[1]") &&
                          Catch::Contains("no WordNet database"));
  fs::remove_all(dir);
}
