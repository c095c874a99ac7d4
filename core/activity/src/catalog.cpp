#include "lithe/activity/catalog.h"

#include <algorithm>
#include <map>

#include "lithe/sdk/error.h"

namespace lithe::activity {

std::vector<BddlFile> find_bddl_files(const std::vector<std::filesystem::path>& folders) {
  namespace fs = std::filesystem;
  std::map<std::string, fs::path> found;
  for (const auto& folder : folders) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
      throw InvalidArgument("BDDL folder '" + folder.string() + "' does not exist");
    if (fs::is_regular_file(folder / kProblemFileName, ec)) {
      const fs::path norm = folder.has_filename() ? folder : folder.parent_path();
      found.emplace(norm.filename().string(), folder / kProblemFileName);
      continue;
    }
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
      const fs::path problem = entry.path() / kProblemFileName;
      if (entry.is_directory(ec) && fs::is_regular_file(problem, ec))
        found.emplace(entry.path().filename().string(), problem);  // first folder wins
    }
  }
  std::vector<BddlFile> out;
  for (auto& [name, file] : found) out.push_back({name, std::move(file)});
  return out;
}

std::filesystem::path default_activities_folder() { return LITHE_DEFAULT_ACTIVITIES_DIR; }
std::filesystem::path default_taxonomy_file() { return LITHE_DEFAULT_TAXONOMY_FILE; }

}  // namespace lithe::activity
