#include "lithe/world/failure.h"

#include <array>

namespace lithe::world {

namespace {

struct Entry {
  const char* code;
  const char* kind;
};

// By Failure id.
constexpr std::array<Entry, kNumFailures> kFailures{{
    {"none", ""},
    {"already_in_hand", "precondition"},
    {"hand_full", "precondition"},
    {"floor", "precondition"},
    {"fixed_furniture", "precondition"},
    {"too_heavy", "precondition"},
    {"too_large", "precondition"},
    {"enclosed", "precondition"},
    {"hand_empty", "precondition"},
    {"target_in_hand", "precondition"},
    {"target_carried", "precondition"},
    {"not_a_surface", "precondition"},
    {"not_a_container", "precondition"},
    {"too_big_to_fit", "precondition"},
    {"container_closed", "precondition"},
    {"not_openable", "precondition"},
    {"no_switch", "precondition"},
    {"already_open", "precondition"},
    {"already_closed", "precondition"},
    {"already_on", "precondition"},
    {"already_off", "precondition"},
    {"slipped", "physics"},
    {"blocked", "physics"},
    {"fell", "physics"},
    {"slid_off", "physics"},
    {"no_free_spot", "sampling"},
}};

}  // namespace

const char* failure_code(Failure f) { return kFailures[static_cast<size_t>(f)].code; }
const char* failure_kind(Failure f) { return kFailures[static_cast<size_t>(f)].kind; }

const std::string& failure_metric(Failure f) {
  static const std::array<std::string, kNumFailures> keys = [] {
    std::array<std::string, kNumFailures> k;
    for (size_t i = 0; i < k.size(); ++i) k[i] = std::string("failure/") + kFailures[i].code;
    return k;
  }();
  return keys[static_cast<size_t>(f)];
}

}  // namespace lithe::world
