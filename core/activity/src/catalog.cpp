#include "lithe/activity/catalog.h"

#include <dlfcn.h>
#include <link.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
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
  out.reserve(found.size());
  for (auto& [name, file] : found) out.push_back({name, std::move(file)});
  return out;
}

namespace {

namespace fs = std::filesystem;

// The file of the binary this code is linked into (the runner, a plugin, a test program), so
// the data is found beside the installation whatever the working directory.
fs::path this_binary() {
  Dl_info info;
  link_map* map = nullptr;
  if (dladdr1(reinterpret_cast<void*>(&this_binary), &info, reinterpret_cast<void**>(&map),
              RTLD_DL_LINKMAP) == 0 ||
      map == nullptr)
    return {};
  std::error_code ec;
  // The main program has no name in the link map (dladdr would give argv[0]).
  const fs::path file = map->l_name[0] == '\0' ? fs::read_symlink("/proc/self/exe", ec)
                                               : fs::weakly_canonical(map->l_name, ec);
  return ec ? fs::path{} : file;
}

// A data folder lithe can use: behavior100's activities and taxonomy there and readable.
bool usable(const fs::path& folder) {
  const fs::path data = folder / "behavior100";
  std::error_code ec;
  return fs::is_directory(data / "activities", ec) &&
         ::access((data / "activities").c_str(), R_OK | X_OK) == 0 &&
         ::access((data / "hierarchy_owned.json").c_str(), R_OK) == 0;
}

}  // namespace

fs::path data_folder() {
  const std::string expected =
      "a folder holding behavior100/activities/ and behavior100/hierarchy_owned.json";
  if (const char* set = std::getenv(kDataDirVariable); set != nullptr && *set != '\0') {
    if (usable(set)) return set;
    throw InvalidArgument(std::string(kDataDirVariable) + " is '" + set + "', which is not " +
                          expected +
                          " (or is unreadable); unset it to use the data installed "
                          "with lithe");
  }
  const fs::path binary = this_binary();
  std::string looked;
  // The installed layout, relative: from <prefix>/bin, from <prefix>/lib/lithe/plugins and from
  // the Python module's <prefix>/lib/python3/dist-packages/lithe.
  for (const char* relative :
       {LITHE_DATA_FROM_BINDIR, LITHE_DATA_FROM_PLUGINDIR, LITHE_DATA_FROM_PYTHONDIR}) {
    fs::path candidate = (binary.parent_path() / relative).lexically_normal();
    if (usable(candidate)) return candidate;
    looked += (looked.empty() ? "" : ", ") + candidate.string();
  }
  throw InvalidArgument("lithe's data folder was not found beside " +
                        (binary.empty() ? std::string("this program") : binary.string()) +
                        "; looked in " + looked + "; set " + kDataDirVariable + " to " + expected +
                        " (in a source checkout: its data/ folder)");
}

fs::path default_activities_folder() { return data_folder() / "behavior100" / "activities"; }
fs::path default_taxonomy_file() { return data_folder() / "behavior100" / "hierarchy_owned.json"; }

fs::path taxonomy_setting(const std::string& value) {
  if (value.empty()) return default_taxonomy_file();
  if (value == kNoTaxonomy) return {};
  return value;
}

}  // namespace lithe::activity
