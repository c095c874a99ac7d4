// Helpers shared by the report's writers (report.cpp) and its figures (report_figures.cpp).
#ifndef LITHE_STUDY_SRC_REPORT_UTIL_H_
#define LITHE_STUDY_SRC_REPORT_UTIL_H_

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "lithe/study/analysis.h"

namespace lithe::study::detail {

// A measure in results.json: NaN (not measured) as null, and back.
nlohmann::ordered_json json_number(double v);
double json_real(const nlohmann::json& v);
// An estimate as results.json writes it, {mean, ci_low, ci_high}, and back (absent keys NaN).
nlohmann::ordered_json estimate_json(const stats::Estimate& e);
stats::Estimate estimate_of(const nlohmann::json& j);

// Makes `path`'s folder and writes `text` there with host::write_file_atomic: complete or
// absent, synced; a failure is a host::WriteError naming the file and the OS error.
void write_atomically(const std::filesystem::path& path, const std::string& text);

// The stem of a file made of names (a figure, a matrix, a figure's data): at most 120
// characters, so that every file lithe derives from names of up to 200 characters (two in a
// figure's) stays well under the file system's 255. A longer stem keeps its first characters and
// ends in "~" and 16 hex digits of the whole stem's SHA-256: still unique, the same every time.
std::string file_stem(const std::string& stem);

// A number for files: shortest round-trip-safe text ("" for NaN in CSV, "nan" in labels).
std::string number(double v);
// A number for people, with `digits` after the point; "–" for NaN.
std::string fixed(double v, int digits);
// "1.12 [0.90, 1.31]".
std::string with_interval(const stats::Estimate& e, int digits);

// The paper's short name of an activity ("food" for storing_food), else the name itself.
std::string short_name(const std::string& activity);

// The scratch learners of one activity or the transfer learners of one (source, target,
// variant), mean and min..max over runs of a trailing moving average.
struct Band {
  std::vector<double> mean, low, high;  // per episode, over the runs that reached it
};
Band curve_band(const StudyData& data, Phase study, const std::string& source,
                const std::string& target, const std::string& variant, size_t smoothing);

}  // namespace lithe::study::detail

#endif  // LITHE_STUDY_SRC_REPORT_UTIL_H_
