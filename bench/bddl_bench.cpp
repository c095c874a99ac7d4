// bddl_bench: parses, grounds and renders every BDDL activity of a folder (default: the 100
// BEHAVIOR-100 activities shipped with lithe) and prints the timings as JSON, medians over repeats.
// Also the per-step costs simulators pay: goal evaluation, conjunct and option counting, state text
// rendering.
//
//   bddl_bench [FOLDER] [--repeats N]
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lithe/activity/bddl.h"
#include "lithe/activity/catalog.h"
#include "lithe/activity/complete.h"
#include "lithe/activity/goal.h"
#include "lithe/activity/grounding.h"
#include "lithe/activity/taxonomy.h"
#include "lithe/activity/text.h"

namespace act = lithe::activity;
using Clock = std::chrono::steady_clock;

namespace {

volatile size_t g_sink = 0;
// Keeps a measured result alive so the work is not optimised away.
void keep(size_t v) { g_sink = g_sink + v; }

template <class F>
double seconds(F&& f) {
  const auto t0 = Clock::now();
  f();
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Median over `repeats` runs of f, in milliseconds.
template <class F>
double median_ms(int repeats, F&& f) {
  std::vector<double> t;
  t.reserve(static_cast<size_t>(repeats));
  for (int r = 0; r < repeats; ++r) t.push_back(seconds(f) * 1e3);
  return median(t);
}

// Nanoseconds per call of f: enough calls to take ~2 ms, the best of 5 such runs (the machine
// is shared; preemptions only ever add time).
template <class F>
double ns_per_call(F&& f) {
  size_t n = 1;
  auto run = [&] {
    return seconds([&] {
      for (size_t i = 0; i < n; ++i) f();
    });
  };
  while (run() < 2e-3) n *= 2;
  double best = run();
  for (int k = 0; k < 4; ++k) best = std::min(best, run());
  return best * 1e9 / static_cast<double>(n);
}

// A state as a dense table, the way a simulator keeps it: one byte per (predicate, a, b).
struct DenseState {
  size_t n;
  std::vector<uint8_t> bits;
  explicit DenseState(const lithe::ActivityData& a)
      : n(a.objects.size()), bits(lithe::kNumPredicates * n * (n + 1), 0) {
    for (const auto& l : a.init)
      if (l.negations == 0 && l.predicate != lithe::Predicate::InRoom)
        bits[index(l.predicate, l.a, l.b)] = 1;
  }
  size_t index(lithe::Predicate p, int32_t a, int32_t b) const {
    return (static_cast<size_t>(p) * n + static_cast<size_t>(a)) * (n + 1) +
           static_cast<size_t>(b + 1);
  }
  bool operator()(lithe::Predicate p, int32_t a, int32_t b) const { return bits[index(p, a, b)]; }
  // Makes every literal of the option hold (a state where the whole goal is checked).
  void satisfy(const std::vector<lithe::Literal>& option) {
    for (const auto& l : option) bits[index(l.predicate, l.a, l.b)] = (l.negations & 1) ? 0 : 1;
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::string folder = act::default_activities_folder().string();
  int repeats = 21;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--repeats" && i + 1 < argc) {
      repeats = std::max(1, std::atoi(argv[++i]));
    } else if (arg == "-h" || arg == "--help") {
      std::cout << "usage: bddl_bench [FOLDER] [--repeats N]\n";
      return 0;
    } else {
      folder = arg;
    }
  }

  const auto files = act::find_bddl_files({folder});
  std::vector<std::string> texts;
  const double read_ms =
      seconds([&] {
        for (const auto& f : files)
          texts.push_back(act::read_text_file(f.file, act::ReadLimits{}.max_bytes));
      }) *
      1e3;

  std::vector<lithe::ActivityData> parsed(files.size());
  const double parse_ms = median_ms(repeats, [&] {
    for (size_t i = 0; i < files.size(); ++i)
      parsed[i] = act::parse_problem(texts[i], files[i].file.string(), files[i].activity);
  });
  const double ground_ms = median_ms(repeats, [&] {
    for (const auto& a : parsed) keep(act::ground_options(a).size());
  });
  const double texts_ms = median_ms(repeats, [&] {
    for (auto a : parsed) {
      act::fill_display_names(a);
      keep(act::description_text(a).size());
    }
  });
  std::vector<lithe::ActivityData> done;
  const double complete_ms = median_ms(repeats, [&] {
    done = parsed;
    for (auto& a : done) act::complete_activity(a, nullptr);
  });
  const double taxonomy_ms = median_ms(std::min(repeats, 5), [&] {
    keep(act::Taxonomy::load(act::default_taxonomy_file()).size());
  });

  // Per-step costs, per activity; reported as the median and the maximum over activities.
  std::vector<double> holds_ns, solved_ns, conjuncts_ns, option_ns, render_ns, facts;
  size_t solved = 0;
  for (const auto& a : done) {
    const act::GroundGoal goal = act::compile_goal(a);
    const DenseState state(a);
    holds_ns.push_back(ns_per_call([&] { keep(goal.holds(state)); }));
    DenseState goal_state = state;
    goal_state.satisfy(a.options[0]);
    solved += goal.holds(goal_state);
    solved_ns.push_back(ns_per_call([&] { keep(goal.holds(goal_state)); }));
    conjuncts_ns.push_back(ns_per_call([&] { keep(goal.satisfied_conjuncts(state)); }));
    option_ns.push_back(ns_per_call([&] { keep(act::count_satisfied(a.options[0], state)); }));
    std::vector<lithe::Fact> init_facts;
    std::vector<std::string> names;
    for (const auto& o : a.objects) names.push_back(o.display_name);
    for (const auto& l : a.init)
      if (l.negations == 0 && l.predicate != lithe::Predicate::InRoom)
        init_facts.push_back({l.predicate, l.a, l.b});
    std::string out;
    render_ns.push_back(ns_per_call([&] {
      act::render_facts(init_facts.data(), init_facts.size(), names, out);
      keep(out.size());
    }));
    facts.push_back(static_cast<double>(init_facts.size()));
  }
  auto stat = [&](const std::vector<double>& v) {
    const auto worst = std::max_element(v.begin(), v.end());
    return nlohmann::json{{"median", median(v)},
                          {"max", *worst},
                          {"max_activity", done[static_cast<size_t>(worst - v.begin())].name}};
  };

  size_t options = 0;
  for (const auto& a : done) options += a.options.size();
  const nlohmann::json out{{"benchmark", "bddl"},
                           {"folder", folder},
                           {"activities", files.size()},
                           {"ground_options", options},
                           {"repeats", repeats},
                           {"all_activities_ms",
                            {{"read_files", read_ms},
                             {"parse", parse_ms},
                             {"ground", ground_ms},
                             {"render_texts", texts_ms},
                             {"complete", complete_ms},
                             {"parse_and_complete", parse_ms + complete_ms}}},
                           {"taxonomy_load_ms", taxonomy_ms},
                           {"option0_states_where_goal_holds", solved},
                           {"per_call_ns",
                            {{"goal_holds_at_init", stat(holds_ns)},
                             {"goal_holds_at_option0", stat(solved_ns)},
                             {"satisfied_conjuncts", stat(conjuncts_ns)},
                             {"count_satisfied_option0", stat(option_ns)},
                             {"render_init_facts", stat(render_ns)}}},
                           {"init_facts_per_activity", stat(facts)}};
  std::cout << out.dump(2) << "\n";
  return 0;
}
