#include "checkpoint.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <type_traits>
#include <utility>

#include "lithe/sdk/error.h"

namespace lithe::ppo {

namespace {

constexpr char kMagic[8] = {'L', 'I', 'T', 'H', 'E', 'P', 'P', 'O'};
constexpr size_t kHeader = sizeof kMagic + sizeof(uint32_t) + sizeof(uint64_t);

uint64_t fnv1a(const std::string& bytes) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

template <class T>
constexpr bool kIsVector = false;
template <class T, class A>
constexpr bool kIsVector<std::vector<T, A>> = true;

// How each kind of field is stored: bools as one byte, enums as their int32, numbers as
// themselves, strings and arrays as a u64 count and the elements, parameters as a count and
// (name, type tag, value) triples. x86-64 and aarch64 are little-endian, which the file is.
class Writer {
 public:
  template <class T>
  void field(const T& v) {
    if constexpr (std::is_same_v<T, bool>) {
      field<uint8_t>(v ? 1 : 0);
    } else if constexpr (std::is_enum_v<T>) {
      field(static_cast<std::underlying_type_t<T>>(v));
    } else if constexpr (std::is_arithmetic_v<T>) {
      out.append(reinterpret_cast<const char*>(&v), sizeof v);
    } else if constexpr (std::is_same_v<T, std::string>) {
      field<uint64_t>(v.size());
      out += v;
    } else if constexpr (std::is_same_v<T, Params>) {
      field<uint64_t>(v.size());
      for (const auto& [name, value] : v.values()) {
        field(name);
        field(static_cast<uint32_t>(param_type_of(value)));
        std::visit([this](const auto& x) { this->field(x); }, value);
      }
    } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
      field<uint64_t>(v.size());
      for (const auto& s : v) field(s);
    } else {
      static_assert(kIsVector<T> && std::is_arithmetic_v<typename T::value_type>);
      field<uint64_t>(v.size());
      if (!v.empty()) out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(v[0]));
    }
  }
  void field(const std::mt19937_64& rng) {
    std::ostringstream text;
    text << rng;
    field(text.str());
  }
  std::string out;
};

