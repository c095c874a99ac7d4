// Checksums of results folders (files.h): SHA-256 against NIST's published vectors, the folder
// rule standard tools can recompute, and the checksums older lithe wrote, still read.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "lithe/host/files.h"
#include "lithe/sdk/error.h"

using namespace lithe;
namespace fs = std::filesystem;

namespace {
fs::path fresh_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("lithe_checksum_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}
}  // namespace

TEST_CASE("checksums: SHA-256 gives FIPS 180's published digests", "[host][checksum]") {
  // FIPS 180-2 appendix B and NIST's SHA-256 examples: one block, a length that pushes the
  // padding into a second block (448 bits), two blocks (896 bits), and a million bytes.
  CHECK(host::checksum_text("") ==
        "sha256:e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(host::checksum_text("abc") ==
        "sha256:ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(host::checksum_text("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "sha256:248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  CHECK(host::checksum_text("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmno"
                            "ijklmnopjklmnopqklmnopqrlmnopqrsmnopqrstnopqrstu") ==
        "sha256:cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
  CHECK(host::checksum_text(std::string(1000000, 'a')) ==
        "sha256:cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_CASE("checksums: a file's is of its bytes, a folder's of its sha256sum listing",
          "[host][checksum]") {
  const fs::path dir = fresh_dir("folder");
  // More than one read buffer (64 KiB), so the pieces are joined correctly.
  const std::string big(200000, 'a'), small = "abc";
  fs::create_directories(dir / "policy" / "sub");
  std::ofstream(dir / "policy" / "sub" / "weights.bin", std::ios::binary) << big;
  std::ofstream(dir / "policy" / "sub.txt", std::ios::binary) << small;
  CHECK(host::checksum(dir / "policy" / "sub.txt") == host::checksum_text(small));
  CHECK(host::checksum(dir / "policy" / "sub" / "weights.bin") == host::checksum_text(big));
  // `sha256sum` lines sorted byte for byte ("sub.txt" before "sub/...": '.' < '/'), which
  // (cd policy && find . -type f -printf '%P\0' | LC_ALL=C sort -z | xargs -0 sha256sum) |
  // sha256sum recomputes.
  const std::string listing = host::checksum_text(small).substr(7) + "  sub.txt\n" +
                              host::checksum_text(big).substr(7) + "  sub/weights.bin\n";
  CHECK(host::checksum(dir / "policy") == host::checksum_text(listing));
  CHECK_THROWS_AS(host::checksum(dir / "missing"), lithe::Error);
  fs::remove_all(dir);
}

TEST_CASE("checksums: those older lithe wrote (16 hex digits) are computed in their algorithm",
          "[host][checksum]") {
  // Values of the FNV-1a 64 variant lithe wrote before (offset basis 1469598103934665603),
  // computed independently in Python.
  const std::string old = "0000000000000000";  // any checksum of that form names the algorithm
  CHECK(host::checksum_text("", old) == "14650fb0739d0383");
  CHECK(host::checksum_text("abc", old) == "e16801510db89efd");
  const fs::path dir = fresh_dir("legacy");
  std::ofstream(dir / "f", std::ios::binary) << "abc";
  CHECK(host::checksum(dir / "f", "e16801510db89efd") == "e16801510db89efd");
  CHECK(host::checksum(dir / "f", host::checksum(dir / "f")) == host::checksum(dir / "f"));
  CHECK_THROWS_WITH(host::checksum(dir / "f", "md5:900150983cd24fb0d6963f7d28e17f72"),
                    Catch::Contains((dir / "f").string()) && Catch::Contains("md5:") &&
                        Catch::Contains("no algorithm this lithe reads"));
  // A text's checksum matches one recorded in either algorithm, and nothing else.
  const host::TextChecksum spec("abc");
  CHECK(spec.str() == host::checksum_text("abc"));
  CHECK(spec.matches(spec.str()));
  CHECK(spec.matches("e16801510db89efd"));
  CHECK_FALSE(spec.matches("14650fb0739d0383"));
  CHECK_FALSE(spec.matches("md5:900150983cd24fb0d6963f7d28e17f72"));
  CHECK_FALSE(host::TextChecksum().matches(spec.str()));
  fs::remove_all(dir);
}
