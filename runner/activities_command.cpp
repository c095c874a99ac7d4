// lithe activities [--bddl DIR]... [--activity NAME]... [--jsonl], lithe activity show NAME and
// lithe activity check NAME: the activities lithe can run, from BDDL folders or from the
// activity plugins, and the conformance check of one.
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "activity_source.h"
#include "cli.h"
#include "lithe/activity/bddl.h"
#include "lithe/activity/catalog.h"
#include "lithe/activity/complete.h"
#include "lithe/activity/errors.h"
#include "lithe/activity/pairs_check.h"
#include "lithe/activity/summary.h"
#include "lithe/activity/text.h"
#include "lithe/host/spec_error.h"
#include "lithe/sdk/suggest.h"
#include "lithe/study/activities.h"
#include "lithe/testing/conformance.h"
#include "lithe/world/categories.h"
#include "lithe/world/planner.h"
#include "lithe/world/world.h"
#include "simulator_choice.h"

namespace lithe::runner {

namespace {

namespace act = lithe::activity;

// Options shared by both commands.
struct Sources {
  std::vector<std::string> bddl;  // --bddl folders; none = the activity plugins
  std::string taxonomy;           // "" = the shipped one (act::taxonomy_setting)
  size_t option_cap = act::GroundingLimits{}.max_options;

