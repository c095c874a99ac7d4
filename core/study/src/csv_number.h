// The text of a number in the files a run writes as it goes (episodes.csv, progress.csv) and in
// summary.csv: 10 significant digits. One formatter for all of them, since the curves are read
// back from episodes.csv and result.json records its checksum: another format would change
// every result and refuse every folder written before.
#ifndef LITHE_STUDY_SRC_CSV_NUMBER_H_
#define LITHE_STUDY_SRC_CSV_NUMBER_H_

#include <iomanip>
#include <sstream>
#include <string>

namespace lithe::study::detail {

inline std::string csv_number(double v) {
  std::ostringstream os;
  os << std::setprecision(10) << v;
  return os.str();
}

}  // namespace lithe::study::detail

#endif  // LITHE_STUDY_SRC_CSV_NUMBER_H_
