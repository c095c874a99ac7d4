// Activity sets by rule in a spec (docs/specs.md, "Activity sets by rule"): `activities: all`,
// `transfer.sources: all`, `transfer.targets: {learned_below: R}`, `exclude: [...]`, so that a
// study of every activity lithe can run is written without listing them, and every activity a
// rule leaves out is listed with its reason (Spec::left_out, the study's excluded.csv).
#ifndef LITHE_STUDY_SRC_ACTIVITY_RULES_H_
#define LITHE_STUDY_SRC_ACTIVITY_RULES_H_

#include <optional>
#include <string>
#include <vector>

#include "lithe/host/registry.h"
#include "lithe/host/yaml_params.h"
#include "lithe/study/spec.h"

namespace lithe::study::detail {

// The keys of a rule's mapping: `{select: all | [names], exclude: [names]}`, and for
// transfer.targets `learned_below: R` too.
inline const std::vector<std::string> kRuleKeys = {"select", "exclude", "learned_below"};

// Whether `activities` is a rule (`all`, or a mapping with the keys above) rather than a list.
bool is_activity_rule(const YAML::Node& n);

// `activities: all` / `{select: all, exclude: [...]}`: every activity the catalog serves (by
// one plugin) that the household world of the spec's simulator can run (world::support_problem:
// its categories are in the table, it fits, and no goal literal is proven unreachable), less
// `exclude`; `{select: [names], exclude: [...]}` the names given, less `exclude`. What is left
// out goes to s.left_out with the reason. Reads s.simulator and s.taxonomy: call it after them.
void read_activity_rule(const host::YamlDoc& doc, const YAML::Node& n, const host::Registry& reg,
                        Spec& s);

// A list of activity labels, each one of `valid`, none twice.
std::vector<std::string> read_labels(const host::YamlDoc& doc, const YAML::Node& n,
                                     const std::string& key, const std::vector<std::string>& valid);

// transfer.sources / transfer.targets (`key`): a list, `all`, or `{select: all | [names],
// exclude: [names]}`, among `labels`; `learned_below` (targets only, else nullptr) receives
// the rule's threshold. Excluded names go to s.left_out.
std::vector<std::string> read_activity_set(const host::YamlDoc& doc, const YAML::Node& n,
                                           const std::string& key,
                                           const std::vector<std::string>& labels,
                                           std::optional<double>* learned_below, Spec& s);

}  // namespace lithe::study::detail

#endif  // LITHE_STUDY_SRC_ACTIVITY_RULES_H_
