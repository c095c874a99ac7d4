// lithe validate SPEC and lithe run SPEC: experiment specs.
#include <functional>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "activity_source.h"
#include "cli.h"
#include "lithe/activity/catalog.h"
#include "lithe/host/files.h"
#include "lithe/host/spec_error.h"
#include "lithe/study/executor.h"
#include "lithe/study/run.h"
#include "lithe/study/spec.h"
#include "lithe/study/sweep.h"
#include "run_spec.h"

namespace lithe::runner {

namespace {

struct SpecArgs {
  std::string file;
  std::vector<std::string> sets;
  std::string out;     // run: the results folder; validate: the one to forecast
  bool trace = false;  // run only
};

void add_spec_args(CLI::App* cmd, SpecArgs& a) {
  cmd->add_option("SPEC", a.file, "the experiment spec (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--set", a.sets,
                  "override a spec value, e.g. --set train.episodes=10; repeatable")
      ->type_name("KEY.PATH=VALUE");
}

}  // namespace

LoadedSpec load_spec_doc(Context& ctx, const std::function<host::YamlDoc()>& fresh) {
  host::YamlDoc doc = fresh();
  // The spec's own plugin folders join the search path before the registry is first built.
  for (const std::string& folder : study::spec_plugin_paths(doc)) {
    if (ctx.has_registry())
      throw host::SpecError({doc.file, 0, 0}, "plugin_path",
                            "read after the plugins were scanned; give it as --plugin-path");
    ctx.plugin_paths.push_back(folder);
  }
  LoadedSpec loaded;
  if (study::has_sweep(doc)) {
    loaded.sweep = study::load_sweep(fresh, ctx.registry());
    loaded.spec = loaded.sweep->settings.front().spec;
  } else {
    loaded.spec = study::load_spec(doc, ctx.registry());
  }
  return loaded;
}

namespace {

LoadedSpec read_spec(Context& ctx, const SpecArgs& a) {
  return load_spec_doc(ctx, [&a] {
    host::YamlDoc doc = host::load_yaml_file(a.file);
    study::apply_overrides(doc, a.sets);
    return doc;
  });
}

// Loading every activity checks that it can really be built, not just named; one the plugin
// refuses (a malformed BDDL file) is an input error at the spec's line, as for validate.
// Loads every activity (which checks that it can really be built, not just named) and
// diagnoses categories the simulator's table lacks, so they fail here, not in error.txt after
// a run. False when a diagnosis found a problem (printed).
bool check_activities(Context& ctx, const study::Spec& s) {
  const activity::Taxonomy taxonomy = activity::Taxonomy::load(
      s.taxonomy.empty() ? activity::default_taxonomy_file().string() : s.taxonomy);
  const std::string categories =
      s.simulator.params.has("categories") ? s.simulator.params.get_string("categories") : "";
  bool ok = true;
  for (const auto& a : s.activities) {
    try {
      const ActivityData data = study::load_activity(ctx.registry(), a, &taxonomy);
      ok = print_diagnosis(diagnose(data, categories, &taxonomy)) && ok;
    } catch (const PluginError& e) {
      if (e.code() != LITHE_ERROR_INVALID_ARGUMENT) throw;
      throw host::SpecError(a.plugin.where, "activity " + a.label, e.what());
    }
  }
  return ok;
}

// Makes every plugin the spec names, with its parameters, so one that refuses them (a missing
// checkpoint, a bad database) fails here, at its block's line, and not after the training.
void check_plugins(Context& ctx, const study::Spec& s) {
  const auto& reg = ctx.registry();
  auto check = [](const study::PluginChoice& c, const std::string& key, const auto& make) {
    try {
      make();
    } catch (const Error& e) {
      throw host::SpecError(c.where, key, e.what());
    }
  };
  if (!s.simulator.name.empty() && !s.activities.empty()) {
    const ActivityData data = study::load_activity(reg, s.activities.front());
    check(s.simulator, "simulator",
          [&] { reg.make_simulator(s.simulator.name, s.simulator.params, data); });
  }
  if (!s.encoder.name.empty())
    check(s.encoder, "encoder", [&] { reg.make_encoder(s.encoder.name, s.encoder.params); });
  if (!s.learner.name.empty())
    check(s.learner, "learner", [&] { reg.make_learner(s.learner.name, s.learner.params); });
  for (size_t i = 0; i < s.encoders.size(); ++i) {
    const auto& c = s.encoders[i].plugin;
    check(c, "encoders[" + std::to_string(i) + "]", [&] { reg.make_encoder(c.name, c.params); });
  }
}

// The results folder must be a folder or not exist yet: create_directories would otherwise
// say only "File exists" (a dangling symbolic link, a file).
void check_out_folder(const std::filesystem::path& out) {
  namespace fs = std::filesystem;
  const host::SourceLocation where{"--out " + out.string(), 0, 0};
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(out, ec)) && !fs::exists(out, ec))
    throw host::SpecError(where, "",
                          "a symbolic link to " + fs::read_symlink(out, ec).string() +
                              ", which does not exist; create the folder it points to or choose "
                              "another --out");
  if (fs::exists(out, ec) && !fs::is_directory(out, ec))
    throw host::SpecError(where, "", "exists and is not a folder; choose another --out");
}