  void add_to(CLI::App* cmd, bool with_bddl = true) {
    if (with_bddl)
      cmd->add_option("--bddl", bddl,
                      "read BDDL activities from this folder (of <activity>/problem0.bddl "
                      "folders) instead of the activity plugins; repeatable")
          ->type_name("DIR");
    cmd->add_option("--taxonomy", taxonomy,
                    "object taxonomy JSON for abilities (default: the one shipped with lithe; "
                    "\"none\": no abilities)")
        ->type_name("FILE");
    cmd->add_option("--option-cap", option_cap,
                    "most ground goal options any part of a goal may have (upstream bddl has no "
                    "cap; past it the activity fails instead of exhausting memory)")
        ->capture_default_str()
        ->check(whole_number(1));
  }
};

// One activity lithe can load: a BDDL file or an activity plugin's served name.
struct Entry {
  std::string name;
  std::string origin;  // the file, or "plugin '<name>'"
  std::function<ActivityData()> load;
};

// Prints the error and raises `code` to its exit code: 2 for what the user got wrong (a bad
// definition, an unknown name), 1 for a valid definition over a limit or a plugin failing.
void report(const Error& err, int& code) {
  std::cerr << "error: " << err.what() << "\n";
  const bool usage = dynamic_cast<const act::LimitError*>(&err) == nullptr &&
                     err.code() == LITHE_ERROR_INVALID_ARGUMENT;
  code = std::max(code, usage ? kExitUsage : kExitRunFailure);
}

// Prints that no entry is named `wanted`, with a did-you-mean among them; the exit code for it.
int unknown_activity(const std::string& wanted, const std::vector<Entry>& entries) {
  std::vector<std::string> known;
  known.reserve(entries.size());
  for (const auto& e : entries) known.push_back(e.name);
  std::cerr << "error: unknown activity '" << wanted << "'" << did_you_mean_clause(wanted, known)
            << "\n";
  return kExitUsage;
}

// `params` with the command's options added for a plugin that declares parameters of the same
// meaning.
Params shared_params(const host::PluginLibrary& lib, const Sources& src, Params params) {
  for (const auto& p : lib.params()) {
    if (p.name == "option_cap") params.set("option_cap", static_cast<int64_t>(src.option_cap));
    if (p.name == "taxonomy") params.set("taxonomy", src.taxonomy);
  }
  return params;
}

std::vector<Entry> collect(Context& ctx, const Sources& src, int& code) {
  std::vector<Entry> out;
  if (!src.bddl.empty()) {
    std::vector<std::filesystem::path> folders(src.bddl.begin(), src.bddl.end());
    for (const auto& f : act::find_bddl_files(folders)) {
      out.push_back(
          {f.activity, f.file.string(), [f] { return act::load_problem(f.file, f.activity); }});
    }
    return out;
  }
  const auto& reg = ctx.registry();
  for (const auto& lib : reg.plugins(Kind::Activity)) {
    const std::string plugin = lib->short_name();
    const Params shared = shared_params(*lib, src, {});
    const bool takes_name = std::any_of(lib->params().begin(), lib->params().end(),
                                        [](const ParamSpec& p) { return p.name == "activity"; });
    std::vector<std::string> names;
    try {
      names = reg.list_activities(plugin, {});
    } catch (const Error& err) {  // one broken plugin does not hide the others
      report(err, code);
    }
    for (const auto& name : names) {
      out.push_back({name, "plugin '" + plugin + "'", [&reg, plugin, name, takes_name, shared] {
                       Params params = shared;
                       if (takes_name) params.set("activity", name);
                       return reg.make_activity(plugin, params)->data();
                     }});
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Entry& a, const Entry& b) { return a.name < b.name; });
  return out;
}

// Loads and completes, or reports why not.
std::optional<ActivityData> load(const Entry& e, const act::Taxonomy* taxonomy, const Sources& src,
                                 int& code) {
  try {
    ActivityData a = e.load();
    act::CompleteOptions options;
    options.limits.max_options = src.option_cap;
    act::complete_activity(a, taxonomy, options);
    return a;
  } catch (const Error& err) {
    report(err, code);
  }
  return std::nullopt;
}

std::optional<act::Taxonomy> taxonomy_of(const Sources& src) {
  const auto file = act::taxonomy_setting(src.taxonomy);
  if (file.empty()) return std::nullopt;
  return act::Taxonomy::load(file);
}

// The table, with each activity's support in the world model (built-in category table,
// default world settings); the reasons for the unsupported ones follow it.
void print_table(const std::vector<ActivityData>& acts, const std::vector<std::string>& origins) {
  if (acts.empty()) return;
  size_t width = 8;
  for (const auto& a : acts) width = std::max(width, a.name.size());
  std::cout << std::left << std::setw(static_cast<int>(width)) << "activity" << std::right
            << std::setw(9) << "objects" << std::setw(6) << "init" << std::setw(11) << "conjuncts"
            << std::setw(9) << "options"
            << "  world        source\n";
  std::vector<std::string> reasons;
  for (size_t i = 0; i < acts.size(); ++i) {
    const auto& a = acts[i];
    const std::string problem =
        world::support_problem(a, world::CategoryTable::builtin(), world::Config{});
    if (!problem.empty()) reasons.push_back(a.name + ": " + problem);
    std::cout << std::left << std::setw(static_cast<int>(width)) << a.name << std::right
              << std::setw(9) << a.objects.size() << std::setw(6) << a.init.size() << std::setw(11)
              << a.conjuncts().size() << std::setw(9) << a.options.size() << "  " << std::left
              << std::setw(13)
              << (problem.empty()                             ? "supported"
                  : problem.rfind(world::kUnsolvable, 0) == 0 ? "unsolvable"
                                                              : "unsupported")
              << origins[i] << std::right << "\n";
  }
  if (reasons.empty()) return;
  std::cout << "\n"
            << reasons.size() << " of " << acts.size()
            << " unsupported or unsolvable in the world model (docs/world.md):\n";
  for (const auto& r : reasons) std::cout << "  " << r << "\n";
}

// The activities whose forpairs / fornpairs read differently under upstream's cover test and a
// matching, each with a state showing it (act::pairs_disagreements); the count of them.
size_t print_semantics(const std::vector<ActivityData>& acts) {
  size_t listed = 0;
  std::cout << "forpairs / fornpairs that upstream's cover test and a matching (goal_semantics "
               "matching) can read differently (docs/bddl.md):\n";
  for (const auto& a : acts) {
    const auto found = act::pairs_disagreements(a);
    if (found.empty()) continue;
    ++listed;
    const auto conjuncts = a.conjuncts();
    for (const auto& d : found) {
      std::cout << a.name << ": goal conjunct " << d.conjunct + 1 << " (L = " << d.threshold
                << ")\n  " << act::formula_sexpr(a, *conjuncts[d.conjunct]) << "\n";
      if (d.state.empty()) {
        std::cout << "  (no state built: its body is not made true by atoms alone)\n";
        continue;
      }
      std::cout << "  in the state where only these hold:";
      for (const auto& l : d.state) std::cout << " " << act::literal_sexpr(a, l);
      std::cout << "\n  upstream: " << (d.upstream_holds ? "satisfied" : "not satisfied")
                << "; matching: " << (d.matching_holds ? "satisfied" : "not satisfied") << "\n";
    }
  }
  std::cout << listed << " of " << acts.size() << " activities\n";
  return listed;
}

// Continuation lines of a multi-line text under the first one.
std::string indented(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '\n' ? std::string("\n  ") : std::string(1, c);
  return out;
}

void show(const ActivityData& a, const std::string& origin, size_t max_options) {
  std::cout << "activity " << a.name << " (problem " << a.problem_name << ", version " << a.version
            << ")\nsource: " << origin << "\n\nobjects (" << a.objects.size() << "):\n";
  for (const auto& o : a.objects) {
    std::cout << "  " << std::left << std::setw(28) << o.name << std::setw(22) << o.display_name
              << std::setw(14) << (o.room >= 0 ? a.rooms[static_cast<size_t>(o.room)] : "-")
              << abilities_to_string(o.abilities) << "\n";
  }
  std::cout << "\ninitial state (" << a.init.size() << " literals):\n";
  for (const auto& l : a.init) std::cout << "  " << act::literal_sexpr(a, l) << "\n";
  const auto conjuncts = a.conjuncts();
  std::cout << "\ngoal (" << conjuncts.size() << " conjuncts):\n";
  for (const Formula* c : conjuncts) std::cout << "  " << act::formula_sexpr(a, *c) << "\n";
  std::cout << "\nground goal options (" << a.options.size() << "):\n";
  for (size_t i = 0; i < a.options.size() && i < max_options; ++i) {
    std::cout << "  option " << i << " (" << a.options[i].size() << " literals):";
    for (const auto& l : a.options[i]) std::cout << " " << act::literal_sexpr(a, l);
    std::cout << "\n";
  }
  if (a.options.size() > max_options)
    std::cout << "  ... " << a.options.size() - max_options << " more (--max-options)\n";
  std::cout << "\ngoal text:\n  " << a.goal_text << "\n\ninitial-state text:\n  " << a.init_text
            << "\n\ndescription:\n  " << indented(a.description_text) << "\n";
}

// How long the solvability check's plan search may run (--budget): a number of states, or
// seconds ("5s") with the planner's default state cap as well.
struct SearchBudget {
  size_t states = world::PlanOptions{}.max_expansions;
  double seconds = 5;
  std::string text() const {
    std::ostringstream os;
    if (seconds > 0) {
      os << seconds << " s";
    } else {
      os << states << " states";
    }
    return os.str();
  }
};

// "5s", "0.5s": seconds; "200000": states.
std::string parse_budget(const std::string& text, SearchBudget& out) {
  std::string usage =  // not const: returned by value, so moved
      "expected seconds (5s) or a number of states (200000), got '" + text.substr(0, 40) + "'";
  const bool secs = !text.empty() && text.back() == 's';
  const std::string number = secs ? text.substr(0, text.size() - 1) : text;
  if (number.empty() || number.size() > 20 ||
      number.find_first_not_of("0123456789.") != std::string::npos)
    return usage;
  try {
    if (secs) {
      out.seconds = std::stod(number);
      if (!(out.seconds > 0) || out.seconds > 1e6) return usage;
    } else {
      if (number.find('.') != std::string::npos) return usage;
      out.states = std::stoull(number);
      out.seconds = 0;
      if (out.states == 0) return usage;
    }
  } catch (const std::exception&) {
    return usage;
  }
  return "";
}

struct CheckArgs {
  std::string name;
  ActivitySource source;
  SimulatorChoice simulator{study::kDefaultSimulator, {}};
  uint64_t seed = 0;
  SearchBudget budget;
};

// After a reset every movable object rests somewhere: some kinematic fact relates it.
testing::Report check_placed(Simulator& sim, const ActivityData& activity, uint64_t seed) {
  testing::Report r("reset of '" + activity.name + "'");
  const StepResult& reset = sim.reset(seed, {}, kObsFacts);
  const Spaces& spaces = sim.spaces();
  std::vector<bool> placed(static_cast<size_t>(spaces.n_objects), false);
  for (const Fact& f : reset.observation.facts) {
    const bool kinematic = f.predicate == Predicate::Inside || f.predicate == Predicate::OnTop ||
                           f.predicate == Predicate::Under || f.predicate == Predicate::OnFloor ||
                           f.predicate == Predicate::NextTo;
    if (kinematic && f.a >= 0 && f.a < spaces.n_objects) placed[static_cast<size_t>(f.a)] = true;
  }
  for (int32_t i = 0; i < spaces.n_objects; ++i) {
    const ObjectInfo& o = activity.objects[static_cast<size_t>(spaces.activity_object[i])];
    r.expect(o.fixed() || placed[static_cast<size_t>(i)],
             "object '" + o.name +
                 "' rests nowhere after reset (no inside, ontop, under, "
                 "onfloor or nextto fact)");
  }
  return r;
}

// A plan on the world model reaches the goal when executed in the simulator; `undecided`
// when the search spent its budget without finding one or proving there is none.
testing::Report check_solvable(Context& ctx, const CheckArgs& args, Simulator& sim,
                               const ActivityData& activity, bool& undecided) {
  testing::Report r("plan for '" + activity.name + "'");
  const PlanningWorld planning(ctx, args.simulator, activity);
  world::PlanOptions options;
  options.max_expansions = args.budget.states;
  options.max_seconds = args.budget.seconds;
  const world::PlanResult plan = world::plan(planning.world(), args.seed, options);
  undecided = !plan.found && plan.out_of_budget;
  if (undecided) {
    r.fail("not shown solvable within the budget of " + args.budget.text() + ": " + plan.reason +
           " without finding a plan or proving there is none (--budget to search longer)");
    return r;
  }
  if (!r.expect(plan.found, "no plan: " + plan.reason)) return r;
  const world::Execution run = world::execute(sim, args.seed, plan.actions);
  r.expect(run.success, "the plan of " + std::to_string(plan.actions.size()) +
                            " actions did not reach the goal in simulator '" + args.simulator.name +
                            "'");
  return r;
}

// One check's report and how long it took.
struct Timed {
  std::string what;
  testing::Report report;
  double seconds = 0;
};

template <class F>
void timed(std::vector<Timed>& out, const std::string& what, F&& check) {
  const auto start = std::chrono::steady_clock::now();
  testing::Report report = check();
  out.push_back({what, std::move(report),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()});
}

int check(Context& ctx, const CheckArgs& args) {
  const auto& reg = ctx.registry();
  const study::ActivityChoice choice = args.source.choose(ctx, args.name);
  std::vector<Timed> reports;
  ActivityData raw;
  timed(reports, "as plugin '" + choice.plugin.name + "' gives it", [&] {
    raw = reg.make_activity(choice.plugin.name, choice.plugin.params)->data();
    return testing::check_activity(raw, /*expect_completed=*/false);
  });
  const ActivityData completed = study::load_activity(reg, choice);
  const std::string categories = world_config(ctx, args.simulator).categories;
  const act::Taxonomy taxonomy = act::Taxonomy::load(act::default_taxonomy_file());
  const ActivityDiagnosis diagnosis = diagnose(completed, categories, &taxonomy);
  const bool categories_ok = print_diagnosis(diagnosis);
  testing::ActivityCheck full;
  full.known_categories = world::CategoryTable::builtin().names();
  if (categories_ok)  // the file loads
    full.known_categories = world::CategoryTable::for_activity(completed, categories).names();
  timed(reports, "completed", [&] { return testing::check_activity(completed, full); });
  bool undecided = false;
  if (categories_ok) {
    const auto make = [&] { return make_simulator(ctx, args.simulator, completed); };
    testing::SimulatorCheck sim_check;
    sim_check.seed = args.seed;
    timed(reports, "in simulator '" + args.simulator.name + "'",
          [&] { return testing::check_simulator(make, sim_check); });
    auto sim = make();
    timed(reports, "placement", [&] { return check_placed(*sim, completed, args.seed); });
    timed(reports, "solvable",
          [&] { return check_solvable(ctx, args, *sim, completed, undecided); });
  }
  bool ok = categories_ok;
  std::ostringstream checked;
  for (const Timed& t : reports) {
    std::cout << t.what << " (" << std::fixed << std::setprecision(2) << t.seconds << " s)"
              << std::defaultfloat << ": " << t.report.text() << "\n";
    const bool is_undecided = undecided && &t == &reports.back();
    if (!is_undecided) ok = ok && t.report.ok();
    if (!is_undecided && t.report.ok()) checked << (checked.tellp() > 0 ? ", " : "") << t.what;
  }
  if (ok && undecided) {
    std::cout << "activity '" << args.name << "': not shown solvable within the budget of "
              << args.budget.text() << " (passed: " << checked.str() << ")\n";
    return kExitUndecided;
  }
  std::cout << "activity '" << args.name << "': " << (ok ? "OK" : "FAILED") << "\n";
  return ok ? kExitOk : kExitRunFailure;
}

// --simulator, --param, --seed and --budget of check and validate.
void add_check_options(CLI::App* cmd, CheckArgs& args) {
  add_simulator_options(cmd, args.simulator, "simulator plugin to play it in");
  add_seed_option(cmd, args.seed, "episode seed");
  cmd->add_option_function<std::string>(
         "--budget",
         [&args](const std::string& text) {
           const std::string why = parse_budget(text, args.budget);
           if (!why.empty()) throw CLI::ValidationError("--budget", why);
         },
         "how long the plan search of the solvability check may run: seconds (5s) or states "
         "(200000); past it the check ends 'not shown solvable within the budget', exit 3")
      ->type_name("SECONDSs|STATES")
      ->default_str("5s");
}

// lithe activity validate FILE.bddl: the file parsed where it is (errors cite it), then
// checked as the activity of a --bddl folder: its own <activity>/ folder's parent, or a
// private folder linking it (and the categories.yaml beside it) as <stem>/problem0.bddl.
int validate_file(Context& ctx, CheckArgs args, const std::string& file) {
  namespace fs = std::filesystem;
  const fs::path path = fs::absolute(file);
  if (!fs::is_regular_file(path))
    throw InvalidArgument("no BDDL file " + file + (fs::exists(path) ? " (not a file)" : ""));
  act::load_problem(path);  // a malformed file fails here, naming its line
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code ec;
      if (!dir.empty()) fs::remove_all(dir, ec);
    }
  } cleanup;
  if (path.filename() == "problem0.bddl") {
    args.name = path.parent_path().filename().string();
    args.source.bddl = {path.parent_path().parent_path().string()};
  } else {
    args.name = path.stem().string();
    cleanup.dir = fs::temp_directory_path() / ("lithe_validate_" + std::to_string(::getpid()));
    const fs::path folder = cleanup.dir / args.name;
    fs::create_directories(folder);
    fs::create_symlink(path, folder / "problem0.bddl");
    const fs::path categories = path.parent_path() / act::kCategoriesFileName;
    if (fs::exists(categories)) fs::create_symlink(categories, folder / act::kCategoriesFileName);
    args.source.bddl = {cleanup.dir.string()};
  }
  args.source.plugin.clear();
  return check(ctx, args);
}

