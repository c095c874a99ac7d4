// A run's own inputs (docs/specs.md, "Growing a study"): what its numbers depend on, and nothing
// else of the spec, so a study that grows (more seeds, variants, targets, sources, windows)
// reuses every run whose inputs did not change. result.json records them and their digest.
#ifndef LITHE_STUDY_SRC_RUN_INPUTS_H_
#define LITHE_STUDY_SRC_RUN_INPUTS_H_

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "lithe/host/registry.h"
#include "lithe/study/spec.h"

namespace lithe::study::detail {

// A plugin as provenance records it: name, version, the library's digest and the checksums of
// the files its parameters name (no parameters).
nlohmann::json plugin_identity(Kind kind, const PluginChoice& choice, const host::Registry& reg);

// The parts of the inputs every run of a study shares, made once per study (the plugin
// libraries' digests and the files their parameters name are read once, not per run).
struct InputBlocks {
  nlohmann::json common;  // lithe and SDK versions, simulator, encoder, learner, taxonomy
  std::map<std::string, nlohmann::json> activities;  // by label: plugin identity and params
  const host::PluginLibrary* learner = nullptr;
  // The references' learner (`random`, unmasked) and planner: null when the study has none.
  nlohmann::json reference_learner;
  const host::PluginLibrary* random = nullptr;
};
// The learner of a scratch activity's reference run, and its planner's search budget
// (docs/specs.md, "References"): the same for every study, so the inputs record them.
constexpr const char* kReferenceLearner = "random";
constexpr size_t kReferencePlanStates = 400000;
InputBlocks input_blocks(const Spec& spec, const host::Registry& reg);

// One run's inputs: the shared blocks, its activity's, the learner's parameters with the run's
// seed, the budget, and for a transfer run the variant's init_from options (the source policy
// is known only after the scratch runs: result.json records its checksum beside). A reference
// run's: the random learner's instead of the study's, no encoder (the policy reads no text),
// and the planner's budget.
struct RunInputsOf {
  const std::string& activity;
  const Params& learner;
  int64_t seed;
  uint64_t episodes, steps;
  const Params* init_options;  // transfer runs only
  bool reference = false;
};
nlohmann::json run_inputs(const InputBlocks& blocks, const RunInputsOf& run);
std::string inputs_digest(const nlohmann::json& inputs);

// Where two inputs first differ, for messages: "learner.params.seed: 3, now 4" ("" if equal).
std::string first_input_difference(const nlohmann::json& recorded, const nlohmann::json& now);

}  // namespace lithe::study::detail

#endif  // LITHE_STUDY_SRC_RUN_INPUTS_H_
