// `lithe findings`' section from a small study's results.json, and the report's answer-first
// summary on it: claims whose activities the study lacks say so; the rest carry a measurement
// and a verdict by the stated rule.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "lithe/host/files.h"
#include "lithe/sdk/error.h"
#include "lithe/study/findings.h"
#include "lithe/study/report.h"
#include "lithe/study/test/study_files.h"
#include "lithe/study/test/synthetic_all_pairs.h"
#include "lithe/study/test/synthetic_study.h"

using namespace lithe::study;
namespace fs = std::filesystem;

namespace {

// The synthetic study (food, cupboard, window; targets food and cupboard) analysed and written.
// `name`: each test case its own folder (ctest runs them at once).
fs::path small_study(const std::string& name) {
  const fs::path dir = lithe::test::fresh_dir("findings_test_" + name);
  AnalysisOptions o;
  o.windows = {20, 40};
  o.bootstrap.resamples = 200;
  o.permutations = 99;
  write_outputs(dir, lithe::test::synthetic_study(), o, build_provenance(), nullptr, nullptr);
  return dir;
}

// The table row whose first cell starts with `claim`.
std::string row(const std::string& md, const std::string& claim) {
  const size_t at = md.find("| " + claim);
  if (at == std::string::npos) return "";
  return md.substr(at, md.find('\n', at) - at);
}

}  // namespace

TEST_CASE("findings: every claim of the paper, measured or 'not in this study'", "[findings]") {
  const fs::path dir = small_study("claims");
  const auto results = nlohmann::json::parse(lithe::host::read_text(dir / "results.json"));
  const std::string md = findings_markdown(results, "small");
  CHECK_THAT(md, Catch::Contains("Verdict rules:"));
  // Table 1: the three activities the study has carry their figure and a verdict.
  const std::string food = row(md, "Table 1: food");
  CHECK_THAT(food, Catch::Contains("top run"));
  const double final_food = results["scratch"]["storing_food"]["final_mean_reward"];
  CHECK_THAT(food, Catch::Contains(std::abs(final_food + 8.5) <= 26.4 ? "| reproduced |"
                                                                      : "| not reproduced |"));
  CHECK_THAT(row(md, "Table 1: halloween"), Catch::Contains("not in this study"));
  // window -> food is measured here; window -> Halloween and microwave -> food are not.
  CHECK_THAT(row(md, "window -> food"), Catch::Contains("ratio W40"));
  CHECK_THAT(row(md, "window -> halloween"), Catch::Contains("not in this study"));
  CHECK_THAT(row(md, "microwave -> food"), Catch::Contains("not in this study"));
  // Without SimCSE the 0.43 is not testable, but the shipped encoders' values are shown.
  const std::string sim = row(md, "cupboard <-> dishes similarity");
  CHECK_THAT(sim, Catch::Contains("not in this study"));  // no dishes in this study
  CHECK_THAT(row(md, "misplaced gets the worst"), Catch::Contains("not in this study"));
  CHECK_THAT(row(md, "ratios fall from 80 to 160"), Catch::Contains("not in this study"));
  CHECK_THROWS_AS(findings_markdown(nlohmann::json::object(), "x"), lithe::InvalidArgument);
}

