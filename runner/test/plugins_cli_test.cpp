// Smoke tests of the plugin catalogue commands, through the real binary.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "lithe/sdk/abi.h"
#include "run_lithe.h"

using lithe::test::run_lithe;

namespace {
const nlohmann::json* find_plugin(const nlohmann::json& cat, const std::string& kind,
                                  const std::string& name) {
  for (const auto& p : cat["plugins"])
    if (p["kind"] == kind && p["name"] == name) return &p;
  return nullptr;
}
}  // namespace

TEST_CASE("lithe plugins --json parses and lists the reference plugins with parameters", "[cli]") {
  auto r = run_lithe("plugins --json");
  REQUIRE(r.exit_code == 0);
  nlohmann::json cat = nlohmann::json::parse(r.out);
  CHECK(cat["sdk_abi_version"] == LITHE_SDK_ABI_VERSION);
  CHECK(cat["lithe_version"] == LITHE_PROJECT_VERSION);
  const auto* hashing = find_plugin(cat, "encoder", "hashing");
  REQUIRE(hashing != nullptr);
  bool has_dim = false;
  for (const auto& p : (*hashing)["parameters"])
    has_dim = has_dim || (p["name"] == "dim" && p["type"] == "int" && p["default"] == 512);
  CHECK(has_dim);
  const auto* random = find_plugin(cat, "learner", "random");
  REQUIRE(random != nullptr);
  CHECK((*random)["version"] == "1.0.0");
  CHECK((*random)["parameters"].size() == 2);
  // Parameters naming files or folders say so (they resolve against a spec's folder).
  const auto* bddl = find_plugin(cat, "activity", "bddl");
  REQUIRE(bddl != nullptr);
  for (const auto& p : (*bddl)["parameters"]) {
    INFO(p.dump());
    CHECK(p.value("path", false) == (p["name"] == "folders" || p["name"] == "taxonomy"));
  }
  CHECK(cat["problems"].empty());
}

TEST_CASE("lithe plugins lists a learner's init_from options and prints int bounds as ints",
          "[cli]") {
  auto r = run_lithe("plugins --json");
  REQUIRE(r.exit_code == 0);
  const nlohmann::json cat = nlohmann::json::parse(r.out);
  const auto* ppo = find_plugin(cat, "learner", "ppo");
  REQUIRE(ppo != nullptr);
  const nlohmann::json* freeze = nullptr;
  for (const auto& o : (*ppo)["init_from_options"])
    if (o["name"] == "freeze_trunk_updates") freeze = &o;
  REQUIRE(freeze != nullptr);
  CHECK((*freeze)["type"] == "int");
  CHECK((*freeze)["min"] == 0);
  CHECK((*freeze)["min"].is_number_integer());
  CHECK((*ppo)["init_from_options"].size() == 7);
  CHECK((*find_plugin(cat, "learner", "random"))["init_from_options"].empty());
  auto text = run_lithe("plugins");
  REQUIRE(text.exit_code == 0);
  // hashing's dim is bounded by 1 << 24: printed as the integer, not 1.67772e+07
  CHECK_THAT(text.out, Catch::Contains("in [1, 16777216]") &&
                           Catch::Contains("init_from options:") &&
                           Catch::Contains("kl_decay               float          = 1.0  in [0.0, "
                                           "1.0]"));
  CHECK(text.out.find("e+07") == std::string::npos);
}

TEST_CASE("lithe plugin info refuses a broken library with exit code 2", "[cli]") {
  auto r = run_lithe(std::string("plugin info ") + LITHE_FIXTURE_DIR +
                     "/bad_abi_version/libbad_abi_version.so");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err,
             Catch::Contains("libbad_abi_version.so: built against lithe SDK ABI version 999"));
}

TEST_CASE("lithe plugin info describes a good library", "[cli]") {
  auto r = run_lithe(std::string("plugin info --json ") + LITHE_PLUGIN_DIR +
                     "/liblithe_learner_random.so");
  REQUIRE(r.exit_code == 0);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["kind"] == "learner");
  CHECK(j["name"] == "random");
}