// lithe activities: the table (or JSON lines, or the pairs semantics check) of the activities.
int list_activities(Context& ctx, const Sources& src, const std::vector<std::string>& names,
                    bool jsonl, bool semantics) {
  int code = kExitOk;
  // First: without its data lithe stops here with one error, before asking the plugins.
  const auto taxonomy = taxonomy_of(src);
  std::vector<Entry> entries = collect(ctx, src, code);
  for (const auto& wanted : names) {
    bool found = false;
    for (const auto& e : entries) found = found || e.name == wanted;
    if (!found) code = unknown_activity(wanted, entries);
  }
  std::vector<ActivityData> acts;
  std::vector<std::string> origins;
  for (const auto& e : entries) {
    if (!names.empty() && std::find(names.begin(), names.end(), e.name) == names.end()) continue;
    auto a = load(e, taxonomy ? &*taxonomy : nullptr, src, code);
    if (!a) continue;
    if (jsonl) {
      std::cout << act::to_json_line(act::summarize(*a)) << "\n";
    } else {
      acts.push_back(std::move(*a));
      origins.push_back(e.origin);
    }
  }
  if (semantics) {
    print_semantics(acts);
  } else if (!jsonl) {
    print_table(acts, origins);
  }
  return code;
}

// lithe activity show NAME.
int show_activity(Context& ctx, const Sources& src, ActivitySource& from, const std::string& name,
                  size_t max_options) {
  int code = kExitOk;
  const study::ActivityChoice choice = from.choose(ctx, name);
  const auto& reg = ctx.registry();
  const auto& lib = reg.get(Kind::Activity, choice.plugin.name);
  const Entry e{
      name, "plugin '" + choice.plugin.name + "'", [&] {
        return reg.make_activity(choice.plugin.name, shared_params(lib, src, choice.plugin.params))
            ->data();
      }};
  const auto taxonomy = taxonomy_of(src);
  auto a = load(e, taxonomy ? &*taxonomy : nullptr, src, code);
  if (!a) return code;
  if (!print_diagnosis(diagnose(*a, "", taxonomy ? &*taxonomy : nullptr)))
    code = std::max(code, kExitUsage);
  show(*a, a->source.empty() ? e.origin : a->source, max_options);
  return code;
}

}  // namespace

