#include "checkpoint.h"

#include <cstring>
#include <fstream>
#include <iterator>
#include <type_traits>

#include "lithe/sdk/error.h"

namespace lithe::ppo {

namespace {

constexpr char kMagic[8] = {'L', 'I', 'T', 'H', 'E', 'P', 'P', 'O'};

uint64_t fnv1a(const std::string& bytes) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

// Fields appended to a byte string; x86-64 and aarch64 are little-endian, which the file is.
class Writer {
 public:
  template <class T>
  void pod(T v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void str(const std::string& s) {
    pod<uint64_t>(s.size());
    out += s;
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    pod<uint64_t>(v.size());
    out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  std::string out;
};

class Reader {
 public:
  Reader(const std::string& bytes, const std::string& path) : in_(bytes), path_(path) {}
  template <class T>
  T pod() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, in_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  std::string str() {
    const auto n = pod<uint64_t>();
    need(n);
    std::string s = in_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  template <class T>
  std::vector<T> vec() {
    const auto n = pod<uint64_t>();
    if (n > (in_.size() - pos_) / sizeof(T)) fail("an array runs past the end of the payload");
    std::vector<T> v(n);
    // An empty vector's data() may be null, which memcpy must not get even for 0 bytes.
    if (n > 0) std::memcpy(v.data(), in_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    return v;
  }
  bool done() const { return pos_ == in_.size(); }
  [[noreturn]] void fail(const std::string& what) const {
    throw InvalidArgument(path_ + ": corrupt ppo checkpoint: " + what);
  }

 private:
  void need(size_t n) const {
    if (n > in_.size() - pos_) fail("a field runs past the end of the payload");
  }
  const std::string& in_;
  const std::string& path_;
  size_t pos_ = 0;
};

void write_params(Writer& w, const Params& p) {
  w.pod<uint64_t>(p.size());
  for (const auto& [name, value] : p.values()) {
    w.str(name);
    w.pod<uint32_t>(static_cast<uint32_t>(param_type_of(value)));
    std::visit(
        [&](const auto& v) {
          using V = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<V, std::string>) {
            w.str(v);
          } else if constexpr (std::is_same_v<V, std::vector<std::string>>) {
            w.pod<uint64_t>(v.size());
            for (const auto& s : v) w.str(s);
          } else if constexpr (std::is_same_v<V, bool>) {
            w.pod<uint8_t>(v ? 1 : 0);
          } else if constexpr (std::is_arithmetic_v<V>) {
            w.pod(v);
          } else {
            w.vec(v);
          }
        },
        value);
  }
}

Params read_params(Reader& r) {
  Params p;
  const auto n = r.pod<uint64_t>();
  for (uint64_t i = 0; i < n; ++i) {
    std::string name = r.str();
    switch (static_cast<ParamType>(r.pod<uint32_t>())) {
      case ParamType::Bool:
        p.set(name, r.pod<uint8_t>() != 0);
        break;
      case ParamType::Int:
        p.set(name, r.pod<int64_t>());
        break;
      case ParamType::Float:
        p.set(name, r.pod<double>());
        break;
      case ParamType::String:
        p.set(name, r.str());
        break;
      case ParamType::IntList:
        p.set(name, r.vec<int64_t>());
        break;
      case ParamType::FloatList:
        p.set(name, r.vec<double>());
        break;
      case ParamType::StringList: {
        std::vector<std::string> v(r.pod<uint64_t>());
        for (auto& s : v) s = r.str();
        p.set(name, std::move(v));
        break;
      }
      default:
        r.fail("unknown parameter type for '" + name + "'");
    }
  }
  return p;
}

void write_arch(Writer& w, const Architecture& a, uint32_t version) {
  w.pod(a.input_dim);
  w.vec(a.pi);
  w.vec(a.vf);
  w.pod<uint8_t>(a.share_features ? 1 : 0);
  w.pod(static_cast<int32_t>(a.activation));
  w.pod(a.n_primitives);
  w.pod(a.n_objects);
  w.pod(static_cast<int32_t>(a.object_head));
  w.pod(a.name_dim);
  if (version >= 2) w.pod<uint8_t>(a.joint_action ? 1 : 0);
}

Architecture read_arch(Reader& r, uint32_t version) {
  Architecture a;
  a.input_dim = r.pod<int32_t>();
  a.pi = r.vec<int32_t>();
  a.vf = r.vec<int32_t>();
  a.share_features = r.pod<uint8_t>() != 0;
  a.activation = static_cast<Activation>(r.pod<int32_t>());
  a.n_primitives = r.pod<int32_t>();
  a.n_objects = r.pod<int32_t>();
  a.object_head = static_cast<ObjectHead>(r.pod<int32_t>());
  a.name_dim = r.pod<int32_t>();
  if (version >= 2) a.joint_action = r.pod<uint8_t>() != 0;
  if (static_cast<int32_t>(a.activation) > 1 || static_cast<int32_t>(a.activation) < 0 ||
      static_cast<int32_t>(a.object_head) > 1 || static_cast<int32_t>(a.object_head) < 0)
    r.fail("unknown activation or object head");
  return a;
}

// The number of parameters of an architecture; a bad architecture is a corrupt file.
size_t parameter_count(Reader& r, const Architecture& a, size_t* tensors = nullptr) {
  try {
    const ActorCritic<float> shape(a);
    if (tensors) *tensors = shape.tensors().size();
    return shape.size();
  } catch (const std::invalid_argument& e) {
    r.fail(std::string("bad architecture: ") + e.what());
  }
}

}  // namespace

void save_checkpoint(const std::string& path, const Checkpoint& c, uint32_t version) {
  if (version != 1 && version != kCheckpointVersion)
    throw InvalidArgument(path + ": cannot write ppo checkpoint version " +
                          std::to_string(version));
  if (version == 1 && (c.arch.joint_action || c.transferred))
    throw InvalidArgument(path +
                          ": ppo checkpoint version 1 cannot hold a joint action head or a "
                          "transfer in progress");
  Writer w;
  write_arch(w, c.arch, version);
  write_params(w, c.hyperparameters);
  w.vec(c.params);
  w.vec(c.adam_m);
  w.vec(c.adam_v);
  w.vec(c.adam_steps);
  w.pod(c.num_timesteps);
  w.pod(c.episodes);
  w.pod(c.n_updates);
  w.pod(c.iterations);
  w.str(c.rng_state);
  w.pod(c.encoder_dim);
  w.pod(c.encoder_fingerprint);
  if (version >= 2) {
    w.pod<uint8_t>(c.transferred ? 1 : 0);
    const TransferOptions& t = c.transfer;
    w.pod<uint8_t>(t.keep_primitive_head ? 1 : 0);
    w.pod<uint8_t>(t.reset_value_head ? 1 : 0);
    w.pod(t.freeze_trunk_updates);
    w.pod(t.critic_warmup_updates);
    w.pod(t.kl_to_source);
    w.pod(t.kl_decay);
    w.pod(t.learning_rate);
    w.pod(c.updates_since_transfer);
    w.pod<uint8_t>(c.has_source ? 1 : 0);
    if (c.has_source) {
      write_arch(w, c.source_arch, version);
      w.vec(c.source_params);
    }
  }

  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw Error("cannot write " + path);
  out.write(kMagic, sizeof kMagic);
  const uint64_t length = w.out.size(), sum = fnv1a(w.out);
  out.write(reinterpret_cast<const char*>(&version), sizeof version);
  out.write(reinterpret_cast<const char*>(&length), sizeof length);
  out.write(w.out.data(), static_cast<std::streamsize>(w.out.size()));
  out.write(reinterpret_cast<const char*>(&sum), sizeof sum);
  if (!out) throw Error("writing " + path + " failed");
}

Checkpoint load_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidArgument("cannot read " + path);
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  constexpr size_t kHeader = sizeof kMagic + sizeof(uint32_t) + sizeof(uint64_t);
  if (file.size() < sizeof kMagic || std::memcmp(file.data(), kMagic, sizeof kMagic) != 0)
    throw InvalidArgument(path + " is not a ppo checkpoint (no LITHEPPO header)");
  if (file.size() < kHeader) throw InvalidArgument(path + ": truncated ppo checkpoint (header)");
  uint32_t version;
  uint64_t length;
  std::memcpy(&version, file.data() + sizeof kMagic, sizeof version);
  std::memcpy(&length, file.data() + sizeof kMagic + sizeof version, sizeof length);
  if (version < 1 || version > kCheckpointVersion)
    throw InvalidArgument(path + ": ppo checkpoint format version " + std::to_string(version) +
                          ", this learner reads versions 1 to " +
                          std::to_string(kCheckpointVersion));
  if (file.size() != kHeader + length + sizeof(uint64_t))
    throw InvalidArgument(path + ": truncated ppo checkpoint (" + std::to_string(file.size()) +
                          " bytes, the header announces " +
                          std::to_string(kHeader + length + sizeof(uint64_t)) + ")");
  const std::string payload = file.substr(kHeader, length);
  uint64_t sum;
  std::memcpy(&sum, file.data() + kHeader + length, sizeof sum);
  if (sum != fnv1a(payload)) throw InvalidArgument(path + ": ppo checkpoint checksum mismatch");

  Reader r(payload, path);
  Checkpoint c;
  c.arch = read_arch(r, version);
  c.hyperparameters = read_params(r);
  c.params = r.vec<float>();
  c.adam_m = r.vec<float>();
  c.adam_v = r.vec<float>();
  c.adam_steps = r.vec<int64_t>();
  c.num_timesteps = r.pod<uint64_t>();
  c.episodes = r.pod<uint64_t>();
  c.n_updates = r.pod<uint64_t>();
  c.iterations = r.pod<uint64_t>();
  c.rng_state = r.str();
  c.encoder_dim = r.pod<uint32_t>();
  c.encoder_fingerprint = r.pod<uint64_t>();
  if (version >= 2) {
    c.transferred = r.pod<uint8_t>() != 0;
    TransferOptions& t = c.transfer;
    t.keep_primitive_head = r.pod<uint8_t>() != 0;
    t.reset_value_head = r.pod<uint8_t>() != 0;
    t.freeze_trunk_updates = r.pod<int64_t>();
    t.critic_warmup_updates = r.pod<int64_t>();
    t.kl_to_source = r.pod<double>();
    t.kl_decay = r.pod<double>();
    t.learning_rate = r.pod<double>();
    c.updates_since_transfer = r.pod<uint64_t>();
    c.has_source = r.pod<uint8_t>() != 0;
    if (c.has_source) {
      c.source_arch = read_arch(r, version);
      c.source_params = r.vec<float>();
      if (c.source_params.size() != parameter_count(r, c.source_arch))
        r.fail("the source policy's weights do not match its architecture");
    }
  }
  if (!r.done()) r.fail("bytes left after the last field");
  size_t tensors = 0;
  const size_t n = parameter_count(r, c.arch, &tensors);
  if (c.params.size() != n || c.adam_m.size() != n || c.adam_v.size() != n ||
      c.adam_steps.size() != tensors)
    r.fail("weight or optimiser arrays do not match the architecture");
  return c;
}

}  // namespace lithe::ppo
