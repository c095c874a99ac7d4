// Reading what a study wrote, for the study tests here and the command-line tests in
// runner/test: a file's text, its lines, a fresh temporary folder, and every file of a results
// folder that holds results (to compare two folders byte for byte).
#ifndef LITHE_TESTS_STUDY_STUDY_FILES_H_
#define LITHE_TESTS_STUDY_STUDY_FILES_H_

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace lithe::test {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline size_t count_lines(const std::filesystem::path& p) {
  std::ifstream in(p);
  size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

// <temp>/lithe_<name>, empty (what an earlier test run left there is removed).
inline std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / ("lithe_" + name);
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

// A progress.csv without its time/ columns (time/fps, time/update_seconds, ...): they are wall
// and CPU clocks, the rest are the learner's numbers (or without the columns of other prefixes).
inline std::string without_timings(const std::string& csv,
                                   const std::vector<std::string>& prefixes = {"time/"}) {
  std::istringstream in(csv);
  std::string line, out;
  std::vector<bool> keep;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();  // a last empty cell
    if (keep.empty())
      for (const auto& c : cells)
        keep.push_back(std::none_of(prefixes.begin(), prefixes.end(),
                                    [&](const std::string& p) { return c.rfind(p, 0) == 0; }));
    bool first = true;
    for (size_t i = 0; i < cells.size(); ++i) {
      if (i < keep.size() && !keep[i]) continue;
      out += (first ? "" : ",") + cells[i];
      first = false;
    }
    out += "\n";
  }
  return out;
}

enum class Figures { kept, left_out };

// Every file of a study folder that holds results, by relative path: not the lock, not a run's
// result.json (it records wall_seconds), progress.csv without its clocks, and figures/ unless
// asked for.
inline std::map<std::string, std::string> result_files(const std::filesystem::path& out,
                                                       Figures figures = Figures::kept) {
  namespace fs = std::filesystem;
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    if (name == ".lock" || name == "result.json") continue;
    const std::string rel = fs::relative(e.path(), out).string();
    if (figures == Figures::left_out && rel.rfind("figures/", 0) == 0) continue;
    files[rel] = name == "progress.csv" ? without_timings(slurp(e.path())) : slurp(e.path());
  }
  return files;
}

}  // namespace lithe::test

#endif  // LITHE_TESTS_STUDY_STUDY_FILES_H_