void add_activities_commands(CLI::App& app, Context& ctx, Action& run) {
  auto* list = app.add_subcommand("activities", "list the activities lithe can run, by name");
  auto src = std::make_shared<Sources>();
  auto names = std::make_shared<std::vector<std::string>>();
  auto jsonl = std::make_shared<bool>(false);
  auto semantics = std::make_shared<bool>(false);
  src->add_to(list);
  list->add_option("--activity", *names, "only this activity; repeatable")->type_name("NAME");
  list->add_flag("--jsonl", *jsonl,
                 "one JSON object per line: counts, ground goal options and whether the goal "
                 "holds at init (the keys of bddl's parity fixture)");
  list->add_flag("--check-semantics", *semantics,
                 "instead of the table: the activities whose forpairs / fornpairs upstream's "
                 "cover test and a matching read differently, with a state where they do");
  list->callback([&ctx, &run, src, names, jsonl, semantics] {
    run = [&ctx, src, names, jsonl, semantics] {
      return list_activities(ctx, *src, *names, *jsonl, *semantics);
    };
  });

  auto* activity = app.add_subcommand("activity", "inspect one activity");
  activity->require_subcommand(1);
  auto* show_cmd = activity->add_subcommand(
      "show", "objects, initial state, goal, ground goal options and the three texts");
  auto show_src = std::make_shared<Sources>();
  auto show_from = std::make_shared<ActivitySource>();
  auto name = std::make_shared<std::string>();
  auto max_options = std::make_shared<size_t>(20);
  show_cmd->add_option("NAME", *name, "the activity, e.g. storing_food")->required();
  show_from->add_to(show_cmd);
  show_src->add_to(show_cmd, /*with_bddl=*/false);
  show_cmd->add_option("--max-options", *max_options, "ground goal options to print")
      ->capture_default_str()
      ->check(whole_number());
  show_cmd->callback([&ctx, &run, show_src, show_from, name, max_options] {
    run = [&ctx, show_src, show_from, name, max_options] {
      return show_activity(ctx, *show_src, *show_from, *name, *max_options);
    };
  });

  auto* check_cmd = activity->add_subcommand(
      "check",
      "the activity conformance suite on the activity as its plugin gives it and as simulators "
      "receive it (completed), its categories, then the simulator conformance suite, a reset "
      "placing every object, and a plan reaching the goal in a simulator");
  auto check_args = std::make_shared<CheckArgs>();
  check_cmd->add_option("NAME", check_args->name, "the activity")->required();
  check_args->source.add_to(check_cmd);
  add_check_options(check_cmd, *check_args);
  check_cmd->callback(
      [&ctx, &run, check_args] { run = [&ctx, check_args] { return check(ctx, *check_args); }; });

  auto* validate_cmd = activity->add_subcommand(
      "validate",
      "lithe activity check on one BDDL file (an <activity>/problem0.bddl, or any FILE.bddl, "
      "named after the file), with the categories.yaml beside it");
  auto validate_args = std::make_shared<CheckArgs>();
  auto file = std::make_shared<std::string>();
  validate_cmd->add_option("FILE", *file, "the BDDL problem file")
      ->required()
      ->type_name("FILE.bddl");
  add_check_options(validate_cmd, *validate_args);
  validate_cmd->callback([&ctx, &run, validate_args, file] {
    run = [&ctx, validate_args, file] { return validate_file(ctx, *validate_args, *file); };
  });
}

}  // namespace lithe::runner
