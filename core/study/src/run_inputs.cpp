#include "run_inputs.h"

#include <variant>

#include "lithe/host/files.h"
#include "lithe/sdk/abi.h"

namespace lithe::study::detail {

namespace {

nlohmann::json params_json(const Params& p) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& kv : p.values())
    std::visit([&j, &key = kv.first](const auto& x) { j[key] = x; }, kv.second);
  return j;
}

// A plugin block of the inputs: its identity and every parameter (defaults filled in).
nlohmann::json plugin_inputs(Kind kind, const PluginChoice& c, const host::Registry& reg) {
  nlohmann::json j = plugin_identity(kind, c, reg);
  const auto& lib = reg.get(kind, c.name);
  j["params"] = params_json(Params::checked(lib.params(), c.params, lib.label()));
  return j;
}

}  // namespace

nlohmann::json plugin_identity(Kind kind, const PluginChoice& c, const host::Registry& reg) {
  const auto& lib = reg.get(kind, c.name);
  nlohmann::json j{{"name", c.name}, {"version", lib.version()}, {"digest", lib.digest()}};
  for (const PathChecksum& f : path_checksums(c, kind, reg))  // the files its parameters name
    j["files"].push_back({{"param", f.param}, {"path", f.path}, {"checksum", f.checksum}});
  return j;
}

InputBlocks input_blocks(const Spec& spec, const host::Registry& reg) {
  InputBlocks b;
  b.common = {{"lithe_version", LITHE_VERSION}, {"sdk_abi_version", LITHE_SDK_ABI_VERSION}};
  if (spec.learner.name.empty()) return b;  // a similarity study has no runs
  b.common["simulator"] = plugin_inputs(Kind::Simulator, spec.simulator, reg);
  b.common["encoder"] = plugin_inputs(Kind::Encoder, spec.encoder, reg);
  b.common["learner"] = plugin_identity(Kind::Learner, spec.learner, reg);
  // The taxonomy fills in the abilities of activities the host completes.
  if (!spec.taxonomy.empty()) b.common["taxonomy"] = host::checksum(spec.taxonomy);
  b.learner = &reg.get(Kind::Learner, spec.learner.name);
  // Without the random learner (a registry of other plugins) a study has no references.
  b.random = spec.runs_scratch() && spec.train.references
                 ? reg.find(Kind::Learner, kReferenceLearner)
                 : nullptr;
  if (b.random)
    b.reference_learner = plugin_identity(Kind::Learner, {kReferenceLearner, {}, {}}, reg);
  for (const auto& a : spec.activities) {
    nlohmann::json j = plugin_inputs(Kind::Activity, a.plugin, reg);
    j["activity"] = a.label;
    b.activities[a.label] = j;
  }
  return b;
}

nlohmann::json run_inputs(const InputBlocks& b, const RunInputsOf& r) {
  nlohmann::json j = b.common;
  j["activity"] = b.activities.at(r.activity);
  const host::PluginLibrary* learner = r.reference ? b.random : b.learner;
  if (r.reference) {
    j["learner"] = b.reference_learner;
    j.erase("encoder");
    j["planner"] = {{"max_expansions", kReferencePlanStates}, {"full_reward", true}};
  }
  j["learner"]["params"] =
      params_json(Params::checked(learner->params(), r.learner, learner->label()));
  j["seed"] = r.seed;
  j["budget"] = {{"episodes", r.episodes}, {"steps", r.steps}};
  if (r.init_options) j["init_from"] = params_json(*r.init_options);
  return j;
}

std::string inputs_digest(const nlohmann::json& inputs) {
  return host::checksum_text(inputs.dump());
}

std::string first_input_difference(const nlohmann::json& recorded, const nlohmann::json& now) {
  if (recorded == now) return "";
  if (recorded.is_object() && now.is_object()) {
    for (const auto& [k, v] : now.items()) {
      if (!recorded.contains(k)) return k + ": none, now " + v.dump();
      const std::string d = first_input_difference(recorded.at(k), v);
      if (!d.empty()) return k + (d.front() == ':' ? "" : ".") + d;
    }
    for (const auto& [k, v] : recorded.items())
      if (!now.contains(k)) return k + ": " + v.dump() + ", now none";
  }
  const auto shorten = [](const nlohmann::json& v) {
    const std::string s = v.dump();
    return s.size() > 60 ? s.substr(0, 57) + "..." : s;
  };
  return ": " + shorten(recorded) + ", now " + shorten(now);
}

}  // namespace lithe::study::detail
