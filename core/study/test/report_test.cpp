// The writers on a synthetic study folder: every file exists and parses, the inputs read back
// to the same data, the figures are valid SVG and PNG (when gnuplot is installed), and a
// missing gnuplot is a clear note, not a lost study.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "lithe/sdk/error.h"
#include "lithe/study/report.h"
#include "lithe/study/test/study_files.h"
#include "lithe/study/test/synthetic_study.h"

using namespace lithe::study;
using lithe::test::slurp;
namespace fs = std::filesystem;

namespace {

fs::path scratch_dir(const std::string& name) {
  return lithe::test::fresh_dir("report_test_" + name);
}

AnalysisOptions quick() {
  AnalysisOptions o;
  o.windows = {20, 40};
  o.bootstrap.resamples = 300;
  return o;
}

}  // namespace

TEST_CASE("inputs written to a folder read back identically", "[report]") {
  const StudyData d = lithe::test::synthetic_study();
  const fs::path dir = scratch_dir("roundtrip");
  write_inputs(dir, d);
  const StudyData back = read_study_folder(dir);
  REQUIRE(back.curves.size() == d.curves.size());
  for (size_t i = 0; i < d.curves.size(); ++i) {
    CHECK(back.curves[i].study == d.curves[i].study);
    CHECK(back.curves[i].source == d.curves[i].source);
    CHECK(back.curves[i].variant == d.curves[i].variant);
    CHECK(back.curves[i].reward == d.curves[i].reward);  // shortest round-trip text: exact
    CHECK(back.curves[i].steps == d.curves[i].steps);
  }
  REQUIRE(back.similarity.size() == 2);
  CHECK(back.similarity[0].encoder == d.similarity[0].encoder);
  CHECK(back.similarity[1].values == d.similarity[1].values);
  REQUIRE(back.failures.size() == 1);
  CHECK(back.failures[0].reason == "NaN loss, at update 3");
}

TEST_CASE("malformed input files are errors naming file, line and column", "[report]") {
  const fs::path dir = scratch_dir("malformed");
  std::ofstream(dir / "curves.csv") << "study,source,target,variant,run,episode,reward,steps\n"
                                       "scratch,,a,scratch,0,1,-3.5,10\n"
                                       "scratch,,a,scratch,0,2,abc,20\n";
  try {
    read_study_folder(dir);
    FAIL("no error");
  } catch (const lithe::InvalidArgument& e) {
    CHECK_THAT(e.what(),
               Catch::Contains("curves.csv:3: column 'reward': expected a number, found 'abc'"));
  }
  std::ofstream(dir / "curves.csv") << "study,source,target,variant,run,episode,reward,steps\n"
                                       "scratch,,a,scratch,0,2,-3.5,10\n";
  CHECK_THROWS_WITH(read_study_folder(dir),
                    Catch::Contains("curves.csv:2: column 'episode': expected episode 1"));
  std::ofstream(dir / "curves.csv") << "study,target\n";
  CHECK_THROWS_WITH(read_study_folder(dir), Catch::Contains("curves.csv:1: expected the header"));
  CHECK_THROWS_WITH(read_study_folder(scratch_dir("empty")),
                    Catch::Contains("no curves.csv and no runs/"));
}