// The same fields read back; anything that runs past the payload is a corrupt file.
class Reader {
 public:
  Reader(const std::string& bytes, const std::string& path) : in_(bytes), path_(path) {}
  template <class T>
  void field(T& v) {
    if constexpr (std::is_same_v<T, bool>) {
      v = pod<uint8_t>() != 0;
    } else if constexpr (std::is_enum_v<T>) {
      v = static_cast<T>(pod<std::underlying_type_t<T>>());
    } else if constexpr (std::is_arithmetic_v<T>) {
      v = pod<T>();
    } else if constexpr (std::is_same_v<T, std::string>) {
      const size_t n = count(1);
      v = in_.substr(pos_, n);
      pos_ += n;
    } else if constexpr (std::is_same_v<T, Params>) {
      v = Params();
      for (size_t i = count(sizeof(uint64_t) + sizeof(uint32_t)); i > 0; --i) {
        std::string name;
        field(name);
        ParamValue value = blank(pod<uint32_t>(), name);
        std::visit([this](auto& x) { this->field(x); }, value);
        v.set(std::move(name), std::move(value));
      }
    } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
      v.resize(count(sizeof(uint64_t)));
      for (auto& s : v) field(s);
    } else {
      static_assert(kIsVector<T> && std::is_arithmetic_v<typename T::value_type>);
      v.resize(count(sizeof(v[0])));
      // An empty vector's data() may be null, which memcpy must not get even for 0 bytes.
      if (!v.empty()) std::memcpy(v.data(), in_.data() + pos_, v.size() * sizeof(v[0]));
      pos_ += v.size() * sizeof(v[0]);
    }
  }
  void field(std::mt19937_64& rng) {
    std::string text;
    field(text);
    std::istringstream in(text);
    in >> rng;
    if (!in) fail("the random generator's state is not a std::mt19937_64 state");
  }
  bool done() const { return pos_ == in_.size(); }
  size_t remaining() const { return in_.size() - pos_; }
  [[noreturn]] void fail(const std::string& what) const {
    throw InvalidArgument(path_ + ": corrupt ppo checkpoint: " + what);
  }

 private:
  template <class T>
  T pod() {
    if (sizeof(T) > in_.size() - pos_) fail("a field runs past the end of the payload");
    T v;
    std::memcpy(&v, in_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  // A count of elements of at least `bytes` each that must fit in the rest of the payload
  // (a corrupt count fails here instead of allocating).
  size_t count(size_t bytes) {
    const auto n = pod<uint64_t>();
    if (n > (in_.size() - pos_) / bytes) fail("an array runs past the end of the payload");
    return static_cast<size_t>(n);
  }
  // A value of the type a tag names (ParamType = the variant's alternative index + 1).
  ParamValue blank(uint32_t tag, const std::string& name) const {
    if (tag < 1 || tag > std::variant_size_v<ParamValue>)
      fail("unknown parameter type for '" + name + "'");
    return blank_of(tag - 1, std::make_index_sequence<std::variant_size_v<ParamValue>>());
  }
  template <size_t... I>
  static ParamValue blank_of(size_t index, std::index_sequence<I...> /*unused*/) {
    ParamValue v;
    ((I == index ? (void)v.emplace<I>() : (void)0), ...);
    return v;
  }
  const std::string& in_;
  const std::string& path_;
  size_t pos_ = 0;
};

// Everything that differs between format versions. Version 2 added the joint action head flag
// (after the architecture's other fields) and a transfer in progress (at the end of the
// payload); a version 1 file is read as a factored policy with no transfer.
struct Format {
  uint32_t version;
  bool has_joint_flag() const { return version >= 2; }
  bool has_transfer() const { return version >= 2; }
  // Why this version cannot hold `c`, or nothing.
  std::optional<std::string> cannot_hold(const LearnerState& s) const {
    const bool joint = s.policy && s.policy->arch().joint_action;
    if ((joint && !has_joint_flag()) || (s.transferred && !has_transfer()))
      return "ppo checkpoint version " + std::to_string(version) +
             " cannot hold a joint action head or a transfer in progress";
    return std::nullopt;
  }
};

// A network is stored as its architecture's fields and, later in the payload, its weights.
// Writing a state always has a policy (save() refuses before one exists).
template <class IO, class A>
void arch_fields(IO& io, A& a, Format f) {
  io.field(a.input_dim);
  io.field(a.pi);
  io.field(a.vf);
  io.field(a.share_features);
  io.field(a.activation);
  io.field(a.n_primitives);
  io.field(a.n_objects);
  io.field(a.object_head);
  io.field(a.name_dim);
  if (f.has_joint_flag()) io.field(a.joint_action);
}

void architecture(Writer& w, const std::optional<ActorCritic<float>>& net, Format f) {
  arch_fields(w, net->arch(), f);
}

void weights(Writer& w, const std::optional<ActorCritic<float>>& net, const char* /*what*/) {
  w.field(net->params());
}

// Reads an architecture and makes its network, after checking that every tensor it declares
// fits in what is left of the file (its weights must follow): a corrupt or hostile size fails
// here, naming the tensor and the fields it comes from, instead of allocating gigabytes.
void architecture(Reader& r, std::optional<ActorCritic<float>>& net, Format f) {
  Architecture a;
  arch_fields(r, a, f);
  const auto activation = static_cast<int32_t>(a.activation);
  const auto head = static_cast<int32_t>(a.object_head);
  if (activation < 0 || activation > 1 || head < 0 || head > 1)
    r.fail("unknown activation or object head");
  bool sizes_ok = a.n_primitives >= 0 && a.n_objects >= 0 && a.name_dim >= 0;
  for (const auto* widths : {&a.pi, &a.vf})
    for (int32_t w : *widths) sizes_ok = sizes_ok && w > 0;
  if (!sizes_ok) r.fail("a width below 1 or a head size below 0 in the architecture");
  std::vector<Tensor> tensors;
  try {
    tensors = ActorCritic<float>::layout(a);
  } catch (const std::invalid_argument& e) {
    r.fail(std::string("bad architecture: ") + e.what());
  }
  // Each tensor's size is a product of two int32 fields, so it cannot overflow 64 bits; the
  // running total stays below the file's size.
  const uint64_t room = r.remaining() / sizeof(float);
  uint64_t total = 0;
  for (const Tensor& t : tensors) {
    total += t.size();
    if (t.size() > room || total > room)
      r.fail("the architecture (input_dim " + std::to_string(a.input_dim) + ", pi " +
             widths_text(a.pi) + ", vf " + widths_text(a.vf) + ", " +
             std::to_string(a.n_primitives) + " primitives, " + std::to_string(a.n_objects) +
             " objects, name_dim " + std::to_string(a.name_dim) +
             ") declares more weights than the file holds: up to " + t.name + " (" +
             std::to_string(t.rows) + " x " + std::to_string(t.cols) + ") they need " +
             std::to_string(total * sizeof(float)) + " bytes, " + std::to_string(r.remaining()) +
             " are left");
  }
  net.emplace(a);
}

void weights(Reader& r, std::optional<ActorCritic<float>>& net, const char* what) {
  Buffer<float> w;
  r.field(w);
  if (w.size() != net->size()) r.fail(what);
  net->params() = std::move(w);
}

// The payload's fields in file order, written (IO = Writer, const state) and read
// (IO = Reader) by the same lines, so the two cannot drift apart.
template <class IO, class S>
void payload_fields(IO& io, S& s, Format f) {
  architecture(io, s.policy, f);
  io.field(s.hyperparameters);
  weights(io, s.policy, "weight or optimiser arrays do not match the architecture");
  io.field(s.adam.m);
  io.field(s.adam.v);
  io.field(s.adam.steps);
  io.field(s.num_timesteps);
  io.field(s.episodes);
  io.field(s.n_updates);
  io.field(s.iterations);
  io.field(s.rng);
  io.field(s.encoder_dim);
  io.field(s.encoder_fingerprint);
  if (!f.has_transfer()) return;
  io.field(s.transferred);
  auto& t = s.transfer;
  io.field(t.keep_primitive_head);
  io.field(t.reset_value_head);
  io.field(t.freeze_trunk_updates);
  io.field(t.critic_warmup_updates);
  io.field(t.kl_to_source);
  io.field(t.kl_decay);
  io.field(t.learning_rate);
  io.field(s.updates_since_transfer);
  bool has_source = s.source.has_value();
  io.field(has_source);
  if (has_source) {
    architecture(io, s.source, f);
    weights(io, s.source, "the source policy's weights do not match its architecture");
  }
}

// Writes every byte or throws naming the file and the OS's reason (a full disk: ENOSPC).
void write_whole(const std::string& path, const std::string& bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error("cannot write " + path + ": " + std::strerror(errno));
  int err = 0;
  for (size_t done = 0; done < bytes.size() && err == 0;) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n >= 0)
      done += static_cast<size_t>(n);
    else if (errno != EINTR)
      err = errno;
  }
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err != 0) throw Error("writing " + path + " failed: " + std::strerror(err));
}

}  // namespace

