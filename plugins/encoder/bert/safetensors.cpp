#include "safetensors.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace lithe::plugins::bert {

namespace {

constexpr uint64_t kMaxHeaderBytes = 100u << 20;  // the format's own limit

size_t dtype_size(const std::string& dtype) {
  if (dtype == "F32") return 4;
  if (dtype == "F16" || dtype == "BF16") return 2;
  return 0;
}

float half_to_float(uint16_t h) {
  const uint32_t sign = (h & 0x8000u) << 16;
  uint32_t exp = (h >> 10) & 0x1Fu, mant = h & 0x3FFu, bits;
  if (exp == 0x1F) {
    bits = sign | 0x7F800000u | (mant << 13);
  } else if (exp != 0) {
    bits = sign | ((exp + 112) << 23) | (mant << 13);
  } else if (mant == 0) {
    bits = sign;
  } else {  // subnormal: normalise
    exp = 113;
    while ((mant & 0x400u) == 0) {
      mant <<= 1;
      --exp;
    }
    bits = sign | (exp << 23) | ((mant & 0x3FFu) << 13);
  }
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

}  // namespace

std::string shape_text(const std::vector<int64_t>& shape) {
  std::string s = "[";
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + "]";
}

SafetensorsFile::SafetensorsFile(std::string path) : path_(std::move(path)) {
  std::error_code ec;
  const uint64_t file_size = std::filesystem::file_size(path_, ec);
  in_.open(path_, std::ios::binary);
  if (ec || !in_) throw std::runtime_error(path_ + ": cannot open the safetensors file");
  auto fail = [&](const std::string& what) { throw std::runtime_error(path_ + ": " + what); };
  unsigned char len_bytes[8];
  if (file_size < 8 || !in_.read(reinterpret_cast<char*>(len_bytes), 8))
    fail("truncated: shorter than the 8-byte header length");
  uint64_t header_len = 0;
  for (int i = 7; i >= 0; --i) header_len = (header_len << 8) | len_bytes[i];
  if (header_len > kMaxHeaderBytes || header_len > file_size - 8)
    fail("corrupt or truncated header: it claims " + std::to_string(header_len) +
         " bytes, the file has " + std::to_string(file_size - 8) + " after the length");
  std::string header(header_len, '\0');
  in_.read(header.data(), static_cast<std::streamsize>(header_len));
  data_start_ = 8 + header_len;
  const uint64_t data_size = file_size - data_start_;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(header);
  } catch (const nlohmann::json::exception& e) {
    fail(std::string("corrupt header (not JSON): ") + e.what());
  }
  if (!j.is_object()) fail("corrupt header: not a JSON object");
  for (const auto& [name, t] : j.items()) {
    if (name == "__metadata__") continue;
    try {
      entries_.emplace(name, checked_entry(name, t, data_size));
    } catch (const nlohmann::json::exception& ex) {
      fail("corrupt header: tensor '" + name + "': " + ex.what());
    }
  }
  check_layout(data_size);
}

// One tensor's header entry, its shape's byte count checked against its offsets without
// overflowing: a shape such as [2^60 + 89, 16] is refused here, before anything is allocated.
SafetensorsFile::Entry SafetensorsFile::checked_entry(const std::string& name,
                                                      const nlohmann::json& t,
                                                      uint64_t data_size) const {
  const std::string where = path_ + ": tensor '" + name + "': ";
  auto fail = [&](const std::string& what) { throw std::runtime_error(where + what); };
  Entry e;
  e.dtype = t.at("dtype").get<std::string>();
  e.shape = t.at("shape").get<std::vector<int64_t>>();
  const auto offsets = t.at("data_offsets").get<std::vector<uint64_t>>();
  if (offsets.size() != 2 || offsets[0] > offsets[1] || offsets[1] > data_size)
    fail("data_offsets outside the file's " + std::to_string(data_size) +
         " data bytes (truncated file?)");
  e.begin = offsets[0];
  e.end = offsets[1];
  const size_t bytes = dtype_size(e.dtype);
  if (bytes == 0) return e;  // refused when read, so that unused tensors of other types pass
  // The byte count, bounded by the data section's size at every step (no wrap-around).
  uint64_t count = bytes;
  for (int64_t d : e.shape) {
    if (d < 0) fail("negative dimension in shape " + shape_text(e.shape));
    if (d != 0 && count > data_size / static_cast<uint64_t>(d))
      fail("shape " + shape_text(e.shape) + " of " + e.dtype + " needs more bytes than the " +
           std::to_string(data_size) + " of the file's data section");
    count *= static_cast<uint64_t>(d);
  }
  if (count != e.end - e.begin)
    fail("shape " + shape_text(e.shape) + " of " + e.dtype + " needs " + std::to_string(count) +
         " bytes, data_offsets give " + std::to_string(e.end - e.begin));
  return e;
}