std::string describe(const study::Spec& s, const host::Registry& reg) {
  std::ostringstream os;
  auto v = [&](Kind k, const std::string& n) { return n + " " + reg.get(k, n).version(); };
  os << study::name(s.study) << " study '" << s.name << "': " << s.activities.size() << " activit"
     << (s.activities.size() == 1 ? "y" : "ies");
  if (s.runs_scratch()) {
    const size_t n = s.scratch_activities().size();
    os << "\n  scratch: " << n << " activit" << (n == 1 ? "y" : "ies") << " x " << s.train.runs
       << " run" << (s.train.runs == 1 ? "" : "s");
    if (s.train.episodes) os << ", " << s.train.episodes << " episodes";
    if (s.train.steps) os << ", " << s.train.steps << " steps";
    os << " each";
    if (s.train.references)
      os << "; and per activity a random policy over that budget and the planner (references "
            "beside Table 1, train.references)";
  }
  if (s.runs_transfer()) {
    const auto& t = s.transfer;
    os << "\n  transfer: " << t.pairs().size() << " pairs x " << t.variants.size() << " variant"
       << (t.variants.size() == 1 ? "" : "s") << " x " << t.seeds << " seeds (and a scratch "
       << "baseline per target and seed), " << t.episodes << " episodes each; windows";
    for (uint64_t w : t.windows) os << " " << w;
    os << "; variants:";
    for (const auto& x : t.variants) os << " " << x.name;
  }
  if (!s.encoders.empty()) {
    os << "\n  similarity under:";
    for (const auto& e : s.encoders) os << " " << e.label;
  }
  if (!s.learner.name.empty())
    os << "\n  simulator " << v(Kind::Simulator, s.simulator.name) << ", encoder "
       << v(Kind::Encoder, s.encoder.name) << ", learner " << v(Kind::Learner, s.learner.name);
  const study::RunCount runs = s.run_count();
  os << "\n  runs: " << (runs.at_most ? "up to " : "") << runs.total() << " in all";
  if (runs.at_most)
    os << " (the targets are those whose scratch final reward is below "
       << *s.transfer.learned_below << ", decided after the scratch runs)";
  os << " (the limit max_runs is " << s.max_runs << ")";
  os << "\n  activities:";
  for (const auto& a : s.activities) os << " " << a.label;
  if (!s.left_out.empty()) os << "\n  left out by the spec's rules: " << s.left_out.size();
  for (const auto& l : s.left_out)
    os << "\n    " << l.activity << " (" << l.rule << "): " << l.reason;
  return os.str();
}

// A sweep: its settings and keys, then its first setting as any study.
std::string describe(const LoadedSpec& l, const host::Registry& reg) {
  if (!l.sweep) return describe(l.spec, reg);
  const study::Sweep& sw = *l.sweep;
  std::ostringstream os;
  os << "sweep '" << sw.name << "': " << sw.settings.size() << " settings (" << sw.mode;
  if (sw.mode == "random") os << ", " << sw.samples << " samples, seed " << sw.seed;
  os << ") over";
  for (const auto& k : sw.keys) os << " " << k;
  os << "; runs: " << sw.run_count() << " in all (the limit max_runs is " << l.spec.max_runs
     << ")\n  setting 0: " << describe(l.spec, reg);
  return os.str();
}

