// The one message for a C struct whose size is not this SDK's (docs/abi.md, "Struct sizes").
#ifndef LITHE_SDK_SRC_BRIDGE_SIZES_H_
#define LITHE_SDK_SRC_BRIDGE_SIZES_H_

#include <cstddef>
#include <cstdint>
#include <string>

#include "lithe/sdk/error.h"

namespace lithe::bridge {

// Throws InvalidArgument unless `got` is `want`. `what` is e.g. "an activity description".
inline void check_struct_size(const char* what, uint32_t got, size_t want) {
  if (got == want) return;
  throw InvalidArgument(std::string(what) + " of " + std::to_string(got) +
                        " bytes (struct_size), this SDK's has " + std::to_string(want) +
                        ": built with other lithe SDK headers than its ABI version says; "
                        "rebuild it against this SDK");
}

}  // namespace lithe::bridge

#endif  // LITHE_SDK_SRC_BRIDGE_SIZES_H_