TEST_CASE("findings: the similarity answer quotes the summary's sentence per encoder",
          "[findings]") {
  // Seven made-up activities, every ordered pair: each target has six sources, so each has its
  // own correlation (the histogram's), summed up in the sentence as its median.
  lithe::test::AllPairsShape shape;
  shape.activities = 7;
  shape.seeds = 2;
  shape.episodes = 40;
  AnalysisOptions o;
  o.windows = {40};
  o.bootstrap.resamples = 200;
  o.permutations = 99;
  const fs::path dir = lithe::test::fresh_dir("findings_test_similarity");
  write_outputs(dir, lithe::test::synthetic_all_pairs(shape), o, build_provenance(), nullptr,
                nullptr);
  auto results = nlohmann::json::parse(lithe::host::read_text(dir / "results.json"));
  const std::string md = findings_markdown(results, "small", {false, true});
  CHECK_THAT(md, !Catch::Contains("Verdict rules:"));  // no claims table asked for
  CHECK_THAT(md, Catch::Contains("Did language similarity predict transfer?"));
  CHECK_THAT(md, Catch::Contains("7 scratch activities, 42 measured (source, target) pairs"));
  const std::string report = lithe::host::read_text(dir / "report.md");
  REQUIRE(results["summary"]["encoders"].size() == 1);
  const std::string sentence = results["summary"]["encoders"][0].get<std::string>();
  CHECK_THAT(md, Catch::Contains("- " + sentence + "\n"));
  CHECK_THAT(report, Catch::Contains(sentence));  // the report's own words
  // The median of the per-target rank correlations results.json lists.
  std::vector<double> rho;
  for (const auto& c : results["correlation"])
    if (!c["target"].is_null()) rho.push_back(c["spearman"]["mean"].get<double>());
  REQUIRE(rho.size() == 7);
  std::sort(rho.begin(), rho.end());
  std::ostringstream median;
  median << std::fixed << std::setprecision(2) << rho[3];
  CHECK_THAT(sentence, Catch::Contains("within each target (7 targets, its sources' pairs): median "
                                       "rho " +
                                       median.str()));
  CHECK_THAT(sentence, Catch::Contains("top-5 "));
  // A results.json without the summary says so rather than answering.
  results.erase("summary");
  CHECK_THAT(findings_markdown(results, "old", {false, true}), Catch::Contains("No answer"));
}

TEST_CASE("findings: the section replaces the text between its markers", "[findings]") {
  const std::string doc = std::string("# Findings\n\nintro\n\n") + findings_begin() + "\nold\n" +
                          findings_end() + "\n\nafter\n";
  const std::string out = replace_findings(doc, "new\n");
  CHECK(out == std::string("# Findings\n\nintro\n\n") + findings_begin() + "\nnew\n" +
                   findings_end() + "\n\nafter\n");
  CHECK(replace_findings(out, "new\n") == out);  // regenerating changes nothing
  const std::string appended = replace_findings("# F\n", "x\n");
  CHECK(appended == std::string("# F\n\n") + findings_begin() + "\nx\n" + findings_end() + "\n");
  CHECK_THROWS_AS(replace_findings(std::string("a ") + findings_end(), "x"),
                  lithe::InvalidArgument);
  // A named block is its own: writing it leaves the unnamed one as it was.
  const std::string two = replace_findings(out, "all pairs\n", "behavior100");
  CHECK(two.find(findings_begin() + std::string("\nnew\n")) != std::string::npos);
  CHECK(two.find(findings_begin("behavior100") + "\nall pairs\n" + findings_end("behavior100")) !=
        std::string::npos);
  CHECK(replace_findings(two, "again\n", "behavior100").find("all pairs") == std::string::npos);
  CHECK(replace_findings(two, "again\n", "behavior100").find("\nnew\n") != std::string::npos);
}

TEST_CASE("report: the summary comes first and answers per target and per encoder", "[findings]") {
  const fs::path dir = small_study("summary");
  const std::string md = lithe::host::read_text(dir / "report.md");
  const size_t summary = md.find("## Summary");
  REQUIRE(summary != std::string::npos);
  CHECK(summary < md.find("## Missing"));
  CHECK(summary < md.find("## Scratch"));
  // One row per target with the best source, and the similarity pick per encoder.
  CHECK_THAT(md, Catch::Contains("| food | "));
  CHECK_THAT(md, Catch::Contains("| cupboard | "));
  CHECK_THAT(md, Catch::Contains("most similar under hashing"));
  CHECK_THAT(md, Catch::Contains("most similar under wordnet"));
  // One sentence per encoder with the rank correlation, its interval and the Mantel p.
  for (const char* e : {"Encoder hashing: ", "Encoder wordnet: "}) {
    const size_t at = md.find(e);
    REQUIRE(at != std::string::npos);
    const std::string sentence = md.substr(at, md.find('\n', at) - at);
    CHECK_THAT(sentence, Catch::Contains("Spearman rho = "));
    CHECK_THAT(sentence, Catch::Contains("Mantel p = "));
    CHECK_THAT(sentence, Catch::Contains("99 permutations"));
  }
  CHECK_THAT(md, Catch::Contains("Ratios whose interval excludes 1"));
}
