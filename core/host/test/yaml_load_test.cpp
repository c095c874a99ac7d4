// Reading YAML within limits (yaml_load.cpp): what a hostile or mistaken file cannot do.
#include <catch2/catch.hpp>
#include <string>

#include "lithe/host/yaml_params.h"

using namespace lithe;
using lithe::host::SpecError;

namespace {

std::string load_error(const std::string& yaml) {
  try {
    host::load_yaml_string(yaml, "spec.yaml");
  } catch (const SpecError& e) {
    return e.what();
  }
  return "";
}

// `levels` anchors, each a list of ten aliases of the one before: 10^levels values expanded.
std::string laughs(int levels) {
  std::string y = "a0: &a0 lol\n";
  for (int i = 1; i <= levels; ++i) {
    y += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int j = 0; j < 10; ++j) y += (j ? ", *a" : "*a") + std::to_string(i - 1);
    y += "]\n";
  }
  return y;
}

}  // namespace

TEST_CASE("yaml load: aliases expanding past the bound are refused at the alias", "[host][yaml]") {
  // 10^5 values: read, and the aliases are the anchored values.
  const host::YamlDoc doc = host::load_yaml_string(laughs(5), "spec.yaml");
  CHECK(doc.root["a5"][9][9][9][9][9].Scalar() == "lol");
  // 10^10 values (a "billion laughs"), also under keys nothing reads: refused at once, naming
  // the line of the alias that crosses kMaxYamlValues (10^6: the 7th line, anchor a6).
  const std::string err = load_error(laughs(10) + "unknown_key: 1\n");
  CHECK_THAT(err, Catch::StartsWith("spec.yaml:7:") && Catch::Contains("alias *a5") &&
                      Catch::Contains(std::to_string(host::kMaxYamlValues) + " values"));
}

TEST_CASE("yaml load: an alias inside the node it names is refused", "[host][yaml]") {
  CHECK_THAT(load_error("a: &x [1, *x]\n"),
             Catch::StartsWith("spec.yaml:1:11:") && Catch::Contains("would contain itself"));
  CHECK_THAT(load_error("a: &x {b: {c: *x}}\n"), Catch::Contains("would contain itself"));
}

TEST_CASE("yaml load: a second document is refused", "[host][yaml]") {
  CHECK_THAT(load_error("a: 1\n---\nb: 2\n"),
             Catch::StartsWith("spec.yaml:2:") && Catch::Contains("a second YAML document"));
  CHECK_THAT(load_error("a: 1\n---\n"), Catch::Contains("a second YAML document"));
  // One document with its markers is one document.
  CHECK(load_error("---\na: 1\n...\n").empty());
  CHECK(load_error("").empty());
}

TEST_CASE("yaml load: a file or value larger than the limit is refused", "[host][yaml]") {
  const std::string big = "a: \"" + std::string(host::kMaxYamlBytes, 'x') + "\"\n";
  CHECK_THAT(load_error(big), Catch::Contains("lithe reads at most " +
                                              std::to_string(host::kMaxYamlBytes) + " bytes"));
  // An endless file is read only up to the limit.
  try {
    host::load_yaml_file("/dev/zero");
    FAIL("/dev/zero was read");
  } catch (const SpecError& e) {
    CHECK_THAT(std::string(e.what()),
               Catch::StartsWith("/dev/zero: ") &&
                   Catch::Contains("larger than " + std::to_string(host::kMaxYamlBytes)));
  }
}
