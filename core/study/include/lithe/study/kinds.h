// The kinds of study a spec names (its `study` key, docs/specs.md) and the phases a study's runs
// belong to (the `study` column of curves.csv and failures.csv, results.json's run records), as
// enums; their names are what specs and files hold.
#ifndef LITHE_STUDY_KINDS_H_
#define LITHE_STUDY_KINDS_H_

#include <optional>
#include <string>
#include <vector>

namespace lithe::study {

enum class StudyKind { scratch, similarity, transfer, paper };

// What a study kind runs: scratch runs (scratch, transfer: its sources, paper) and transfer
// runs with their baselines (transfer, paper).
bool runs_scratch(StudyKind kind);
bool runs_transfer(StudyKind kind);

enum class Phase {
  scratch,     // a scratch run of the scratch study
  transfer,    // a transfer study's run: a scratch baseline (no source) or a transfer learner
  similarity,  // the similarity matrices (failures only: an encoder that failed)
  reference,   // a scratch activity's references: the random policy and the planner (no curves)
};

// Names as specs and files spell them; `name(StudyKind)` of every kind is in study_kinds().
const std::string& name(StudyKind kind);
const std::string& name(Phase phase);
// The kind or phase a name spells; nullopt for any other text.
std::optional<StudyKind> study_kind(const std::string& name);
std::optional<Phase> phase(const std::string& name);

}  // namespace lithe::study

#endif  // LITHE_STUDY_KINDS_H_