TEST_CASE("write_outputs writes results.json, matrices, figures and the report", "[report]") {
  const StudyData d = lithe::test::synthetic_study();
  const fs::path dir = scratch_dir("outputs");
  write_inputs(dir, d);
  nlohmann::json prov = build_provenance();
  prov["name"] = "synthetic";
  std::ostringstream log;
  ReportOutcome out = write_outputs(dir, d, quick(), prov, &log, nlohmann::json());

  const auto j = nlohmann::json::parse(slurp(dir / "results.json"));
  CHECK(j["provenance"]["name"] == "synthetic");
  CHECK(j["provenance"].contains("git_revision"));
  CHECK(j["analysis_options"]["windows"] == nlohmann::json::array({20, 40}));
  CHECK(j["scratch"]["storing_food"]["chosen_run"].is_number());
  CHECK(j["similarity"]["encoder"] == "hashing");
  CHECK(j["similarity"]["encoders"].contains("wordnet"));
  const auto& t = j["transfer"];
  CHECK(t["sources"].size() == 3);
  CHECK(t["targets"].size() == 2);
  REQUIRE(t["ratio"].contains("20"));
  CHECK(t["ratio"]["20"]["mean"].size() == 3);     // rows: sources
  CHECK(t["ratio"]["20"]["mean"][0].size() == 2);  // columns: targets
  CHECK(t["ratio"]["20"]["ci_low"][0].size() == 2);
  CHECK(t["jump_start"]["mean"].size() == 3);
  CHECK(t["forgetting"]["40"]["ci_high"].size() == 3);
  // The diagonal pair (food -> food) was not run: null, not a number.
  CHECK(t["ratio"]["20"]["mean"][0][0].is_null());
  CHECK(t["ratio"]["20"]["mean"][1][0].is_number());
  CHECK(t["by_variant"].contains("freeze_trunk"));
  CHECK(!j["correlation"].empty());
  CHECK(!j["selection"].empty());
  CHECK(j["improvement"].size() >= 2);
  CHECK(j["missing"].size() == 1);  // the failed run

  CHECK(fs::exists(dir / "matrices" / "ratio_default_W20.csv"));
  CHECK(fs::exists(dir / "matrices" / "ratio_default_W20_ci_low.csv"));
  CHECK(fs::exists(dir / "matrices" / "similarity_wordnet.csv"));
  const std::string ratio_csv = slurp(dir / "matrices" / "ratio_default_W40.csv");
  CHECK(ratio_csv.rfind("source,storing_food,cleaning_kitchen_cupboard\n", 0) == 0);

  const std::string md = slurp(dir / "report.md");
  CHECK_THAT(md, Catch::Contains("paper Table 1") && Catch::Contains("-8.5") &&
                     Catch::Contains("NaN loss") && Catch::Contains("Source selection") &&
                     Catch::Contains("Final-window gain (mean reward of episodes 31-40"));
  const std::string html = slurp(dir / "report.html");
  CHECK(html.rfind("<!DOCTYPE html>", 0) == 0);
  CHECK(html.find("src=\"figures/") == std::string::npos);  // self-contained

  if (!gnuplot_available()) {
    WARN("gnuplot not installed: figures not checked");
    CHECK_THAT(md, Catch::Contains("gnuplot-nox"));
    return;
  }
  REQUIRE(out.figures.size() >= 7);
  for (const auto& f : out.figures) {
    const std::string svg = slurp(dir / "figures" / (f.name + ".svg"));
    CHECK(svg.find("<svg") != std::string::npos);
    CHECK(svg.find("</svg>") != std::string::npos);
    const std::string png = slurp(dir / "figures" / (f.name + ".png"));
    REQUIRE(png.size() > 1000);
    CHECK(png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
    CHECK(html.find(f.caption) != std::string::npos);
  }
  CHECK(html.find("data:image/png;base64,iVBORw0KGgo") != std::string::npos);
  // Drawn by one gnuplot per core, the folder keeps only figures.gp and one log: the same files
  // for any core count.
  CHECK(fs::exists(dir / "figures" / "data" / "figures.gp"));
  CHECK(fs::exists(dir / "figures" / "data" / "gnuplot.log"));
  for (const auto& e : fs::directory_iterator(dir / "figures" / "data")) {
    const std::string name = e.path().filename().string();
    CHECK_FALSE((name.rfind("figures_", 0) == 0 || name.rfind("gnuplot_", 0) == 0));
  }
}

TEST_CASE("a missing gnuplot is a clear note and the numbers are still written", "[report]") {
  const StudyData d = lithe::test::synthetic_study();
  const fs::path dir = scratch_dir("no_gnuplot");
  ::setenv("LITHE_GNUPLOT", "lithe-no-such-gnuplot", 1);
  CHECK_THROWS_WITH(draw_figures(dir, analyze(d, quick()), d),
                    Catch::Contains("gnuplot-nox") && Catch::Contains("lithe-no-such-gnuplot"));
  ReportOutcome out = write_outputs(dir, d, quick(), build_provenance(), nullptr, nlohmann::json());
  ::unsetenv("LITHE_GNUPLOT");
  CHECK(out.figures.empty());
  CHECK(fs::exists(dir / "results.json"));
  CHECK_THAT(slurp(dir / "report.md"), Catch::Contains("No figures: gnuplot"));
}

TEST_CASE("the same data and seed give the same results.json", "[report]") {
  const StudyData d = lithe::test::synthetic_study();
  const fs::path a = scratch_dir("same_a"), b = scratch_dir("same_b");
  ::setenv("LITHE_GNUPLOT", "lithe-no-such-gnuplot", 1);  // the numbers are what is compared
  write_outputs(a, d, quick(), build_provenance(), nullptr, nlohmann::json());
  write_outputs(b, d, quick(), build_provenance(), nullptr, nlohmann::json());
  ::unsetenv("LITHE_GNUPLOT");
  CHECK(slurp(a / "results.json") == slurp(b / "results.json"));
}
