// Experiment specs: the YAML files users write to combine plugins into studies.
//
//   lithe: 1                       # spec format version
//   name: quickstart               # names the output folder
//   seed: 0                        # master seed; run k uses seed + k
//   study: scratch                 # what to run (see docs/specs.md)
//   activities: [storing_food]     # names any activity plugin serves, or {name: plugin, ...}
//   simulator: {name: symbolic}    # default: simbody
//   encoder: {name: hashing, dim: 512}
//   learner: {name: random}
//   train: {episodes: 64, runs: 3} # budget per run (episodes and/or steps)
//   taxonomy: path/hierarchy.json  # optional: abilities for activities the host completes
//   threads: 0                     # runs at once (0 = the core count); not part of the results
//   max_runs: 100000               # refuse a plan of more runs; not part of the results
//   encoders: [{name: wordnet}]    # similarity / paper: the description encoders
//   transfer: {sources: [...], targets: [...], episodes: 160, windows: [80, 160], seeds: 3,
//              variants: {paper: {}, frozen: {freeze_trunk_updates: 4}}}
//   analysis: {resamples: 10000, seed: 0, reward_floor: -64, head_episodes: 10}
//   plugin_path: [../build]        # folders of plugins of one's own, searched after the built-in
//   keep_policies: sources         # or all: which runs keep their policy file (sources: scratch)
//
// Every key is checked: unknown keys, plugin names and parameters are SpecErrors naming the
// file, line, key path and the valid choices.
#ifndef LITHE_STUDY_SPEC_H_
#define LITHE_STUDY_SPEC_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lithe/host/registry.h"
#include "lithe/host/yaml_params.h"
#include "lithe/sdk/params.h"
#include "lithe/study/kinds.h"

namespace lithe::study {

constexpr int kSpecVersion = 1;
constexpr const char* kDefaultSimulator = "simbody";
// The most runs a spec may plan unless its `max_runs` says otherwise: run_study holds every
// run's plan in memory before the first starts. A paper study of 100 activities with 3 seeds
// plans about 30000.
constexpr uint64_t kDefaultMaxRuns = 100000;

// One `{name: X, key: value, ...}` block: a plugin and the parameters the user gave.
struct PluginChoice {
  std::string name;
  Params params;  // as given; the registry fills in defaults
  host::SourceLocation where;
};

// One activity: the plugin that serves it and the parameters that select it.
struct ActivityChoice {
  std::string label;  // the activity's name, e.g. "storing_food"
  PluginChoice plugin;
};

struct TrainBudget {
  uint64_t episodes = 0;  // per run; 0 = no episode limit
  uint64_t steps = 0;     // per run; 0 = no step limit
  uint64_t runs = 1;      // independent runs (seeds) per activity
  // Per scratch activity, a uniformly random policy over the same budget and the planner's
  // solution, reported beside Table 1 (docs/specs.md, "References").
  bool references = true;
};

// One description encoder of a similarity study; `label` names it in the results (default: its
// plugin name; two blocks of one plugin need labels of their own).
struct EncoderChoice {
  std::string label;
  PluginChoice plugin;
};

// One named set of `init_from` options (the learner's transfer options, docs/ppo.md).
struct TransferVariant {
  std::string name;
  Params options;  // as given; {} = the learner's default rule (the paper's)
  host::SourceLocation where;
};

constexpr const char* kDefaultVariant = "paper";

struct TransferSpec {
  std::vector<std::string> sources;  // activity labels; default: every activity
  std::vector<std::string> targets;  // default: every activity; pairs have source != target
  // `targets: {learned_below: R}`: `targets` are the candidates, and a study keeps those whose
  // scratch runs' final reward, averaged over the runs, is below R; decided once the scratch
  // phase is done (select_targets, run_plan.h), so the transfer plan is fixed after it.
  std::optional<double> learned_below;
  uint64_t episodes = 160;  // per transfer (and baseline) run
  std::vector<uint64_t> windows{80, 160};
  uint64_t seeds = 3;  // seed index k: the learner's seed + k (as scratch run k)
  std::vector<TransferVariant> variants;
  // The (source, target) pairs measured, sources outer, in spec order.
  std::vector<std::pair<std::string, std::string>> pairs() const;
};

// How results are analysed (docs/analysis.md); recorded in results.json.
struct AnalysisSpec {
  uint64_t resamples = 10000;
  uint64_t seed = 0;
  double reward_floor = -64;  // the lowest possible episode reward (the paper's -64)
  uint64_t head_episodes = 10;
};

// The runs a study plans (run_study makes exactly these), each count saturating at UINT64_MAX.
struct RunCount {
  uint64_t scratch = 0;    // scratch activities x train.runs
  uint64_t baselines = 0;  // transfer targets (of some pair) x transfer.seeds
  uint64_t transfers = 0;  // variants x (source, target) pairs x transfer.seeds
  bool at_most = false;    // targets by learned_below: the transfer counts are upper bounds
  uint64_t total() const;
};

// Which runs keep their policy file: `sources` the scratch runs (transfer starts from them), `all`
// every run; a run that drops it keeps its episodes, metrics and the policy's checksum.
enum class KeepPolicies { sources, all };

// An activity a rule of the spec left out (`activities: all`, `exclude`, `learned_below`), and
// why: the study lists them (excluded.csv), none is dropped silently.
struct LeftOut {
  std::string activity;
  std::string rule;  // "activities", "exclude", "learned_below"
  std::string reason;
};

struct Spec {
  std::string file;
  std::string name;
  uint64_t seed = 0;
  StudyKind study = StudyKind::scratch;
  std::vector<ActivityChoice> activities;
  PluginChoice simulator, encoder, learner;
  TrainBudget train;
  std::string taxonomy;  // "" = the shared hierarchy_owned.json
  int threads = 0;       // runs at once (per MPI rank); 0 = the cores. Left out of resolved_spec:
                         // any count resumes any other's folder
  uint64_t max_runs = kDefaultMaxRuns;    // the plan's limit; also left out of resolved_spec
  std::vector<std::string> plugin_paths;  // plugin_path, resolved; left out of resolved_spec
                                          // (the plugins' names and versions are in it)
  std::vector<EncoderChoice> encoders;    // similarity, paper (optional for transfer)
  TransferSpec transfer;                  // transfer, paper
  AnalysisSpec analysis;
  KeepPolicies keep_policies = KeepPolicies::sources;
  std::vector<LeftOut> left_out;  // by the activity rules (activity_rules.h), in catalog order

