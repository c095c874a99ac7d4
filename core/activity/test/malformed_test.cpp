// Bad input gives "file:line:col: what was expected", never a crash or a hang. Every case in
// core/activity/test/malformed/<case>/problem0.bddl states its message on its first line:
//   ; expect: <line>:<col>: <message>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "helpers.h"
#include "lithe/activity/catalog.h"
#include "lithe/activity/errors.h"
#include "lithe/activity/sexpr.h"

namespace act = lithe::activity;
namespace fs = std::filesystem;

namespace {

const fs::path kCorpus = fs::path(LITHE_SOURCE_DIR) / "core/activity/test/malformed";

std::string expectation(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string first;
  std::getline(in, first);
  const std::string marker = "; expect: ";
  REQUIRE(first.rfind(marker, 0) == 0);
  return first.substr(marker.size());
}

// Parses and completes: some definitions parse but cannot be grounded.
std::string error_of(const fs::path& file) {
  try {
    lithe::ActivityData a = act::load_problem(file);
    act::complete_activity(a, nullptr);
  } catch (const act::BddlError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("malformed: every case of the corpus fails with its stated message",
          "[activity][malformed]") {
  const auto cases = act::find_bddl_files({kCorpus});
  REQUIRE(cases.size() >= 45);
  for (const auto& c : cases) {
    INFO("case " << c.activity);
    REQUIRE(error_of(c.file) == c.file.string() + ":" + expectation(c.file));
  }
}

TEST_CASE("malformed: a huge file is refused before it is read", "[activity][malformed]") {
  const fs::path file = fs::temp_directory_path() / "lithe_huge" / "problem0.bddl";
  fs::create_directories(file.parent_path());
  {
    std::ofstream out(file, std::ios::binary);
    const std::string line(1023, '(');
    for (int i = 0; i < 5 * 1024; ++i) out << line << '\n';  // 5 MiB
  }
  REQUIRE(error_of(file) == file.string() +
                                ":1:1: expected a BDDL file of at most 4194304 bytes, found "
                                "5242880 bytes");
  // read_sexpr would refuse the text too, with the same message: ask the file reader itself.
  REQUIRE_THROWS_WITH(act::read_text_file(file, act::ReadLimits{}.max_bytes),
                      file.string() +
                          ":1:1: expected a BDDL file of at most 4194304 bytes, found "
                          "5242880 bytes");
  // The same limit holds for text handed over in memory.
  const std::string text(act::ReadLimits{}.max_bytes + 1, ' ');
  REQUIRE_THROWS_WITH(act::read_sexpr(text, "mem.bddl"),
                      "mem.bddl:1:1: expected a BDDL file of at most 4194304 bytes, found "
                      "4194305 bytes");
  fs::remove_all(file.parent_path());
}

TEST_CASE("malformed: nesting is bounded before any recursion", "[activity][malformed]") {
  const std::string deep = std::string(100000, '(') + std::string(100000, ')');
  REQUIRE_THROWS_WITH(act::read_sexpr(deep, "deep.bddl"),
                      "deep.bddl:1:257: expected at most 256 nested parentheses, found more");
}

TEST_CASE("malformed: unreadable files say so", "[activity][malformed]") {
  REQUIRE_THROWS_WITH(act::load_problem(kCorpus / "no_such_case" / "problem0.bddl"),
                      Catch::EndsWith("problem0.bddl: cannot read: no such file"));
  REQUIRE_THROWS_WITH(act::load_problem(kCorpus), Catch::EndsWith("not a regular file"));
}
