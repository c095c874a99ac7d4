// Replays the descriptor fuzzer's kept inputs (tests/fuzz/descriptor_seeds: seeds and found
// cases) through the loader's checks: each is accepted or refused with a LoadError, never
// anything else, and the found cases are refused with the message their fix gave them.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "descriptor_input.h"  // tests/fuzz/
#include "lithe/host/library.h"
#include "lithe/host/spec_error.h"

namespace fs = std::filesystem;

namespace {

std::vector<uint8_t> read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

// "" if accepted, else the refusal's reason.
std::string check(const std::vector<uint8_t>& bytes) {
  lithe::fuzz::FuzzedDescriptor f;
  lithe::fuzz::decode(bytes.data(), bytes.size(), f);
  try {
    lithe::host::PluginLibrary::check_descriptor(&f.d, "replayed.so");
  } catch (const lithe::host::LoadError& e) {
    return e.reason();
  }
  return "";
}

}  // namespace

TEST_CASE("the descriptor fuzzer's kept inputs are accepted or refused, never crash",
          "[host][loader][fuzz]") {
  // What each found case's fix says about it. regression_subnormal_bound (a bound of 5e-324,
  // whose message formatting threw std::out_of_range from std::stod) only has to be a LoadError
  // or accepted, which check() asserts for every input.
  const std::map<std::string, std::string> expected = {
      {"regression_null_params", "parameters but has no parameter table"},
  };
  size_t n = 0, refused = 0, found = 0;
  for (const auto& entry : fs::directory_iterator(LITHE_DESCRIPTOR_SEEDS)) {
    const std::string name = entry.path().filename().string();
    INFO(name);
    const std::string reason = check(read_bytes(entry.path()));
    ++n;
    refused += reason.empty() ? 0 : 1;
    auto it = expected.find(name);
    if (it != expected.end()) {
      ++found;
      CHECK_THAT(reason, Catch::Contains(it->second));
    }
  }
  CHECK(found == expected.size());
  CHECK(refused < n);  // the empty seed decodes to a valid descriptor
}

TEST_CASE("an empty fuzz input decodes to a descriptor the loader accepts",
          "[host][loader][fuzz]") {
  CHECK(check({}) == "");
  // And the version gate refuses one that differs only in its ABI version.
  std::vector<uint8_t> other_version = {1, 9, 0, 0, 0};  // version 9, not this ABI
  CHECK_THAT(check(other_version), Catch::Contains("ABI version 9"));
}
