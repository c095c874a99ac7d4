// SHA-256 (FIPS 180-4), fed in pieces: the checksum of results folders (files.h). Written here
// rather than taken from a library: it is one small function tested against NIST's vectors, and
// lithe needs nothing else a crypto library offers.
#ifndef LITHE_HOST_SRC_SHA256_H_
#define LITHE_HOST_SRC_SHA256_H_

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace lithe::host {

class Sha256 {
 public:
  void update(std::string_view bytes);
  // The digest as 64 lowercase hex digits; the object is spent afterwards.
  std::string hex_digest();

 private:
  void compress(const unsigned char* block);

  std::array<uint32_t, 8> state_ = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                    0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  std::array<unsigned char, 64> block_{};
  size_t used_ = 0;     // bytes waiting in block_
  uint64_t bytes_ = 0;  // message length so far
};

}  // namespace lithe::host

#endif  // LITHE_HOST_SRC_SHA256_H_
