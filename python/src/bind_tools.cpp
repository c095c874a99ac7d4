// lithe._lithe.EncoderCore, the plugin and activity lists, and run_study: the C++ side of
// lithe.encoder, lithe.plugins, lithe.activities and lithe.run.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <iostream>
#include <set>

#include "bind.h"
#include "lithe/host/sentence_encoder.h"
#include "lithe/host/yaml_params.h"
#include "lithe/sdk/encoder_cache.h"
#include "lithe/study/executor.h"
#include "lithe/study/run.h"
#include "lithe/study/similarity.h"
#include "lithe/study/spec.h"
#include "session.h"

namespace lithe::python {

namespace {

// An encoder plugin instance made by the registry (so wrapped in its cache, as the CLI's).
struct EncoderCore {
  std::shared_ptr<const host::Registry> registry;
  std::unique_ptr<Encoder> encoder;
  std::string name;
};

std::unique_ptr<EncoderCore> make_encoder(const std::string& name, const py::dict& params,
                                          const std::vector<std::string>& plugin_path) {
  auto e = std::make_unique<EncoderCore>();
  e->registry = registry_for(plugin_path);
  const Params p = params_from_python(params, e->registry->get(Kind::Encoder, name).params());
  e->encoder = e->registry->make_encoder(name, p);
  e->name = name;
  return e;
}

py::array_t<float> encode(EncoderCore& e, const std::vector<std::string>& texts) {
  const size_t dim = e.encoder->dim();
  py::array_t<float> out({static_cast<py::ssize_t>(texts.size()), static_cast<py::ssize_t>(dim)});
  std::vector<std::string_view> views(texts.begin(), texts.end());
  float* data = out.mutable_data();
  {
    const py::gil_scoped_release unlocked;
    e.encoder->encode(views.data(), views.size(), data);
  }
  return out;
}

py::dict cache_stats(const EncoderCore& e) {
  py::dict d;
  if (const auto* c = lithe::host::encoder_cache(*e.encoder)) {
    const auto s = c->stats();
    d["hits"] = s.hits, d["misses"] = s.misses, d["size"] = s.size, d["capacity"] = s.capacity;
  }
  return d;
}

std::vector<std::string> plugin_names(const std::string& kind,
                                      const std::vector<std::string>& plugin_path) {
  const auto k = kind_from_name(kind);
  if (!k)
    throw py::value_error("unknown plugin kind '" + kind +
                          "' (valid: simulator, activity, encoder, learner)");
  return registry_for(plugin_path)->names(*k);
}

std::vector<std::string> activity_names(const std::vector<std::string>& plugin_path) {
  const auto registry = registry_for(plugin_path);
  std::set<std::string> names;
  for (const auto& plugin : registry->names(Kind::Activity))
    for (auto& n : registry->list_activities(plugin, {})) names.insert(std::move(n));
  return {names.begin(), names.end()};
}

py::list plugin_params(const std::string& kind, const std::string& name,
                       const std::vector<std::string>& plugin_path) {
  const auto k = kind_from_name(kind);
  if (!k) throw py::value_error("unknown plugin kind '" + kind + "'");
  py::list out;
  for (const auto& s : registry_for(plugin_path)->get(*k, name).params()) {
    py::dict d;
    d["name"] = s.name, d["type"] = std::string(param_type_name(s.type)), d["doc"] = s.doc;
    d["default"] = param_to_python(s.default_value), d["choices"] = s.choices;
    out.append(d);
  }
  return out;
}

py::dict outcome_to_python(const study::StudyOutcome& o, const std::string& out) {
  py::list summary;
  for (const auto& s : o.summary) {
    py::dict d;
    d["activity"] = s.activity, d["runs"] = s.runs, d["mean_reward"] = s.mean_reward;
    d["mean_reward_sd"] = s.mean_reward_sd, d["final_reward"] = s.final_reward;
    d["final_reward_sd"] = s.final_reward_sd, d["success_rate"] = s.success_rate;
    d["invalid_action_rate"] = s.invalid_action_rate;
    summary.append(d);
  }
  py::dict d;
  d["out"] = out, d["summary"] = summary, d["runs_total"] = o.runs_total;
  d["runs_done"] = o.runs_done, d["runs_resumed"] = o.runs_resumed,
  d["runs_redone"] = o.runs_redone, d["failures"] = o.failures;
  d["references_total"] = o.references_total, d["references_done"] = o.references_done;
  d["references_resumed"] = o.references_resumed;
  d["missing"] = o.missing, d["figures"] = o.figures, d["figures_note"] = o.figures_note;
  return d;
}

// Reads the spec (a file, or YAML/JSON text), applies the `sets` overrides (--set's syntax),
// runs it with the GIL released. A stop (SIGINT during the runs) keeps every finished run and
// raises KeyboardInterrupt; rerunning resumes.
py::dict run_study(const std::string& spec, bool is_text, const std::string& out,
                   const std::vector<std::string>& sets,
                   const std::vector<std::string>& plugin_path, bool quiet) {
  const auto registry = registry_for(plugin_path);
  host::YamlDoc doc = is_text ? host::load_yaml_string(spec, "<spec>") : host::load_yaml_file(spec);
  study::apply_overrides(doc, sets);
  const study::Spec s = study::load_spec(doc, *registry);
  study::RunOptions options;
  options.out =
      out.empty() ? std::filesystem::path("results") / s.name : std::filesystem::path(out);
  options.progress = quiet ? nullptr : &std::cerr;
  options.warnings = &std::cerr;
  study::StudyOutcome o;
  {
    const py::gil_scoped_release unlocked;
    o = study::run_study(s, *registry, options);
  }
  if (o.interrupted || study::stop_requested()) {
    study::clear_stop();  // the next run in this process starts normally
    PyErr_SetString(PyExc_KeyboardInterrupt,
                    ("study interrupted: " + std::to_string(o.runs_interrupted) +
                     " runs not finished (the finished ones are stored in " + options.out.string() +
                     "); run again with the same out to resume")
                        .c_str());
    throw py::error_already_set();
  }
  return outcome_to_python(o, options.out.string());
}

}  // namespace

void bind_tools(py::module_& m) {
  py::class_<EncoderCore>(m, "EncoderCore")
      .def(py::init(&make_encoder))
      .def_property_readonly("dim", [](const EncoderCore& e) { return e.encoder->dim(); })
      .def_property_readonly("name", [](const EncoderCore& e) { return e.name; })
      .def_property_readonly("has_sparse",
                             [](const EncoderCore& e) { return e.encoder->has_sparse(); })
      .def("encode", &encode)
      .def("similarity",
           [](EncoderCore& e, const std::vector<std::string>& texts) {
             const py::gil_scoped_release unlocked;
             return study::cosine_similarity(*e.encoder, texts);
           })
      .def("cache_stats", &cache_stats);
  m.def("plugin_names", &plugin_names);
  m.def("activity_names", &activity_names);
  m.def("plugin_params", &plugin_params);
  m.def("run_study", &run_study);
}

}  // namespace lithe::python