void save_checkpoint(const std::string& path, const LearnerState& s, uint32_t version) {
  if (version < 1 || version > kCheckpointVersion)
    throw InvalidArgument(path + ": cannot write ppo checkpoint version " +
                          std::to_string(version));
  const Format format{version};
  if (auto why = format.cannot_hold(s)) throw InvalidArgument(path + ": " + *why);
  if (!s.policy) throw StateError(path + ": a ppo state without a policy cannot be saved");
  Writer w;
  payload_fields(w, s, format);
  std::string file(kMagic, sizeof kMagic);
  const uint64_t length = w.out.size(), sum = fnv1a(w.out);
  file.append(reinterpret_cast<const char*>(&version), sizeof version);
  file.append(reinterpret_cast<const char*>(&length), sizeof length);
  file += w.out;
  file.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  write_whole(path, file);
}

LearnerState load_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidArgument("cannot read " + path);
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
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
  // Compared without adding to `length`, which a corrupt header could make overflow.
  const size_t body = file.size() - kHeader;  // payload and checksum
  const bool short_file = body < sizeof(uint64_t) || length > body - sizeof(uint64_t);
  if (short_file || length != body - sizeof(uint64_t))
    throw InvalidArgument(
        path + ": " +
        (short_file ? "truncated ppo checkpoint" : "ppo checkpoint with bytes after its checksum") +
        " (" + std::to_string(file.size()) + " bytes, the header announces a payload of " +
        std::to_string(length) + " bytes)");
  const std::string payload = file.substr(kHeader, length);
  uint64_t sum;
  std::memcpy(&sum, file.data() + kHeader + length, sizeof sum);
  if (sum != fnv1a(payload)) throw InvalidArgument(path + ": ppo checkpoint checksum mismatch");

  Reader r(payload, path);
  LearnerState s;
  payload_fields(r, s, Format{version});
  if (!r.done()) r.fail("bytes left after the last field");
  const size_t n = s.policy->size();
  if (s.adam.m.size() != n || s.adam.v.size() != n ||
      s.adam.steps.size() != s.policy->tensors().size())
    r.fail("weight or optimiser arrays do not match the architecture");
  return s;
}

}  // namespace lithe::ppo
