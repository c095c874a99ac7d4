// A reader of the safetensors format (an 8-byte little-endian header length, a JSON header
// {name: {dtype, shape, data_offsets}}, then the tensor bytes), as Hugging Face writes
// model.safetensors. Tensors are read one at a time, converted to float32 (from F32, F16 or
// BF16), so a base-size checkpoint is never held twice. Every inconsistency is an error naming
// the file and the tensor: a truncated or corrupt header, offsets outside the file or not
// matching the shape (sizes checked without overflow before anything is allocated), tensors
// whose bytes overlap or leave holes (the format's specification refuses both), an unsupported
// dtype.
#ifndef LITHE_PLUGINS_ENCODER_BERT_SAFETENSORS_H_
#define LITHE_PLUGINS_ENCODER_BERT_SAFETENSORS_H_

#include <cstdint>
#include <fstream>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace lithe::plugins::bert {

class SafetensorsFile {
 public:
  struct Entry {
    std::string dtype;
    std::vector<int64_t> shape;
    uint64_t begin = 0, end = 0;  // in the data section
  };

  explicit SafetensorsFile(std::string path);  // reads and checks the header

  bool has(const std::string& name) const { return entries_.count(name) != 0; }
  const std::map<std::string, Entry>& entries() const { return entries_; }
  const std::string& path() const { return path_; }
  // The tensor as float32, after checking that its shape is `shape`.
  std::vector<float> read(const std::string& name, const std::vector<int64_t>& shape);

 private:
  Entry checked_entry(const std::string& name, const nlohmann::json& t, uint64_t data_size) const;
  void check_layout(uint64_t data_size) const;

  std::string path_;
  std::ifstream in_;
  uint64_t data_start_ = 0;
  std::map<std::string, Entry> entries_;
};

std::string shape_text(const std::vector<int64_t>& shape);  // "[768, 3072]"

}  // namespace lithe::plugins::bert

#endif  // LITHE_PLUGINS_ENCODER_BERT_SAFETENSORS_H_