// The summary table of a plain study; a sweep's best setting per activity (its results.json).
void print_table(const study::StudyOutcome& o, const LoadedSpec& l,
                 const std::filesystem::path& out) {
  if (l.sweep) {
    const std::filesystem::path file = out / "results.json";
    if (!std::filesystem::exists(file)) return;
    const auto r = nlohmann::json::parse(host::read_text(file));
    std::cout << "best setting per activity (mean final reward over seeds [min, max]):\n";
    for (const auto& b : r["best"]) {
      std::string label = b["phase"].get<std::string>() + " " + b["activity"].get<std::string>();
      if (!b["variant"].is_null()) label += " (" + b["variant"].get<std::string>() + ")";
      std::string values;
      for (const auto& [k, v] : b["values"].items()) values += " " + k + "=" + v.get<std::string>();
      std::cout << "  " << std::left << std::setw(44) << label << std::right << std::fixed
                << std::setprecision(1) << std::setw(8) << b["mean"].get<double>() << " ["
                << b["min"].get<double>() << ", " << b["max"].get<double>() << "] "
                << b["folder"].get<std::string>() << ":" << values << "\n";
    }
    return;
  }
  // A similarity study trains nothing: no table.
  if (o.summary.empty()) return;
  std::cout << std::left << std::setw(40) << "activity" << std::right << std::setw(6) << "runs"
            << std::setw(14) << "mean reward" << std::setw(14) << "final reward" << std::setw(10)
            << "success"
            << "\n";
  for (const auto& row : o.summary) {
    std::cout << std::left << std::setw(40) << row.activity << std::right << std::setw(6)
              << row.runs << std::fixed << std::setprecision(1) << std::setw(14) << row.mean_reward
              << std::setw(14) << row.final_reward << std::setw(9) << std::setprecision(0)
              << 100.0 * row.success_rate << "%\n";
  }
}

// validate --out: what lithe run would reuse, redo and run new in the folder, per phase and
// group (the first groups of each phase; a study of thousands of runs has hundreds).
void print_forecast(const study::Forecast& f, const std::filesystem::path& out) {
  constexpr size_t kShown = 12;
  std::cout << "in " << out.string() << ", lithe run would:\n";
  for (const study::Phase phase :
       {study::Phase::scratch, study::Phase::reference, study::Phase::transfer}) {
    const study::RunGroup total = f.total(phase);
    std::vector<const study::RunGroup*> groups;
    for (const auto& g : f.groups)
      if (g.phase == phase) groups.push_back(&g);
    if (groups.empty()) continue;
    auto line = [](const study::RunGroup& g) {
      std::ostringstream os;
      os << g.reused << " reused, " << g.redone << " redone, " << g.fresh << " new";
      if (g.pending > 0) os << ", " << g.pending << " reused unless their source policy changes";
      return os.str();
    };
    std::cout << "  " << study::name(phase) << ": " << line(total) << "\n";
    for (size_t i = 0; i < groups.size() && i < kShown; ++i)
      std::cout << "    " << std::left << std::setw(40) << groups[i]->group << std::right << " "
                << line(*groups[i]) << "\n";
    if (groups.size() > kShown) std::cout << "    ... and " << groups.size() - kShown << " more\n";
  }
  for (const auto& why : f.redo_reasons) std::cout << "  redone: " << why << "\n";
  if (!f.note.empty()) std::cout << "  " << f.note << "\n";
}

}  // namespace

bool check_spec(Context& ctx, const LoadedSpec& l) {
  if (!l.sweep) {
    if (!check_activities(ctx, l.spec)) return false;
    check_plugins(ctx, l.spec);
    return true;
  }
  for (const auto& setting : l.sweep->settings) {
    if (!check_activities(ctx, setting.spec)) return false;
    check_plugins(ctx, setting.spec);
  }
  return true;
}

