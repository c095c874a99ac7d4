// A plugin descriptor decoded from fuzzer bytes, with everything it points to. The memory is
// honest (every pointer points at as much as its count says, or is null), as a plugin's own
// memory would be; what the bytes choose is every value: versions, sizes, kind, names, api
// table sizes and missing functions, parameter specs with any types, defaults, bounds and
// choices. Exhausted bytes decode to a valid descriptor, so an empty input is accepted.
//
// Shared by tests/fuzz/descriptor_fuzz.cpp and the replay of the kept inputs
// (core/host/test/descriptor_replay_test.cpp).
#ifndef LITHE_TESTS_FUZZ_DESCRIPTOR_INPUT_H_
#define LITHE_TESTS_FUZZ_DESCRIPTOR_INPUT_H_

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <deque>
#include <string>
#include <vector>

#include "lithe/sdk/abi.h"
#include "lithe/sdk/bridge.h"

namespace lithe::fuzz {

class Bytes {
 public:
  Bytes(const uint8_t* data, size_t size) : p_(data), n_(size) {}
  uint8_t u8(uint8_t fallback = 0) {
    if (n_ == 0) return fallback;
    --n_;
    return *p_++;
  }
  uint32_t u32(uint32_t fallback) { return static_cast<uint32_t>(raw(4, fallback)); }
  uint64_t u64(uint64_t fallback) { return raw(8, fallback); }
  double f64(double fallback) {
    const uint64_t bits = raw(8, 0);
    if (bits == 0) return fallback;
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }
  bool empty() const { return n_ == 0; }
  // Up to 31 bytes; "fuzzed" when the input has run out.
  std::string str() {
    if (n_ == 0) return "fuzzed";
    const size_t len = std::min<size_t>(u8() % 32, n_);
    std::string s(reinterpret_cast<const char*>(p_), len);
    p_ += len;
    n_ -= len;
    return s;
  }

 private:
  uint64_t raw(size_t k, uint64_t fallback) {
    if (n_ < k) return fallback;
    uint64_t v = 0;
    std::memcpy(&v, p_, k);
    p_ += k;
    n_ -= k;
    return v;
  }
  const uint8_t* p_;
  size_t n_;
};

struct FuzzedDescriptor {
  lithe_plugin_descriptor d{};
  std::deque<std::string> strings;  // a deque: c_str()s stay put as it grows
  std::deque<std::vector<lithe_str>> str_lists;
  std::deque<std::vector<int64_t>> int_lists;
  std::deque<std::vector<double>> real_lists;
  std::vector<lithe_param_spec> specs;
  // Room for any kind's api table: a descriptor whose kind and table disagree reads in bounds.
  alignas(
      8) unsigned char api[std::max({sizeof(lithe_simulator_api), sizeof(lithe_activity_api),
                                     sizeof(lithe_encoder_api), sizeof(lithe_learner_api)})] = {};

