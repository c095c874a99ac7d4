// The paper's claims checked against a study's results.json (docs/findings.md's generated
// section; `lithe findings DIR`): each claim with lithe's measurement, its interval and a
// verdict by a stated rule.
#ifndef LITHE_STUDY_FINDINGS_H_
#define LITHE_STUDY_FINDINGS_H_

#include <nlohmann/json.hpp>
#include <string>

namespace lithe::study {

// Which parts a section has: the paper's claims table, and the answer to "did similarity
// predict transfer?" per encoder (results.json's summary sentences).
struct FindingsParts {
  bool claims = true, similarity = true;
};

// The markdown section (no markers) for a results.json's content; `source` names it (the
// folder) in the section's first line. Claims whose activities the study lacks say "not in this
// study". Throws InvalidArgument when `results` is not a study's results.json.
std::string findings_markdown(const nlohmann::json& results, const std::string& source,
                              const FindingsParts& parts = {});

// The markers of a generated block: "<!-- lithe findings: begin ..." for the unnamed block,
// "<!-- lithe findings NAME: begin ..." for a named one (a document holds one block per study).
std::string findings_begin(const std::string& block = "");
std::string findings_end(const std::string& block = "");

// `document` with the text between block `block_name`'s markers replaced by `section` (markers
// kept); the markers appended when the document has none. Throws InvalidArgument when only one
// marker is there or they are out of order.
std::string replace_findings(const std::string& document, const std::string& section,
                             const std::string& block_name = "");

}  // namespace lithe::study

#endif  // LITHE_STUDY_FINDINGS_H_
