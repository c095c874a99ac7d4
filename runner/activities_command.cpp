// lithe activities [--bddl DIR]... [--activity NAME]... [--jsonl] and lithe activity show NAME:
// the activities lithe can run, from BDDL folders or from the activity plugins.
#include <iomanip>
#include <iostream>
#include <optional>

#include "cli.h"
#include "lithe/activity/bddl.h"
#include "lithe/activity/catalog.h"
#include "lithe/activity/complete.h"
#include "lithe/activity/errors.h"
#include "lithe/activity/summary.h"
#include "lithe/activity/text.h"
#include "lithe/host/spec_error.h"
#include "lithe/world/world.h"

namespace lithe::runner {

namespace {

namespace act = lithe::activity;

// Options shared by both commands.
struct Sources {
  std::vector<std::string> bddl;  // --bddl folders; none = the activity plugins
  std::string taxonomy;           // "" = the shipped one (act::taxonomy_setting)
  size_t option_cap = act::GroundingLimits{}.max_options;

  void add_to(CLI::App* cmd) {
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
        ->check(CLI::PositiveNumber);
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
  for (const auto& e : entries) known.push_back(e.name);
  const std::string guess = host::did_you_mean(wanted, known);
  std::cerr << "error: unknown activity '" << wanted << "'"
            << (guess.empty() ? "" : "; did you mean '" + guess + "'?") << "\n";
  return kExitUsage;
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
    // The command's options reach the plugins that declare parameters of the same meaning.
    Params shared;
    for (const auto& p : lib->params()) {
      if (p.name == "option_cap") shared.set("option_cap", static_cast<int64_t>(src.option_cap));
      if (p.name == "taxonomy") shared.set("taxonomy", src.taxonomy);
    }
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

}  // namespace

void add_activities_commands(CLI::App& app, Context& ctx, Action& run) {
  auto* list = app.add_subcommand("activities", "list the activities lithe can run, by name");
  auto src = std::make_shared<Sources>();
  auto names = std::make_shared<std::vector<std::string>>();
  auto jsonl = std::make_shared<bool>(false);
  src->add_to(list);
  list->add_option("--activity", *names, "only this activity; repeatable")->type_name("NAME");
  list->add_flag("--jsonl", *jsonl,
                 "one JSON object per line: counts, ground goal options and whether the goal "
                 "holds at init (the keys of bddl's parity fixture)");
  list->callback([&ctx, &run, src, names, jsonl] {
    run = [&ctx, src, names, jsonl] {
      int code = kExitOk;
      // First: without its data lithe stops here with one error, before asking the plugins.
      const auto taxonomy = taxonomy_of(*src);
      std::vector<Entry> entries = collect(ctx, *src, code);
      for (const auto& wanted : *names) {
        bool found = false;
        for (const auto& e : entries) found = found || e.name == wanted;
        if (!found) code = unknown_activity(wanted, entries);
      }
      std::vector<ActivityData> acts;
      std::vector<std::string> origins;
      for (const auto& e : entries) {
        if (!names->empty() && std::find(names->begin(), names->end(), e.name) == names->end())
          continue;
        auto a = load(e, taxonomy ? &*taxonomy : nullptr, *src, code);
        if (!a) continue;
        if (*jsonl) {
          std::cout << act::to_json_line(act::summarize(*a)) << "\n";
        } else {
          acts.push_back(std::move(*a));
          origins.push_back(e.origin);
        }
      }
      if (!*jsonl) print_table(acts, origins);
      return code;
    };
  });

  auto* activity = app.add_subcommand("activity", "inspect one activity");
  activity->require_subcommand(1);
  auto* show_cmd = activity->add_subcommand(
      "show", "objects, initial state, goal, ground goal options and the three texts");
  auto show_src = std::make_shared<Sources>();
  auto name = std::make_shared<std::string>();
  auto max_options = std::make_shared<size_t>(20);
  show_cmd->add_option("NAME", *name, "the activity, e.g. storing_food")->required();
  show_src->add_to(show_cmd);
  show_cmd->add_option("--max-options", *max_options, "ground goal options to print")
      ->capture_default_str();
  show_cmd->callback([&ctx, &run, show_src, name, max_options] {
    run = [&ctx, show_src, name, max_options] {
      // --bddl folders first, then the activity plugins.
      int code = kExitOk;
      const auto taxonomy = taxonomy_of(*show_src);  // first, as for lithe activities
      std::vector<Entry> entries;
      if (!show_src->bddl.empty()) entries = collect(ctx, *show_src, code);
      Sources plugins = *show_src;
      plugins.bddl.clear();
      for (auto& e : collect(ctx, plugins, code)) entries.push_back(std::move(e));
      for (const auto& e : entries) {
        if (e.name != *name) continue;
        auto a = load(e, taxonomy ? &*taxonomy : nullptr, *show_src, code);
        if (a) show(*a, e.origin, *max_options);
        return code;
      }
      return std::max(code, unknown_activity(*name, entries));
    };
  });
}

}  // namespace lithe::runner