TEST_CASE("plugins on --plugin-path and LITHE_PLUGIN_PATH are found, broken ones warned about",
          "[cli]") {
  auto r =
      run_lithe(std::string("--plugin-path ") + LITHE_FIXTURE_DIR + "/throwing_factory plugins",
                std::string("LITHE_PLUGIN_PATH=") + LITHE_FIXTURE_DIR + "/bad_kind");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("throwing_factory"));
  CHECK_THAT(r.err, Catch::Contains("warning: skipped plugin") &&
                        Catch::Contains("libbad_kind.so: unknown plugin kind 42"));
}

TEST_CASE("usage errors exit with code 2", "[cli]") {
  CHECK(run_lithe("no-such-command").exit_code == 2);
  CHECK(run_lithe("").exit_code == 2);
}

TEST_CASE("lithe --version names the project version, the SDK ABI and the git revision", "[cli]") {
  auto v = run_lithe("--version");
  CHECK(v.exit_code == 0);
  CHECK_THAT(v.out, Catch::StartsWith(std::string("lithe ") + LITHE_PROJECT_VERSION + "\n") &&
                        Catch::Contains("\nSDK ABI version " +
                                        std::to_string(LITHE_SDK_ABI_VERSION) + "\n") &&
                        Catch::Contains("\ngit revision "));
  CHECK(v.out.find("git revision \n") == std::string::npos);  // a revision or the fallback
}

TEST_CASE("output that cannot be written is an error, not exit 0", "[cli]") {
  const std::string cmd =
      std::string(LITHE_BINARY_DIR) + "/bin/lithe plugins >/dev/full 2>/dev/null";
  const int status = std::system(cmd.c_str());
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 1);
}

TEST_CASE("one bad entry in a plugin folder never stops the others", "[cli][plugins]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "lithe_bad_plugin_folder";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "libempty.so");
  std::ofstream(dir / "libtext.so") << "not a library\n";
  fs::create_symlink("libloop.so", dir / "libloop.so");  // a symlink loop
  fs::create_symlink(fs::path(LITHE_FIXTURE_DIR) / "throwing_factory/libthrowing_factory.so",
                     dir / "libgood.so");
  fs::copy_file(fs::path(LITHE_FIXTURE_DIR) / "bad_kind/libbad_kind.so", dir / "bad_kind.so");
  const auto r = run_lithe("--plugin-path " + dir.string() + " --plugin-path " +
                           (dir / "no_such_folder").string() + " plugins");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("throwing_factory"));
  CHECK_THAT(r.err, Catch::Contains("libempty.so: not a shared library: the file is empty"));
  CHECK_THAT(r.err, Catch::Contains("libtext.so: not a shared library: no ELF header"));
  CHECK_THAT(r.err,
             Catch::Contains("libloop.so: cannot be read: Too many levels of symbolic links"));
  CHECK_THAT(r.err,
             Catch::Contains("bad_kind.so: not loaded: plugin files are named lib<name>.so"));
  CHECK_THAT(r.err, Catch::Contains("no_such_folder: no such folder"));
  CHECK_THAT(r.err, !Catch::Contains("iostream error"));

  const auto folder = run_lithe("plugin info " + dir.string());
  CHECK(folder.exit_code == 2);
  CHECK_THAT(folder.err, Catch::Contains("is a folder, not a plugin library"));
  const auto loop = run_lithe("plugin info " + (dir / "libloop.so").string());
  CHECK(loop.exit_code == 2);
  CHECK_THAT(loop.err, Catch::Contains("Too many levels of symbolic links"));
  const auto empty = run_lithe("plugin info " + (dir / "libempty.so").string());
  CHECK(empty.exit_code == 2);
  CHECK_THAT(empty.err, Catch::Contains("the file is empty"));
  fs::remove_all(dir);
}
