// A results folder's spec.yaml (the resolved spec lithe run wrote), read through the bounded
// YAML reader: what lithe report needs of it.
#ifndef LITHE_STUDY_SRC_FOLDER_SPEC_H_
#define LITHE_STUDY_SRC_FOLDER_SPEC_H_

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace lithe::study::detail {

struct FolderSpec {
  std::filesystem::path file;  // empty: the folder has no spec.yaml
  std::string text;            // its bytes
  YAML::Node root;
  std::string name, study;         // study: "scratch", "transfer", ... ("" without a spec.yaml)
  uint64_t transfer_episodes = 0;  // 0: no transfer block
  std::vector<uint64_t> windows;   // transfer.windows
  std::optional<uint64_t> resamples, seed, head_episodes;
  std::optional<double> reward_floor;
};

// Where two spec texts first differ, for messages: "line N: 'X' in <a_name>, 'Y' in <b_name>"
// ("" when they are the same).
std::string first_difference(const std::string& a, const std::string& b, const std::string& a_name,
                             const std::string& b_name);

// Throws what the bounded reader throws (a size or alias limit, a second document, malformed
// YAML), naming the file and line, and InvalidArgument for a value of the wrong type.
FolderSpec read_folder_spec(const std::filesystem::path& dir);

}  // namespace lithe::study::detail

#endif  // LITHE_STUDY_SRC_FOLDER_SPEC_H_