// The format's rule: the tensors' byte ranges cover the data section exactly, none overlapping
// another and no byte left over (which keeps a file from being two things at once). Overlaps
// are looked for first: a tensor moved over another's bytes leaves a hole too, and the overlap
// is the cause.
void SafetensorsFile::check_layout(uint64_t data_size) const {
  std::vector<std::pair<const std::string*, const Entry*>> order;
  for (const auto& [name, e] : entries_) order.emplace_back(&name, &e);
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
    return std::pair(a.second->begin, a.second->end) < std::pair(b.second->begin, b.second->end);
  });
  auto range = [](const Entry& e) {
    return "[" + std::to_string(e.begin) + ", " + std::to_string(e.end) + ")";
  };
  for (size_t i = 1; i < order.size(); ++i) {
    const auto& [name, e] = order[i];
    const auto& [before, b] = order[i - 1];
    if (e->begin < b->end)
      throw std::runtime_error(path_ + ": tensors '" + *before + "' " + range(*b) + " and '" +
                               *name + "' " + range(*e) +
                               " overlap in data_offsets (the format refuses overlapping tensors)");
  }
  uint64_t covered = 0;
  for (const auto& [name, e] : order) {
    if (e->begin > covered)
      throw std::runtime_error(path_ + ": data bytes [" + std::to_string(covered) + ", " +
                               std::to_string(e->begin) + ") belong to no tensor (before '" +
                               *name + "'; the format refuses holes)");
    covered = e->end;
  }
  if (covered != data_size)
    throw std::runtime_error(path_ + ": data bytes [" + std::to_string(covered) + ", " +
                             std::to_string(data_size) +
                             ") belong to no tensor (the format refuses trailing bytes)");
}

std::vector<float> SafetensorsFile::read(const std::string& name,
                                         const std::vector<int64_t>& shape) {
  auto it = entries_.find(name);
  if (it == entries_.end()) throw std::runtime_error(path_ + ": no tensor '" + name + "'");
  const Entry& e = it->second;
  const std::string where = path_ + ": tensor '" + name + "': ";
  const size_t bytes = dtype_size(e.dtype);
  if (bytes == 0)
    throw std::runtime_error(where + "dtype " + e.dtype +
                             " is not a float type this encoder reads (F32, F16, BF16)");
  if (e.shape != shape)
    throw std::runtime_error(where + "shape " + shape_text(e.shape) + ", the config needs " +
                             shape_text(shape));
  const size_t count = (e.end - e.begin) / bytes;
  std::vector<float> out(count);
  in_.seekg(static_cast<std::streamoff>(data_start_ + e.begin));
  if (bytes == 4) {
    in_.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(count * 4));
  } else {
    std::vector<uint16_t> raw(count);
    in_.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(count * 2));
    for (size_t i = 0; i < count; ++i) {
      if (e.dtype == "F16") {
        out[i] = half_to_float(raw[i]);
      } else {
        const uint32_t b = static_cast<uint32_t>(raw[i]) << 16;
        std::memcpy(&out[i], &b, 4);
      }
    }
  }
  if (!in_) throw std::runtime_error(where + "could not be read (truncated file?)");
  return out;
}

}  // namespace lithe::plugins::bert
