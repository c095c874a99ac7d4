// A plugin built with ISA_VARIANTS loads the variant for the best x86-64 level this CPU runs,
// LITHE_ISA pins another, and each variant really is code compiled for its level.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "lithe/host/library.h"
#include "lithe/host/registry.h"
#include "lithe/host/test/isa_levels.h"

namespace fs = std::filesystem;
using lithe::host::PluginLibrary;
using lithe::host::test::runnable_isa_levels;

namespace {

const fs::path kProbe = fs::path(LITHE_FIXTURE_DIR) / "isa_probe" / "liblithe_encoder_isa_probe.so";

// The description the variant the trampoline chose reports ("<level> avx2=.. avx512f=..").
// The library is unloaded again before returning, so the next load chooses afresh.
std::string loaded_variant(const char* isa) {
  if (isa)
    setenv("LITHE_ISA", isa, 1);
  else
    unsetenv("LITHE_ISA");
  std::string description = PluginLibrary::open(kProbe)->description();
  unsetenv("LITHE_ISA");
  return description;
}

std::string expected(const std::string& level) {
  if (level == "x86-64") return "x86-64 avx2=0 avx512f=0";
  if (level == "x86-64-v3") return "x86-64-v3 avx2=1 avx512f=0";
  return "x86-64-v4 avx2=1 avx512f=1";
}

}  // namespace

TEST_CASE("ISA variants: the best level the CPU runs is loaded by default", "[host][isa]") {
  REQUIRE(fs::exists(kProbe));
  CHECK(loaded_variant(nullptr) == expected(runnable_isa_levels().back()));
}

TEST_CASE("ISA variants: LITHE_ISA pins each level the CPU runs", "[host][isa]") {
  for (const std::string& level : runnable_isa_levels()) {
    INFO(level);
    CHECK(loaded_variant(level.c_str()) == expected(level));
  }
}

TEST_CASE("ISA variants: an unknown LITHE_ISA falls back to the best level", "[host][isa]") {
  CHECK(loaded_variant("pentium4") == expected(runnable_isa_levels().back()));
}

TEST_CASE("ISA variants: the chosen variant's code runs behind the trampoline", "[host][isa]") {
  lithe::host::Registry registry;
  registry.add(PluginLibrary::open(kProbe));
  auto encoder = registry.make_encoder("isa_probe", lithe::Params{});
  std::vector<float> v = encoder->encode_one("four");
  REQUIRE(v.size() == 2);
  CHECK(v[0] == 4.0f);
  CHECK(v[1] == static_cast<float>(runnable_isa_levels().size() - 1));
}
