// Experiment specs: every mistake is an error that points at the file, line and key.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "lithe/host/files.h"
#include "lithe/host/spec_error.h"
#include "lithe/host/yaml_params.h"
#include "lithe/study/activities.h"
#include "lithe/study/spec.h"
#include "lithe/study/sweep.h"
#include "lithe/study/test/study_registry.h"

using namespace lithe;
namespace fs = std::filesystem;

namespace {

const host::Registry& registry() { return test::plugin_registry(); }

const std::string kGood =
    "lithe: 1\n"
    "name: t\n"
    "activities: [storing_food, {name: bddl, activity: locking_every_window}]\n"
    "simulator: {name: symbolic}\n"
    "encoder: {name: hashing, dim: 64}\n"
    "learner: {name: random}\n"
    "train: {episodes: 3, runs: 2}\n";

std::string error_of(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  try {
    auto doc = host::load_yaml_string(yaml, "spec.yaml");
    study::apply_overrides(doc, sets);
    study::load_spec(doc, registry());
  } catch (const host::SpecError& e) {
    return e.what();
  }
  return "";
}

std::string emit(const YAML::Node& n) {
  YAML::Emitter e;
  e << n;
  return std::string(e.c_str());
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}

}  // namespace

TEST_CASE("spec: a good spec reads, with bare and plugin-block activities", "[study][spec]") {
  REQUIRE(registry().find(Kind::Simulator, "symbolic") != nullptr);
  auto doc = host::load_yaml_string(kGood, "spec.yaml");
  study::Spec s = study::load_spec(doc, registry());
  REQUIRE(s.activities.size() == 2);
  CHECK(s.activities[0].label == "storing_food");
  CHECK(s.activities[0].plugin.name == "bddl");
  CHECK(s.activities[0].plugin.params.get_string("activity") == "storing_food");
  CHECK(s.activities[1].label == "locking_every_window");
  CHECK(s.encoder.params.get_int("dim") == 64);
  CHECK(s.train.runs == 2);
  auto resolved = study::resolved_spec(s, registry());
  CHECK(resolved["encoder"]["params"]["ngrams"].as<int>() == 2);  // defaults filled in
  CHECK(resolved["learner"]["version"].as<std::string>() == "1.0.0");
}

TEST_CASE("spec: mistakes name file, line, key and choices", "[study][spec]") {
  CHECK_THAT(error_of(replace(kGood, "train:", "trian:")),
             Catch::Contains("spec.yaml:7:1: trian: unknown key; did you mean 'train'?"));
  CHECK_THAT(error_of(replace(kGood, "lithe: 1\n", "")), Catch::Contains("add 'lithe: 1'"));
  CHECK_THAT(error_of(replace(kGood, "lithe: 1", "lithe: 2")),
             Catch::Contains("spec.yaml:1:8: lithe: spec version 2 is not supported"));
  CHECK_THAT(error_of(replace(kGood, "storing_food,", "storing_fod,")),
             Catch::Contains("spec.yaml:3:14: activities[0]: no activity plugin serves "
                             "'storing_fod'; did you mean 'storing_food'?"));
  CHECK_THAT(error_of(replace(kGood, "locking_every_window", "storing_food")),
             Catch::Contains("activities[1]: 'storing_food' is listed twice"));
  CHECK_THAT(
      error_of(replace(kGood, "activity: locking_every_window", "activity: lock")),
      Catch::Contains("activities[1].activity: activity plugin 'bddl' does not serve 'lock'"));
  CHECK_THAT(error_of(replace(kGood, "{name: hashing, dim: 64}", "{name: hash}")),
             Catch::Contains("spec.yaml:5:17: encoder.name: unknown encoder 'hash'; did you mean "
                             "'hashing'?"));
  CHECK_THAT(error_of(replace(kGood, "{name: random}", "{name: hashing}")),
             Catch::Contains("'hashing' is the encoder 'hashing', another kind"));
  CHECK_THAT(error_of(replace(kGood, "{name: random}", "{name: random, use_mask: no}")),
             Catch::Contains("learner.use_mask: 'no' is not a boolean here"));
  CHECK_THAT(error_of(replace(kGood, "{episodes: 3, runs: 2}", "{runs: 2}")),
             Catch::Contains("train: give a budget"));
  CHECK_THAT(error_of(replace(kGood, "{episodes: 3, runs: 2}", "{episodes: 3, runs: 0}")),
             Catch::Contains("train.runs: parameter 'train.runs' = 0 is out of range"));
  CHECK_THAT(error_of(replace(kGood, "name: t", "name: a/b")),
             Catch::Contains("name: use letters, digits"));
  CHECK_THAT(error_of("- just\n- a list\n"), Catch::Contains("a spec is a YAML mapping"));
}