int run_loaded(Context& ctx, const LoadedSpec& l, study::RunOptions opt) {
  check_out_folder(opt.out);
  // With MPI, rank 0 speaks for the study; the other ranks only run.
  const bool speaks = study::writes_results();
  opt.progress = ctx.quiet || !speaks ? nullptr : &std::cerr;
  opt.warnings = speaks ? &std::cerr : nullptr;
  if (!ctx.quiet && speaks)
    std::cerr << describe(l, ctx.registry()) << "\n  output: " << opt.out.string() << "\n";
  study::StudyOutcome o;
  try {
    o = l.sweep ? study::run_sweep(*l.sweep, ctx.registry(), opt)
                : study::run_study(l.spec, ctx.registry(), opt);
  } catch (const std::exception& e) {
    // Rank 0 alone meets a locked or foreign folder; the other ranks would wait for work.
    if (study::mpi_size() > 1) {
      std::cerr << "error: " << e.what() << "\n";
      study::abort_ranks(dynamic_cast<const host::SpecError*>(&e) ? kExitUsage : kExitRunFailure);
    }
    throw;
  }
  if (!speaks) return study::stop_requested() ? kExitInterrupted : kExitOk;
  print_table(o, l, opt.out);
  if (o.references_total > 0)
    std::cout << "references beside Table 1 (random policy, planner): " << o.references_done
              << " done, " << o.references_resumed << " resumed\n";
  std::cout << o.runs_done << " runs done, " << o.runs_resumed << " resumed, " << o.failures.size()
            << " failed";
  if (o.runs_redone > 0)
    std::cout << " (" << o.runs_redone << " of the runs done redone: their inputs changed or "
              << "their files did not verify)";
  if (o.interrupted)
    std::cout << ", " << o.runs_interrupted << " not finished (interrupted); partial results in "
              << opt.out.string() << ": summary.* only, no results.json or report until resumed\n";
  else
    std::cout << "; results in " << opt.out.string() << "\n";
  const std::filesystem::path report = opt.out / (l.sweep ? "report.md" : "report.html");
  if (!o.interrupted && std::filesystem::exists(report))
    std::cout << "report: " << report.string() << " (" << o.figures << " figures, "
              << o.missing.size() << " missing item(s))\n";
  if (!o.figures_note.empty()) std::cerr << "warning: " << o.figures_note << "\n";
  for (const auto& f : o.failures) std::cerr << "failed: " << f << "\n";
  if (o.interrupted) {
    std::cerr << "interrupted: " << o.runs_interrupted << " run"
              << (o.runs_interrupted == 1 ? "" : "s")
              << " not finished (the finished ones are stored); run the same command again "
                 "with --out "
              << opt.out.string() << " to resume\n";
    return kExitInterrupted;
  }
  return o.failures.empty() ? kExitOk : kExitRunFailure;
}

// Over the cognitive-complexity limit: the run command's body is a lambda; to become a function
// of its own as add_activities_commands' did (docs/development.md).
// NOLINTNEXTLINE(readability-function-cognitive-complexity)
void add_run_commands(CLI::App& app, Context& ctx, Action& run) {
  auto vargs = std::make_shared<SpecArgs>();
  auto* validate = app.add_subcommand("validate", "check a spec without running it");
  add_spec_args(validate, *vargs);
  validate
      ->add_option("--out", vargs->out,
                   "also say what lithe run would reuse, redo and run new in this results folder "
                   "(nothing is written)")
      ->type_name("DIR");
  validate->callback([&ctx, &run, vargs] {
    run = [&ctx, vargs] {
      const LoadedSpec l = read_spec(ctx, *vargs);
      if (!check_spec(ctx, l)) return kExitUsage;
      std::cout << vargs->file << ": OK\n" << describe(l, ctx.registry()) << "\n";
      if (vargs->out.empty()) return kExitOk;
      if (l.sweep)
        throw host::SpecError({vargs->file, 0, 0}, "sweep",
                              "--out forecasts plain studies only: a sweep's folder resumes "
                              "under the same sweep, and its runs are reused as they are");
      check_out_folder(vargs->out);
      print_forecast(study::forecast_study(l.spec, ctx.registry(), vargs->out), vargs->out);
      return kExitOk;
    };
  });

  auto rargs = std::make_shared<SpecArgs>();
  auto* runcmd = app.add_subcommand("run", "run a spec; rerunning resumes where it stopped");
  add_spec_args(runcmd, *rargs);
  runcmd->add_option("--out", rargs->out, "output folder (default: results/<spec name>)")
      ->type_name("DIR");
  runcmd->add_flag("--trace", rargs->trace,
                   "every run it trains also writes steps.csv: each step's action, reward and "
                   "the facts it changed (docs/specs.md, \"Traces\")");
  runcmd->callback([&ctx, &run, rargs] {
    run = [&ctx, rargs] {
      const LoadedSpec l = read_spec(ctx, *rargs);
      if (!check_spec(ctx, l)) return kExitUsage;
      study::RunOptions opt;
      const std::string name = l.sweep ? l.sweep->name : l.spec.name;
      opt.out = rargs->out.empty() ? std::filesystem::path("results") / name
                                   : std::filesystem::path(rargs->out);
      opt.trace = rargs->trace;
      return run_loaded(ctx, l, opt);
    };
  });
}

}  // namespace lithe::runner
