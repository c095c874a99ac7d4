// `lithe findings`' section from a small study's results.json, and the report's answer-first
// summary on it: claims whose activities the study lacks say so; the rest carry a measurement
// and a verdict by the stated rule.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "lithe/host/files.h"
#include "lithe/sdk/error.h"
#include "lithe/study/findings.h"
#include "lithe/study/report.h"
#include "lithe/study/test/study_files.h"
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

TEST_CASE("findings: the section replaces the text between its markers", "[findings]") {
  const std::string doc = std::string("# Findings\n\nintro\n\n") + kFindingsBegin + "\nold\n" +
                          kFindingsEnd + "\n\nafter\n";
  const std::string out = replace_findings(doc, "new\n");
  CHECK(out == std::string("# Findings\n\nintro\n\n") + kFindingsBegin + "\nnew\n" + kFindingsEnd +
                   "\n\nafter\n");
  CHECK(replace_findings(out, "new\n") == out);  // regenerating changes nothing
  const std::string appended = replace_findings("# F\n", "x\n");
  CHECK(appended == std::string("# F\n\n") + kFindingsBegin + "\nx\n" + kFindingsEnd + "\n");
  CHECK_THROWS_AS(replace_findings(std::string("a ") + kFindingsEnd, "x"), lithe::InvalidArgument);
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
