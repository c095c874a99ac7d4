// The paper's claims checked against a study's results.json (docs/findings.md's generated
// section; `lithe findings DIR`): each claim with lithe's measurement, its interval and a
// verdict by a stated rule.
#ifndef LITHE_STUDY_FINDINGS_H_
#define LITHE_STUDY_FINDINGS_H_

#include <nlohmann/json.hpp>
#include <string>

namespace lithe::study {

// The markdown section (no markers) for a results.json's content; `source` names it (the
// folder) in the section's first line. Claims whose activities the study lacks say "not in this
// study". Throws InvalidArgument when `results` is not a study's results.json.
std::string findings_markdown(const nlohmann::json& results, const std::string& source);

// `document` with the text between kFindingsBegin and kFindingsEnd replaced by `section`
// (markers kept); the markers appended when the document has none. Throws InvalidArgument when
// only one marker is there or they are out of order.
constexpr const char* kFindingsBegin = "<!-- lithe findings: begin (generated, do not edit) -->";
constexpr const char* kFindingsEnd = "<!-- lithe findings: end -->";
std::string replace_findings(const std::string& document, const std::string& section);

}  // namespace lithe::study

#endif  // LITHE_STUDY_FINDINGS_H_