  const char* keep(std::string s) {
    strings.push_back(std::move(s));
    return strings.back().c_str();
  }
  lithe_str keep_str(std::string s) {
    const char* c = keep(std::move(s));
    return lithe_str{c, strings.back().size()};
  }
};

namespace detail {

// Fills a function slot with one that fails (the checks never call it).
template <class R, class... A>
void never(R (*&fn)(A...)) {
  fn = [](A...) -> R { return static_cast<R>(LITHE_ERROR_RUNTIME); };
}

// The kind's full api table (every function present), as a plugin's macro makes it.
template <class Api>
void put_api(FuzzedDescriptor& f, Api a) {
  std::memcpy(f.api, &a, sizeof a);
}

inline void fill_api(FuzzedDescriptor& f, uint32_t kind) {
  switch (kind) {
    case LITHE_KIND_SIMULATOR: {
      auto a = bridge::simulator_api_base();
      never(a.create);
      put_api(f, a);
      break;
    }
    case LITHE_KIND_ACTIVITY: {
      auto a = bridge::activity_api_base();
      never(a.create);
      never(a.list);
      put_api(f, a);
      break;
    }
    case LITHE_KIND_ENCODER: {
      auto a = bridge::encoder_api_base();
      never(a.create);
      put_api(f, a);
      break;
    }
    default: {
      auto a = bridge::learner_api_base();
      never(a.create);
      put_api(f, a);
      break;
    }
  }
}

inline uint64_t api_size_of(uint32_t kind) {
  switch (kind) {
    case LITHE_KIND_SIMULATOR:
      return sizeof(lithe_simulator_api);
    case LITHE_KIND_ACTIVITY:
      return sizeof(lithe_activity_api);
    case LITHE_KIND_ENCODER:
      return sizeof(lithe_encoder_api);
    default:
      return sizeof(lithe_learner_api);
  }
}

inline lithe_value value(FuzzedDescriptor& f, Bytes& in, uint32_t type) {
  lithe_value v{};
  v.type = type;
  v.boolean = static_cast<int32_t>(in.u8() % 3);  // 2: neither 0 nor 1
  v.integer = static_cast<int64_t>(in.u64(0));
  v.real = in.f64(0.5);
  v.string = f.keep_str(in.str());
  const uint8_t count = in.u8() % 5;
  const bool null_list = (in.u8() & 7) == 7;  // a null list with a count
  f.int_lists.emplace_back();
  f.real_lists.emplace_back();
  f.str_lists.emplace_back();
  for (uint8_t i = 0; i < count; ++i) {
    f.int_lists.back().push_back(static_cast<int64_t>(in.u64(i)));
    f.real_lists.back().push_back(in.f64(i));
    f.str_lists.back().push_back(f.keep_str(in.str()));
  }
  v.count = count;
  v.ints = null_list ? nullptr : f.int_lists.back().data();
  v.reals = null_list ? nullptr : f.real_lists.back().data();
  v.strings = null_list ? nullptr : f.str_lists.back().data();
  return v;
}

}  // namespace detail

// Decodes `data` into `f` (a fresh FuzzedDescriptor).
inline void decode(const uint8_t* data, size_t size, FuzzedDescriptor& f) {
  Bytes in(data, size);
  const uint8_t flags = in.u8();
  lithe_plugin_descriptor& d = f.d;
  d.abi_version = (flags & 1) ? in.u32(LITHE_SDK_ABI_VERSION) : LITHE_SDK_ABI_VERSION;
  d.descriptor_size =
      static_cast<uint32_t>(sizeof(lithe_plugin_descriptor)) + ((flags & 2) ? in.u8() % 17 : 0);
  d.descriptor_align =
      static_cast<uint32_t>(alignof(lithe_plugin_descriptor)) + ((flags & 4) ? in.u8() % 9 : 0);
  d.kind = (flags & 8) ? in.u32(LITHE_KIND_ENCODER) : 1u + in.u8(2) % 4u;
  const uint8_t names = in.u8();
  d.short_name = (names & 1) ? nullptr : f.keep((names & 2) ? in.str() : "fuzzed");
  d.long_name = (names & 4) ? nullptr : f.keep(in.str());
  d.version = (names & 8) ? nullptr : f.keep(in.str());
  d.description = (names & 16) ? nullptr : f.keep(in.str());

  // The api table: the kind's (or, by a bit, another kind's), with sizes and functions the
  // bytes may break.
  const uint8_t api_flags = in.u8();
  const uint32_t table_kind = (api_flags & 1) ? 1u + in.u8() % 4u : d.kind;
  detail::fill_api(f, table_kind);
  d.api = (api_flags & 2) ? nullptr : f.api;
  d.api_size = detail::api_size_of(table_kind) + ((api_flags & 4) ? in.u8() % 9 : 0);
  if (api_flags & 8) {
    uint32_t s = 0;
    std::memcpy(&s, f.api, sizeof s);
    s += 1 + in.u8() % 8;
    std::memcpy(f.api, &s, sizeof s);
  }
  if (api_flags & 16) {
    // Null one function pointer: slot k after the two header words.
    const size_t slots = (detail::api_size_of(table_kind) - 8) / sizeof(void*);
    const size_t k = in.u8() % slots;
    std::memset(f.api + 8 + k * sizeof(void*), 0, sizeof(void*));
  }

  // The parameter specification.
  const uint8_t n_params = in.u8() % 6;
  for (uint8_t i = 0; i < n_params && !in.empty(); ++i) {
    lithe_param_spec s{};
    const uint8_t pf = in.u8();
    s.name = (pf & 1) ? nullptr : f.keep((pf & 2) ? in.str() : "p" + std::to_string(i));
    s.type = (pf & 4) ? in.u8() % 9 : 1u + in.u8() % 7u;
    s.flags = (pf & 8) ? in.u32(0) : 0u;
    s.doc = (pf & 16) ? nullptr : f.keep(in.str());
    s.default_value = detail::value(f, in, (pf & 32) ? in.u8() % 9 : s.type);
    const uint8_t cf = in.u8();
    if (cf & 1) {
      f.str_lists.emplace_back();
      const uint8_t nc = in.u8() % 5;
      for (uint8_t k = 0; k < nc; ++k) f.str_lists.back().push_back(f.keep_str(in.str()));
      s.n_choices = nc;
      s.choices = (cf & 2) ? nullptr : f.str_lists.back().data();
    }
    s.has_min = (cf & 4) ? 1 : 0;
    s.has_max = (cf & 8) ? 1 : 0;
    s.min = in.f64(0.0);
    s.max = in.f64(1.0);
    f.specs.push_back(s);
  }
  d.n_params = f.specs.size();
  d.params = f.specs.empty() ? nullptr : f.specs.data();
  // A count with no table, as a plugin with a broken spec could hand over.
  if ((flags & 16) && d.params == nullptr) d.n_params = in.u8() % 4;
}

}  // namespace lithe::fuzz

#endif  // LITHE_TESTS_FUZZ_DESCRIPTOR_INPUT_H_
