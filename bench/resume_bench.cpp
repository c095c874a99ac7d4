// How long resuming a finished study takes as its run count grows (docs/benchmarks.md,
// "resume_bench"): fabricates the folder of a finished transfer study of A activities (all
// ordered pairs, S seeds) without training anything, then times, in this process, planning,
// the identity check of every result.json, the jobs that verify each run's checksums and read
// its curve back (on the thread pool), and the study-level files (analysis, report).
//
//   resume_bench [--activities A] [--seeds S]... [--threads T] [--no-report] [--keep DIR]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lithe/activity/catalog.h"
#include "lithe/host/files.h"
#include "lithe/host/yaml_params.h"
#include "lithe/sdk/cpu_clock.h"
#include "run_files.h"
#include "run_plan.h"
#include "run_studies.h"

using namespace lithe;
namespace fs = std::filesystem;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string spec_yaml(size_t activities, int seeds, int threads) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(activity::default_activities_folder()))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  names.resize(std::min(names.size(), activities));
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return "lithe: 1\nname: resume_bench\nstudy: transfer\nactivities: [" + list +
         "]\nsimulator: {name: symbolic}\nencoder: {name: hashing, dim: 32}\n"
         "learner: {name: ppo, n_steps: 64, batch_size: 32, net_arch_pi: [16], net_arch_vf: [16]}\n"
         // No references: the benchmark resumes fabricated learner runs only.
         "train: {episodes: 8, runs: 2, references: false}\n"
         "transfer: {episodes: 8, windows: [4, 8], seeds: " +
         std::to_string(seeds) +
         "}\nanalysis: {resamples: 100, head_episodes: 2}\nthreads: " + std::to_string(threads) +
         "\nmax_runs: 10000000\n";
}

// What a finished run leaves: 8 episodes, a policy for a scratch run, result.json last.
void fabricate(const study::detail::RunPlan& p, const std::string& policy_sum) {
  fs::create_directories(p.dir);
  std::string csv = std::string(study::detail::kEpisodesHeader) + "\n";
  for (int e = 0; e < 8; ++e)
    csv += std::to_string(e) + "," + std::to_string(64 * (e + 1)) + "," +
           std::to_string(-10 + e + static_cast<int>(p.index % 3)) + ",64,0,1,3,1,4\n";
  std::ofstream(p.dir / "episodes.csv") << csv;
  const bool keep = p.study == study::Phase::scratch;
  if (keep) std::ofstream(p.dir / "policy") << "fabricated policy\n";
  nlohmann::json r{
      {"inputs_digest", p.id.inputs_digest},
      {"job", p.id.job},
      {"activity", p.id.activity},
      {"run", p.index},
      {"seed", p.id.seed},
      {"episodes_checksum", host::checksum_text(csv)},
      {"policy_checksum", policy_sum},
      {"policy_kept", keep},
      {"stats", study::detail::stats_json(study::detail::stats_of(p.dir / "episodes.csv"))},
      {"encoder_cache", nullptr}};
  if (!p.source.empty()) r["source_policy_checksum"] = policy_sum;
  std::ofstream(p.dir / "result.json") << r.dump(2) << "\n";
}

struct Args {
  size_t activities = 32;
  std::vector<int> seeds;
  int threads = 0;
  bool report = true;
  std::string keep;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto next = [&] {
      if (i + 1 >= argc) throw std::runtime_error(s + " needs a value");
      return std::string(argv[++i]);
    };
    if (s == "--activities")
      a.activities = std::stoul(next());
    else if (s == "--seeds")
      a.seeds.push_back(std::stoi(next()));
    else if (s == "--threads")
      a.threads = std::stoi(next());
    else if (s == "--no-report")
      a.report = false;
    else if (s == "--keep")
      a.keep = next();
    else
      throw std::runtime_error("unknown argument " + s);
  }
  if (a.seeds.empty()) a.seeds = {1, 3, 9};
  return a;
}

void bench(const host::Registry& reg, const Args& a, int seeds) {
  const study::Spec spec = study::load_spec(
      host::load_yaml_string(spec_yaml(a.activities, seeds, a.threads), "resume_bench.yaml"), reg);
  const fs::path out =
      a.keep.empty() ? fs::temp_directory_path() / "lithe_resume_bench" : fs::path(a.keep);
  fs::remove_all(out);
  fs::create_directories(out);
  study::detail::StudyState st;
  st.spec = &spec;
  st.out = out;
  // Wall and process CPU seconds of each phase (the machine is shared: CPU says what it cost).
  struct Timer {
    std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
    double cpu = process_cpu_seconds();
    std::string since() const {
      char b[64];
      std::snprintf(b, sizeof b, "%.2f s (CPU %.2f s)", seconds_since(wall),
                    process_cpu_seconds() - cpu);
      return b;
    }
  };
  Timer t;
  const std::string resolved = study::detail::resolved_spec_text(spec, reg);
  const study::detail::StudyPlan plan = study::detail::plan_study(spec, reg, out, resolved);
  const std::string plan_s = t.since();
  const std::string policy_sum = host::checksum_text("fabricated policy\n");
  for (const auto* runs : {&plan.scratch, &plan.transfer})
    for (const auto& p : *runs) fabricate(p, policy_sum);
  host::write_file_atomic(out / "spec.yaml", resolved);
  const size_t n = plan.scratch.size() + plan.transfer.size();

  // The floor: reading each run's result.json and episodes.csv once, nothing else.
  t = Timer();
  size_t bytes = 0;
  for (const auto* runs : {&plan.scratch, &plan.transfer})
    for (const auto& p : *runs)
      bytes += host::read_text(p.dir / "result.json").size() +
               host::read_text(p.dir / "episodes.csv").size();
  const std::string floor_s = t.since();

  t = Timer();
  study::detail::prepare_study(st, reg, true);  // resolve, plan, identity of every result.json
  const std::string prepare_s = t.since();
  t = Timer();
  study::RunOptions opt;
  opt.out = out;
  study::detail::run_studies({&st}, reg, opt, spec.name);  // verify checksums, read curves
  const std::string jobs_s = t.since();
  std::string finish_s = "skipped";
  if (a.report) {
    t = Timer();
    study::detail::finish_study(st, reg, opt);
    finish_s = t.since();
  }
  std::printf(
      "%zu runs (%zu activities, %d seeds): plan %s; floor (read every result.json and "
      "episodes.csv once, %zu bytes) %s; prepare (plan + identity check) %s; jobs (verify "
      "checksums + read curves) %s; study files (analysis, report) %s; resumed %zu, done %zu\n",
      n, a.activities, seeds, plan_s.c_str(), bytes, floor_s.c_str(), prepare_s.c_str(),
      jobs_s.c_str(), finish_s.c_str(), st.outcome.runs_resumed, st.outcome.runs_done);
  std::fflush(stdout);
  if (a.keep.empty()) fs::remove_all(out);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args a = parse(argc, argv);
    host::Registry reg;
    reg.scan(host::plugin_search_path());
    for (int s : a.seeds) bench(reg, a, s);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "resume_bench: " << e.what() << "\n";
    return 1;
  }
}
