// Sweeps (docs/specs.md, "Sweeps"): a spec's `sweep` block names spec keys and the values to try,
// as a grid (every combination) or a seeded random draw, and expands into one study per
// setting, each loaded and checked like a plain spec:
//
//   sweep:
//     mode: random                      # grid (default) or random
//     samples: 4                        # random: the settings drawn
//     seed: 0                           # random: the draw's seed
//     keys:
//       learner.learning_rate: {log_uniform: [0.0001, 0.01]}
//       transfer.variants.paper.kl_to_source: [0.0, 0.1]
//
// A setting is a study of its own in <out>/settings/setting_<k>/ (spec.yaml, runs, results.json,
// report); its runs share one thread pool and the MPI ranks with every other setting's
// (run_sweep). <out>/results.json names the best setting per activity with its seed spread.
#ifndef LITHE_STUDY_SWEEP_H_
#define LITHE_STUDY_SWEEP_H_

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <utility>
#include <vector>

#include "lithe/host/registry.h"
#include "lithe/host/yaml_params.h"
#include "lithe/study/run.h"
#include "lithe/study/spec.h"

namespace lithe::study {

// One point of the sweep: the value of every swept key (as YAML text) and the study it makes.
struct SweepSetting {
  size_t index = 0;
  std::string folder;                                       // "settings/setting_<k>"
  std::vector<std::pair<std::string, std::string>> values;  // (key, value), in key order
  Spec spec;                                                // its name: "<name>.setting_<k>"
};

struct Sweep {
  std::string mode = "grid";  // grid or random
  uint64_t samples = 0;       // random: how many settings
  uint64_t seed = 0;          // random: the draw's seed
  std::vector<std::string> keys;
  std::string block;  // the sweep block as given (after --set), YAML text: what spec.yaml records
  std::string name;   // the spec's name: the folder's
  std::vector<SweepSetting> settings;
  uint64_t run_count() const;  // every setting's runs (saturating)
};

// Whether a spec document has a `sweep` block.
bool has_sweep(const host::YamlDoc& doc);

// The keys a sweep may not vary (the study's identity, its seeds, its limits), for messages.
const std::vector<std::string>& unsweepable_keys();

// Reads the sweep block of the document `fresh()` returns (the spec with its --set overrides,
// read anew on every call) and loads each setting with load_spec on a fresh document whose
// swept keys hold the setting's values: every value gets the checks of a plain spec, and an
// error names the sweep key and the line of the value. Refuses more settings, or more runs
// over all settings, than max_runs.
Sweep load_sweep(const std::function<host::YamlDoc()>& fresh, const host::Registry& reg);

// The settings' values only (no spec loaded): the grid's product or the seeded draw, for tests
// and `lithe validate`. Throws SpecError like load_sweep.
std::vector<std::vector<std::pair<std::string, std::string>>> expand_sweep(const host::YamlDoc& doc,
                                                                           uint64_t max_settings);

// Runs every setting's study into out/<folder>, their runs on one thread pool (and the MPI
// ranks), then writes out/spec.yaml (the sweep and each setting's spec digest, checked on
// resume), out/results.json and out/report.md. Outcome counts are summed over the settings.
StudyOutcome run_sweep(const Sweep& sweep, const host::Registry& registry,
                       const RunOptions& options);

// out/results.json and out/report.md of a sweep folder from its settings' curves.csv (what
// run_sweep and `lithe report` on a sweep folder write): per activity (scratch) and per target
// and variant (transfer), the setting with the highest mean final reward over its seeds, with
// its seed spread. `sweep` is results.json's "sweep" object ({mode, samples, seed, keys,
// settings[{setting, folder, values}]}).
nlohmann::json write_sweep_outputs(const std::filesystem::path& out, const nlohmann::json& sweep,
                                   const nlohmann::json& provenance);

}  // namespace lithe::study

#endif  // LITHE_STUDY_SWEEP_H_
