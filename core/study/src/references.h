// A study's references beside Table 1 (docs/analysis.md, "References"): the planner's record
// as JSON (the fields of `lithe solve --json`), the folder's input file references.json, the
// entries of results.json's `references`, and the text the report and `lithe findings` show.
#ifndef LITHE_STUDY_SRC_REFERENCES_H_
#define LITHE_STUDY_SRC_REFERENCES_H_

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lithe/study/analysis.h"

namespace lithe::study::detail {

// The planner's outcome from its record (world::solution_json's fields, or a subset of them).
PlannerOutcome planner_outcome(const nlohmann::json& record);
nlohmann::ordered_json planner_record(const PlannerOutcome& p);

// <dir>/references.json: every reference with its random policy's episodes (written only when
// there are references; an earlier one removed otherwise). Read back when present; errors
// name the file.
void write_references(const std::filesystem::path& dir, const std::vector<Reference>& refs);
std::vector<Reference> read_references(const std::filesystem::path& dir);

// results.json's `references.<activity>` and back.
nlohmann::ordered_json reference_json(const ReferenceResult& r);
ReferenceResult reference_from_json(const std::string& activity, const nlohmann::json& j);

// The report's cells: "-31.2 [-33.0, -29.4], 1% success" and "17 steps (return 200.0)", or
// "–" with the reason.
std::string random_policy_text(const ReferenceResult& r);
std::string planner_text(const PlannerOutcome& p);

}  // namespace lithe::study::detail

#endif  // LITHE_STUDY_SRC_REFERENCES_H_