TEST_CASE("spec: a spec that names no simulator gets simbody", "[study][spec]") {
  std::string yaml = kGood;
  yaml.replace(yaml.find("simulator: {name: symbolic}\n"), 28, "");
  auto doc = host::load_yaml_string(yaml, "spec.yaml");
  CHECK(study::load_spec(doc, registry()).simulator.name == "simbody");
}

TEST_CASE("spec: --set overrides values before they are checked", "[study][spec]") {
  REQUIRE(registry().find(Kind::Simulator, "symbolic") != nullptr);
  auto doc = host::load_yaml_string(kGood, "spec.yaml");
  study::apply_overrides(doc, {"train.episodes=9", "learner.use_mask=true", "seed=4"});
  study::Spec s = study::load_spec(doc, registry());
  CHECK(s.train.episodes == 9);
  CHECK(s.learner.params.get_bool("use_mask"));
  CHECK(s.seed == 4);
  CHECK_THAT(error_of(kGood, {"learner.use_masc=true"}),
             Catch::Contains("learner.use_masc: unknown parameter of learner 'random'; did you "
                             "mean 'use_mask'?"));
  CHECK_THAT(error_of(kGood, {"train"}), Catch::Contains("expected KEY.PATH=VALUE"));
  CHECK_THAT(error_of(kGood, {"name.x=1"}), Catch::Contains("'name' is not a mapping"));
}

TEST_CASE("spec: taxonomy names the file host-completed activities take abilities from",
          "[study][spec]") {
  const fs::path tax = fs::temp_directory_path() / "lithe_spec_test_taxonomy.json";
  {
    // Only the coffee maker has abilities here, and not the ones the shared taxonomy gives.
    std::ofstream out(tax);
    out << R"({"name": "entity.n.01", "abilities": {}, "children": [
             {"name": "coffee_maker.n.01", "abilities": {"openable": {}}, "children": []}]})";
  }
  const std::string yaml =
      std::string(
          "lithe: 1\nname: t\nactivities: [setting_the_breakfast_table]\n"
          "simulator: {name: symbolic}\nencoder: {name: hashing}\nlearner: {name: random}\n"
          "train: {episodes: 1}\ntaxonomy: ") +
      tax.string() + "\n";
  auto doc = host::load_yaml_string(yaml, "spec.yaml");
  study::Spec s = study::load_spec(doc, registry());
  CHECK(s.taxonomy == tax.string());
  const auto taxonomy = activity::Taxonomy::load(s.taxonomy);
  ActivityData own = study::load_activity(registry(), s.activities[0], &taxonomy);
  ActivityData shared = study::load_activity(registry(), s.activities[0]);
  const int32_t maker = own.find_object("coffee_maker.n.01_1");
  REQUIRE(maker >= 0);
  CHECK(own.objects[static_cast<size_t>(maker)].abilities == LITHE_ABILITY_OPENABLE);
  CHECK(shared.objects[static_cast<size_t>(maker)].abilities & LITHE_ABILITY_TOGGLEABLE);
  fs::remove(tax);
  CHECK_THAT(error_of(yaml), Catch::Contains("spec.yaml:8:11: taxonomy: no such file"));
}