  // What the study kind runs.
  bool runs_scratch() const { return lithe::study::runs_scratch(study); }
  bool runs_transfer() const { return lithe::study::runs_transfer(study); }
  // The activities whose scratch runs the study trains: all (scratch, paper), or the transfer
  // sources only (transfer: they give the source policies).
  std::vector<const ActivityChoice*> scratch_activities() const;
  const ActivityChoice& activity(const std::string& label) const;
  RunCount run_count() const;
};

// The names of the study kinds this lithe runs (kinds.h), for messages and the spec reader.
const std::vector<std::string>& study_kinds();

// Applies `--set key.path=value` overrides to the document before it is read; a value is
// parsed as YAML. Unknown paths are created (and then checked like anything else).
void apply_overrides(host::YamlDoc& doc, const std::vector<std::string>& sets);

// A key path `a.b.c` as its parts, each a key name (SpecError at `where` otherwise).
std::vector<std::string> split_key_path(const std::string& path, const host::SourceLocation& where);
// Puts `value` at the key path `parts` of the document, creating mappings on the way (recorded
// as made by `argument`); `record_value`: the value's errors cite `argument` too (a --set),
// else the value's own place in the file (a sweep's listed value).
void set_spec_key(host::YamlDoc& doc, const std::vector<std::string>& parts,
                  const YAML::Node& value, const std::string& argument, bool record_value);

// The folders `plugin_path` names (a folder or a list), against the spec's folder, each an
// existing folder: the registry a spec is read against must have scanned them, so the command
// line reads them first (SpecError otherwise).
std::vector<std::string> spec_plugin_paths(const host::YamlDoc& doc);

// Reads and checks a spec: keys, types, plugins (by kind), parameters, activity names.
Spec load_spec(const host::YamlDoc& doc, const host::Registry& registry);

// A file or folder a plugin's path parameter names, and its checksum
// (host::checksum: sha256 of the file, or of a folder's sha256sum listing).
struct PathChecksum {
  std::string param;  // "checkpoint", or "folders[1]" for a list's item
  std::string path;
  std::string checksum;
};
// Every non-empty path parameter of `choice` (defaults filled in), in the plugin's order: what a
// study's provenance records, so two results are comparable only when their models, vocabularies
// and databases were the same bytes. A plugin's own fallback for "" (wordnet's Debian
// database) is not named, so not recorded.
std::vector<PathChecksum> path_checksums(const PluginChoice& choice, Kind kind,
                                         const host::Registry& registry);

// The spec with every parameter resolved (defaults filled in) and the versions of lithe and
// each plugin: what a result folder records, and what resume compares.
YAML::Node resolved_spec(const Spec& spec, const host::Registry& registry);

}  // namespace lithe::study

#endif  // LITHE_STUDY_SPEC_H_
