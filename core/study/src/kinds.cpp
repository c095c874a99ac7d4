#include "lithe/study/kinds.h"

#include <array>
#include <utility>

namespace lithe::study {

namespace {

const std::array<std::pair<StudyKind, std::string>, 4> kKinds{
    {{StudyKind::scratch, "scratch"},
     {StudyKind::similarity, "similarity"},
     {StudyKind::transfer, "transfer"},
     {StudyKind::paper, "paper"}}};
const std::array<std::pair<Phase, std::string>, 4> kPhases{{{Phase::scratch, "scratch"},
                                                            {Phase::transfer, "transfer"},
                                                            {Phase::similarity, "similarity"},
                                                            {Phase::reference, "reference"}}};

template <typename E, size_t N>
const std::string& name_in(const std::array<std::pair<E, std::string>, N>& table, E e) {
  for (const auto& [value, text] : table)
    if (value == e) return text;
  return table.front().second;  // unreachable: every enumerator is in its table
}

template <typename E, size_t N>
std::optional<E> value_in(const std::array<std::pair<E, std::string>, N>& table,
                          const std::string& text) {
  for (const auto& [value, t] : table)
    if (t == text) return value;
  return std::nullopt;
}

}  // namespace

bool runs_scratch(StudyKind kind) { return kind != StudyKind::similarity; }
bool runs_transfer(StudyKind kind) {
  return kind == StudyKind::transfer || kind == StudyKind::paper;
}

const std::string& name(StudyKind kind) { return name_in(kKinds, kind); }
const std::string& name(Phase phase) { return name_in(kPhases, phase); }
std::optional<StudyKind> study_kind(const std::string& name) { return value_in(kKinds, name); }
std::optional<Phase> phase(const std::string& name) { return value_in(kPhases, name); }

}  // namespace lithe::study