TEST_CASE("spec: the fuzz seeds and regression inputs are read or refused with lithe errors",
          "[study][spec]") {
  // The inputs tests/fuzz/spec_reader_fuzz starts from, read the same way: YAML, then --set
  // arguments after NUL bytes. Each regression_* input crashed, hung or was misread once.
  size_t files = 0;
  for (const auto& e :
       fs::directory_iterator(fs::path(LITHE_SOURCE_DIR) / "tests/fuzz/spec_seeds")) {
    INFO(e.path().string());
    std::ifstream in(e.path(), std::ios::binary);
    const std::string input((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::vector<std::string> parts;
    size_t start = 0;
    for (size_t nul; (nul = input.find('\0', start)) != std::string::npos; start = nul + 1)
      parts.push_back(input.substr(start, nul - start));
    parts.push_back(input.substr(start));
    const bool regression = e.path().filename().string().rfind("regression_", 0) == 0;
    try {
      host::YamlDoc doc = host::load_yaml_string(parts[0], e.path().string());
      study::apply_overrides(doc, std::vector<std::string>(parts.begin() + 1, parts.end()));
      study::load_spec(doc, registry());
      CHECK_FALSE(regression);  // every regression input is one that must be refused
    } catch (const lithe::Error& err) {
      INFO(err.what());
      CHECK(regression);
    }
    ++files;
  }
  CHECK(files >= 10);
}

namespace {
const std::string kTransfer =
    "lithe: 1\n"
    "name: t\n"
    "study: transfer\n"
    "activities: [storing_food, locking_every_window, cleaning_microwave_oven]\n"
    "simulator: {name: symbolic}\n"
    "encoder: {name: hashing, dim: 64}\n"
    "learner: {name: ppo}\n"
    "train: {episodes: 3, runs: 2}\n"
    "transfer:\n"
    "  sources: [locking_every_window]\n"
    "  episodes: 20\n"
    "  windows: [10, 20]\n"
    "  variants:\n"
    "    paper: {}\n"
    "    frozen: {freeze_trunk_updates: 4, kl_to_source: 0.5}\n";
}  // namespace

TEST_CASE("spec: a transfer study reads with its defaults and variants", "[study][spec]") {
  REQUIRE(registry().find(Kind::Learner, "ppo") != nullptr);
  auto doc = host::load_yaml_string(kTransfer, "spec.yaml");
  study::Spec s = study::load_spec(doc, registry());
  CHECK(s.study == study::StudyKind::transfer);
  CHECK(s.transfer.sources == std::vector<std::string>{"locking_every_window"});
  CHECK(s.transfer.targets.size() == 3);  // default: every activity
  CHECK(s.transfer.pairs().size() == 2);  // source != target
  CHECK(s.transfer.seeds == 3);
  REQUIRE(s.transfer.variants.size() == 2);
  CHECK(s.transfer.variants[1].name == "frozen");
  CHECK(s.transfer.variants[1].options.get_int("freeze_trunk_updates") == 4);
  CHECK(s.transfer.variants[1].options.get_float("kl_to_source") == 0.5);
  CHECK(s.scratch_activities().size() == 1);  // transfer: the sources' scratch runs only
  // threads never reaches the resolved spec: a study resumes under any thread count.
  auto threaded = host::load_yaml_string(kTransfer + "threads: 2\n", "spec.yaml");
  study::Spec t = study::load_spec(threaded, registry());
  CHECK(t.threads == 2);
  CHECK(emit(study::resolved_spec(s, registry())) == emit(study::resolved_spec(t, registry())));
  // The default variant is the learner's own rule, named paper.
  auto plain = host::load_yaml_string(
      replace(kTransfer,
              "  variants:\n    paper: {}\n    frozen: {freeze_trunk_updates: 4, "
              "kl_to_source: 0.5}\n",
              ""),
      "spec.yaml");
  study::Spec p = study::load_spec(plain, registry());
  REQUIRE(p.transfer.variants.size() == 1);
  CHECK(p.transfer.variants[0].name == "paper");
  CHECK(p.transfer.variants[0].options.values().empty());
  CHECK(p.transfer.windows == std::vector<uint64_t>{10, 20});
}

TEST_CASE("spec: the runs a study plans are counted and a plan above max_runs refused",
          "[study][spec]") {
  study::Spec s = study::load_spec(host::load_yaml_string(kTransfer, "spec.yaml"), registry());
  // 1 source x 2 runs; 2 targets x 3 seeds; 2 variants x 2 pairs x 3 seeds.
  CHECK(s.run_count().scratch == 2);
  CHECK(s.run_count().baselines == 6);
  CHECK(s.run_count().transfers == 12);
  CHECK(s.run_count().total() == 20);
  CHECK(s.max_runs == study::kDefaultMaxRuns);
  // int64's largest train.runs was read, then filled memory in run_study: refused at the key,
  // with the count and the limit.
  const std::string huge = std::to_string(INT64_MAX);
  CHECK_THAT(error_of(kGood, {"train.runs=" + huge}),
             Catch::StartsWith("--set train.runs=" + huge + ": train.runs: the study plans " +
                               std::to_string(2 * static_cast<uint64_t>(INT64_MAX)) + " runs") &&
                 Catch::Contains("2 activities x train.runs " + huge) &&
                 Catch::Contains("more than max_runs (100000)"));
  // Counts whose product passes 2^64 saturate rather than wrap to something small.
  CHECK_THAT(error_of(kTransfer, {"transfer.seeds=" + huge, "train.runs=" + huge}),
             Catch::Contains("the study plans 18446744073709551615 or more runs"));
  // The limit is the spec's to raise (or lower), and leaves the resolved spec alone.
  CHECK(error_of(kGood, {"train.runs=60000", "max_runs=120000"}).empty());
  CHECK_THAT(error_of(kGood, {"max_runs=3"}),
             Catch::Contains("spec.yaml:7:") && Catch::Contains("the study plans 4 runs"));
  CHECK_THAT(error_of(kGood, {"max_runs=0"}), Catch::Contains("max_runs"));
  auto limited = host::load_yaml_string(kTransfer + "max_runs: 20\n", "spec.yaml");
  const study::Spec l = study::load_spec(limited, registry());
  CHECK(l.max_runs == 20);
  CHECK(emit(study::resolved_spec(s, registry())) == emit(study::resolved_spec(l, registry())));
}

TEST_CASE("spec: study-kind and transfer mistakes are found before anything runs",
          "[study][spec]") {
  REQUIRE(registry().find(Kind::Learner, "ppo") != nullptr);
  CHECK(error_of(kTransfer).empty());
  // A variant option the learner's init_from does not take: at the variant, with the valid ones.
  CHECK_THAT(error_of(replace(kTransfer, "freeze_trunk_updates: 4", "freeze_trunk: 4")),
             Catch::Contains("spec.yaml:15:5: transfer.variants.frozen: learner 'ppo' refuses "
                             "these init_from options") &&
                 Catch::Contains("unknown parameter 'freeze_trunk' for ppo init_from; did you mean "
                                 "'freeze_trunk_updates'?") &&
                 Catch::Contains("freeze_trunk_updates"));
  CHECK_THAT(error_of(replace(kTransfer, "kl_to_source: 0.5", "kl_to_source: -1.0")),
             Catch::Contains("transfer.variants.frozen") && Catch::Contains("kl_to_source"));
  CHECK_THAT(error_of(replace(kTransfer, "{name: ppo}", "{name: random}")),
             Catch::Contains("learner 'random' does not support transfer"));
  CHECK_THAT(error_of(replace(kTransfer, "sources: [locking_every_window]",
                              "sources: [locking_every_windw]")),
             Catch::Contains("spec.yaml:10:13: transfer.sources[0]: 'locking_every_windw' is not "
                             "one of the study's activities; did you mean "
                             "'locking_every_window'?") &&
                 Catch::Contains("Valid: storing_food, locking_every_window"));
  CHECK_THAT(error_of(replace(kTransfer, "windows: [10, 20]", "windows: [10, 40]")),
             Catch::Contains("transfer.windows: window 40 is longer than the 20 episodes"));
  CHECK_THAT(error_of(replace(kTransfer, "windows: [10, 20]", "windows: [10, 10]")),
             Catch::Contains("transfer.windows[1]: window 10 is listed twice"));
  CHECK_THAT(error_of(replace(kTransfer, "    paper: {}", "    scratch: {}")),
             Catch::Contains("transfer.variants.scratch: 'scratch' names the scratch baseline"));
  CHECK_THAT(error_of(replace(kTransfer, "  episodes: 20", "  episode: 20")),
             Catch::Contains("transfer.episode: unknown key; did you mean 'episodes'?"));
  CHECK_THAT(
      error_of(replace(kTransfer, "study: transfer", "study: transfr")),
      Catch::Contains("study:") && Catch::Contains("similarity") && Catch::Contains("paper"));
  // Each kind reads its own blocks.
  CHECK_THAT(error_of(replace(kTransfer, "study: transfer", "study: scratch")),
             Catch::Contains("spec.yaml:10:3: transfer: study scratch does not use 'transfer' "
                             "(read by study transfer and paper)"));
  CHECK_THAT(error_of(replace(kTransfer, "study: transfer", "study: paper")),
             Catch::Contains("encoders: missing (study paper needs it)"));
  CHECK_THAT(error_of(replace(kGood, "name: t\n", "name: t\nstudy: transfer\n")),
             Catch::Contains("transfer: missing (study transfer needs it)"));
  CHECK_THAT(error_of(kTransfer + "encoders: [{name: hashing}, {name: hashing, dim: 8}]\n"),
             Catch::Contains("encoders[1]: a second encoder named 'hashing'"));
  CHECK(error_of(kTransfer + "encoders: [{name: hashing}, {name: hashing, label: h8, dim: 8}]\n")
            .empty());
  CHECK_THAT(error_of(kTransfer + "analysis: {resample: 10}\n"),
             Catch::Contains("analysis.resample: unknown key; did you mean 'resamples'?"));
  CHECK_THAT(error_of(kTransfer + "threads: -1\n"), Catch::Contains("threads"));
  const std::string similarity =
      "lithe: 1\nname: s\nstudy: similarity\nactivities: [storing_food]\n"
      "encoders: [{name: hashing}]\n";
  CHECK(error_of(similarity).empty());
  CHECK_THAT(error_of(similarity + "learner: {name: random}\n"),
             Catch::Contains("learner: study similarity does not use 'learner'"));
}

TEST_CASE("spec: the shipped configs are valid, and paper.yaml is the paper's design",
          "[study][spec][configs]") {
  const fs::path configs = fs::path(LITHE_SOURCE_DIR) / "configs";
  size_t read = 0;
  for (const auto& e : fs::directory_iterator(configs)) {
    INFO(e.path().string());
    const std::string file = e.path().string();
    if (study::has_sweep(host::load_yaml_file(file))) {
      const auto sweep = study::load_sweep([&] { return host::load_yaml_file(file); }, registry());
      CHECK(sweep.settings.size() > 1);
    } else {
      CHECK_NOTHROW(study::load_spec(host::load_yaml_file(file), registry()));
    }
    ++read;
  }
  CHECK(read >= 5);  // quickstart, paper, lithe, learning_gap, sweep
  const study::Spec paper =
      study::load_spec(host::load_yaml_file((configs / "paper.yaml").string()), registry());
  const std::vector<std::string> hard = {
      "storing_food", "cleaning_kitchen_cupboard", "putting_away_Halloween_decorations",
      "collect_misplaced_items", "putting_dishes_away_after_cleaning"};
  std::vector<std::string> seven = hard;
  seven.insert(seven.end(), {"locking_every_window", "cleaning_microwave_oven"});
  // Every activity a source, window and microwave "only used as source tasks": 7 x 5 - 5 pairs.
  CHECK(paper.study == study::StudyKind::paper);
  CHECK(paper.transfer.sources == seven);
  CHECK(paper.transfer.targets == hard);
  CHECK(paper.transfer.pairs().size() == 30);
  CHECK(paper.train.episodes == 512);
  CHECK(paper.train.runs == 3);
  CHECK(paper.transfer.episodes == 160);
  CHECK(paper.transfer.windows == std::vector<uint64_t>{80, 160});
  CHECK(paper.transfer.seeds >= 3);
  // The paper's learner: unmasked, factored heads, index-scored objects (ppo's defaults).
  CHECK_FALSE(paper.learner.params.has("use_mask"));
  CHECK_FALSE(paper.learner.params.has("object_head"));
  CHECK_FALSE(paper.learner.params.has("action_head"));
  // lithe.yaml: the same pairs and budgets, lithe's settings, remedies against the paper's rule.
  const study::Spec lithe =
      study::load_spec(host::load_yaml_file((configs / "lithe.yaml").string()), registry());
  CHECK(lithe.transfer.pairs() == paper.transfer.pairs());
  CHECK(lithe.train.episodes == paper.train.episodes);
  CHECK(lithe.transfer.windows == paper.transfer.windows);
  CHECK(lithe.learner.params.get_bool("use_mask"));
  CHECK(lithe.learner.params.get_string("object_head") == "name");
  REQUIRE(lithe.transfer.variants.size() >= 2);
  CHECK(lithe.transfer.variants[0].name == "paper");
}

TEST_CASE("spec: plugin_path names plugin folders relative to the spec's folder", "[study][spec]") {
  const fs::path dir = fs::temp_directory_path() / "lithe_spec_test_plugin_path";
  fs::remove_all(dir);
  fs::create_directories(dir / "specs");
  fs::create_directories(dir / "my_plugins");
  const std::string spec_file = (dir / "specs" / "spec.yaml").string();
  auto paths_of = [&](const std::string& value) {
    return study::spec_plugin_paths(host::load_yaml_string(kGood + value, spec_file));
  };
  CHECK(paths_of("").empty());
  CHECK(paths_of("plugin_path: ../my_plugins\n") ==
        std::vector<std::string>{(dir / "my_plugins").string()});
  CHECK(paths_of("plugin_path: [../my_plugins, " + dir.string() + "]\n").size() == 2);
  auto error = [&](const std::string& value) {
    try {
      paths_of(value);
    } catch (const host::SpecError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK_THAT(error("plugin_path: ../no_plugins\n"),
             Catch::Contains("plugin_path: no such file or folder") &&
                 Catch::Contains("relative to the spec's folder"));
  CHECK_THAT(error("plugin_path: [../my_plugins, specs/spec.yaml]\n"),
             Catch::Contains("plugin_path[1]"));
  CHECK_THAT(error("plugin_path: {a: 1}\n"), Catch::Contains("expected a folder"));
  // load_spec accepts the key (and records the folders) once the registry has them.
  auto doc = host::load_yaml_string(kGood + "plugin_path: ../my_plugins\n", spec_file);
  CHECK(study::load_spec(doc, registry()).plugin_paths.size() == 1);
  fs::remove_all(dir);
}

TEST_CASE("spec: the files path parameters name get checksums for the provenance",
          "[study][spec][provenance]") {
  const fs::path dir = fs::temp_directory_path() / "lithe_spec_test_path_checksums";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path table = dir / "categories.yaml";
  std::ofstream(table) << "categories: {}\n";
  auto sums = [&] {
    auto doc = host::load_yaml_string(
        replace(kGood, "{name: symbolic}", "{name: symbolic, categories: categories.yaml}"),
        (dir / "spec.yaml").string());
    const study::Spec s = study::load_spec(doc, registry());
    CHECK(s.simulator.params.get_string("categories") == table.string());  // the spec's folder
    return study::path_checksums(s.simulator, Kind::Simulator, registry());
  };
  const auto first = sums();
  REQUIRE(first.size() == 1);
  CHECK(first[0].param == "categories");
  CHECK(first[0].path == table.string());
  CHECK(first[0].checksum == host::checksum(table));
  std::ofstream(table) << "categories: {}\n# edited\n";
  CHECK(sums()[0].checksum != first[0].checksum);
  // Plugins whose path parameters name nothing record nothing.
  auto doc = host::load_yaml_string(kGood, "spec.yaml");
  CHECK(study::path_checksums(study::load_spec(doc, registry()).encoder, Kind::Encoder, registry())
            .empty());
  fs::remove_all(dir);
}

namespace {
const std::string kRuleStudy =
    "lithe: 1\n"
    "name: rules\n"
    "study: transfer\n"
    "simulator: {name: symbolic}\n"
    "encoder: {name: hashing, dim: 64}\n"
    "learner: {name: ppo}\n"
    "train: {episodes: 3}\n";

const study::LeftOut* left_out(const study::Spec& s, const std::string& activity) {
  for (const auto& l : s.left_out)
    if (l.activity == activity) return &l;
  return nullptr;
}
}  // namespace

TEST_CASE("spec: activities: all is every activity the world can run, the rest listed with why",
          "[study][spec][rules]") {
  const study::Spec s =
      test::spec_from_yaml(kRuleStudy + "activities: all\ntransfer: {}\n", "spec.yaml", registry());
  const std::vector<std::string> catalog = study::ActivityCatalog(registry()).names();
  CHECK(s.activities.size() + s.left_out.size() == catalog.size());
  // docs/world.md's table: these are proven unsolvable in the world model, before any search.
  for (const char* name :
       {"cleaning_up_after_a_meal", "making_tea", "preserving_food", "cleaning_bedroom",
        "packing_car_for_trip", "serving_a_meal", "storing_the_groceries"}) {
    INFO(name);
    const study::LeftOut* l = left_out(s, name);
    REQUIRE(l != nullptr);
    CHECK(l->rule == "activities");
    CHECK_THAT(l->reason, Catch::StartsWith("unsolvable in the world model: "));
  }
  CHECK(s.left_out.size() == 7);
  CHECK(s.activity("storing_food").plugin.name == "bddl");
  // sources and targets default to every activity of the rule: all ordered pairs.
  CHECK(s.transfer.pairs().size() == s.activities.size() * (s.activities.size() - 1));
  CHECK_FALSE(s.run_count().at_most);
}

TEST_CASE("spec: exclude, select and learned_below shape the sets, the transfer planned later",
          "[study][spec][rules]") {
  const study::Spec s = test::spec_from_yaml(
      kRuleStudy +
          "activities: {select: [storing_food, locking_every_window, cleaning_microwave_oven,\n"
          "                      making_tea], exclude: [making_tea]}\n"
          "transfer:\n"
          "  sources: {exclude: [cleaning_microwave_oven]}\n"
          "  targets: {select: all, learned_below: 150}\n",
      "spec.yaml", registry());
  REQUIRE(s.activities.size() == 3);  // making_tea excluded (named in select: not judged)
  REQUIRE(s.left_out.size() == 2);
  CHECK(s.left_out[0].activity == "making_tea");
  CHECK(s.left_out[0].reason == "excluded by activities.exclude");
  CHECK(s.left_out[1].activity == "cleaning_microwave_oven");
  CHECK(s.left_out[1].rule == "transfer.sources");
  CHECK(s.transfer.sources == std::vector<std::string>{"storing_food", "locking_every_window"});
  REQUIRE(s.transfer.learned_below);
  CHECK(*s.transfer.learned_below == 150);
  // The candidate targets are screened by scratch: all three train from scratch.
  CHECK(s.scratch_activities().size() == 3);
  const study::RunCount c = s.run_count();
  CHECK(c.at_most);
  CHECK(c.transfers == 4 * 3);  // 2 sources x 2 targets each x 3 seeds, at most
  // Recorded as the rule, so a folder resumes only under the same threshold.
  const std::string resolved = emit(study::resolved_spec(s, registry()));
  CHECK_THAT(resolved, Catch::Contains("learned_below: 150"));
  CHECK_THAT(resolved, Catch::Contains("select:"));
}

TEST_CASE("spec: rule mistakes name the line, key and valid choices", "[study][spec][rules]") {
  CHECK_THAT(
      error_of(kRuleStudy + "activities: {select: all, exclud: [storing_food]}\ntransfer: {}\n"),
      Catch::Contains("spec.yaml:8:27: activities.exclud: unknown key; did you mean "
                      "'exclude'? Valid keys: select, exclude"));
  CHECK_THAT(error_of(kRuleStudy + "activities: {exclude: [storng_food]}\ntransfer: {}\n"),
             Catch::Contains("spec.yaml:8:24: activities.exclude[0]: 'storng_food' is not one of "
                             "the study's activities; did you mean 'storing_food'?"));
  CHECK_THAT(error_of(kRuleStudy + "activities: {select: every}\ntransfer: {}\n"),
             Catch::Contains("spec.yaml:8:22: activities.select: expected all or a list"));
  CHECK_THAT(error_of(kRuleStudy + "activities: alll\ntransfer: {}\n"),
             Catch::Contains("spec.yaml:8:13: activities: expected a non-empty list"));
  const std::string two = kRuleStudy + "activities: [storing_food, locking_every_window]\n";
  CHECK_THAT(error_of(two + "transfer: {sources: {learned_below: 10}}\n"),
             Catch::Contains("spec.yaml:9:22: transfer.sources.learned_below: unknown key"));
  CHECK_THAT(error_of(two + "transfer: {targets: {learned_below: high}}\n"),
             Catch::Contains("spec.yaml:9:37: transfer.targets.learned_below:"));
  CHECK_THAT(error_of(two + "transfer: {targets: al}\n"),
             Catch::Contains("spec.yaml:9:21: transfer.targets: expected a list of activities, "
                             "all, or {select: all, exclude: [NAME, ...]} (or {learned_below: R}), "
                             "got 'al'; did you mean 'all'?"));
  CHECK_THAT(
      error_of(two + "transfer: {targets: {exclude: [storing_food, locking_every_window]}}\n"),
      Catch::Contains("transfer.targets: the rule selects no activity"));
}

TEST_CASE("spec: behavior100.yaml is every runnable activity, all pairs, screened targets",
          "[study][spec][configs][rules]") {
  const study::Spec s = study::load_spec(
      host::load_yaml_file((fs::path(LITHE_SOURCE_DIR) / "configs" / "behavior100.yaml").string()),
      registry());
  CHECK(s.study == study::StudyKind::paper);
  CHECK(s.simulator.name == "symbolic");
  // The 100 less the 7 proven unsolvable, and the breakfast plugin's activity excluded.
  CHECK(s.activities.size() == 93);
  CHECK(s.left_out.size() == 8);
  CHECK(s.transfer.sources.size() == 93);
  CHECK(s.transfer.targets.size() == 93);
  REQUIRE(s.transfer.learned_below);
  CHECK(*s.transfer.learned_below == 150);
  CHECK(s.transfer.pairs().size() == 93 * 92);
  CHECK(s.transfer.seeds >= 3);
  CHECK(s.transfer.episodes == 160);
  CHECK(s.transfer.windows == std::vector<uint64_t>{80, 160});
  CHECK(s.train.episodes == 512);
  REQUIRE(s.encoders.size() == 2);  // every shipped encoder that needs no checkpoint
  CHECK(s.encoders[0].label == "wordnet");
  CHECK(s.encoders[1].label == "hashing");
  CHECK(s.run_count().total() <= s.max_runs);
}
