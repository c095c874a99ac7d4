#include "lithe/study/run.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <sstream>

#include "csv_number.h"
#include "lithe/host/files.h"
#include "lithe/host/spec_error.h"
#include "lithe/sdk/encoder_cache.h"
#include "lithe/study/executor.h"
#include "lithe/study/metrics_csv.h"
#include "lithe/study/report.h"
#include "lithe/study/similarity.h"

namespace lithe::study {

namespace fs = std::filesystem;

namespace {

// Makes simulators of one activity for a learner.
class RegistryEnvSource : public EnvSource {
 public:
  RegistryEnvSource(const host::Registry& reg, const PluginChoice& sim, const ActivityData& act)
      : reg_(reg), sim_(sim), activity_(act) {}
  std::unique_ptr<Simulator> make() override {
    return reg_.make_simulator(sim_.name, sim_.params, activity_);
  }

 private:
  const host::Registry& reg_;
  const PluginChoice& sim_;
  const ActivityData& activity_;
};

constexpr const char* kEpisodesHeader =
    "episode,total_steps,reward,length,success,truncated,invalid_actions,subgoals_satisfied,"
    "subgoals_total";

// Progress lines from runs that may execute at once on several threads: one line at a time.
void say(std::ostream* os, const std::string& line) {
  if (!os) return;
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  *os << line << std::flush;
}

// Writes each episode as it finishes and prints progress now and then. Memory is constant:
// the episodes live in the file, the progress line needs only the last few rewards.
class Recorder : public TrainCallbacks {
 public:
  Recorder(const fs::path& csv, std::string label, uint64_t budget_episodes, bool progress,
           const CachedEncoder* cache)
      : out_(csv),
        metrics_(csv.parent_path() / "progress.csv"),
        label_(std::move(label)),
        budget_(budget_episodes),
        progress_(progress),
        cache_(cache),
        last_print_(std::chrono::steady_clock::now()) {
    out_.append(std::string(kEpisodesHeader) + "\n");
  }

  bool on_episode(const EpisodeSummary& e) override {
    // Written through at once: a killed study keeps every finished episode.
    out_.append(std::to_string(e.episode) + "," + std::to_string(e.total_steps) + "," +
                detail::csv_number(e.reward) + "," + std::to_string(e.length) + "," +
                (e.success ? "1" : "0") + "," + (e.truncated ? "1" : "0") + "," +
                std::to_string(e.invalid_actions) + "," + std::to_string(e.subgoals_satisfied) +
                "," + std::to_string(e.subgoals_total) + "\n");
    recent_[episodes_ % kWindow] = e.reward;
    ++episodes_;
    total_steps_ = e.total_steps;
    auto now = std::chrono::steady_clock::now();
    if (progress_ && now - last_print_ > std::chrono::seconds(2)) {
      last_print_ = now;
      print(false);
    }
    // Ctrl-C: the learner stops at this episode's end; the run is then incomplete.
    if (stop_requested()) stopped_ = true;
    return !stopped_;
  }

  bool stopped() const { return stopped_; }
  uint64_t episodes() const { return episodes_; }

  // Syncs and closes the files; throws WriteError when they could not be written completely.
  void close() {
    out_.close();
    metrics_.close();
  }

  // Every update's metrics (SB3's keys) to progress.csv beside episodes.csv, with the encoder
  // cache's counters (issue 11: its hit rate in the metrics).
  void on_update(const std::vector<Metric>& metrics) override {
    if (!cache_) return metrics_.add(metrics);
    std::vector<Metric> row = metrics;
    const CachedEncoder::Stats c = cache_->stats();
    row.push_back({"encoder/cache_hits", static_cast<double>(c.hits)});
    row.push_back({"encoder/cache_misses", static_cast<double>(c.misses)});
    row.push_back({"encoder/cache_hit_rate", c.hit_rate()});
    metrics_.add(row);
  }

  void print(bool final) const {
    if (!progress_ || episodes_ == 0) return;
    const size_t window = static_cast<size_t>(std::min<uint64_t>(episodes_, kWindow));
    double recent = 0;
    for (size_t i = 0; i < window; ++i) recent += recent_[i];
    std::ostringstream os;
    os << "  " << label_ << ": episode " << episodes_;
    if (budget_) os << "/" << budget_;
    os << ", " << total_steps_ << " steps, mean reward (last " << window << ") " << std::fixed
       << std::setprecision(1) << recent / static_cast<double>(window) << std::defaultfloat
       << (final ? " done" : "");
    progress_note(os.str());
  }

 private:
  static constexpr size_t kWindow = 20;
  host::AppendFile out_;
  MetricsCsv metrics_;
  std::string label_;
  uint64_t budget_;
  bool progress_;
  const CachedEncoder* cache_;
  bool stopped_ = false;
  std::chrono::steady_clock::time_point last_print_;
  std::array<double, kWindow> recent_{};
  uint64_t episodes_ = 0, total_steps_ = 0;
};

struct RunStats {
  uint64_t episodes = 0, steps = 0;
  double mean_reward = 0, final_reward = 0, success_rate = 0, invalid_rate = 0, mean_length = 0;
};

// One row of episodes.csv: the fields the statistics need.
struct EpisodeRow {
  uint64_t total_steps = 0;
  double reward = 0, length = 0, invalid = 0;
  bool success = false;
};

EpisodeRow parse_row(const fs::path& csv, const std::string& line, uint64_t number) {
  std::vector<std::string> f;
  std::istringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
  try {
    if (f.size() != 9) throw std::invalid_argument("columns");
    return EpisodeRow{std::stoull(f[1]), std::stod(f[2]), std::stod(f[3]), std::stod(f[6]),
                      f[4] == "1"};
  } catch (const std::exception&) {
    throw Error(csv.string() + ":" + std::to_string(number) + ": not an episode row: '" +
                line.substr(0, 80) + "'");
  }
}

// The run's figures, from the episode file as it is on disk: two streaming passes (the second
// for the last 10%), so memory does not grow with the number of episodes.
RunStats stats_of(const fs::path& csv) {
  RunStats s;
  double invalid = 0, length = 0;
  std::string line;
  {
    std::ifstream in(csv);
    if (!in || !std::getline(in, line)) throw Error("cannot read " + csv.string());
    for (uint64_t n = 2; std::getline(in, line); ++n) {
      const EpisodeRow r = parse_row(csv, line, n);
      ++s.episodes;
      s.steps = r.total_steps;
      s.mean_reward += r.reward;
      s.success_rate += r.success ? 1 : 0;
      invalid += r.invalid;
      length += r.length;
    }
  }
  if (s.episodes == 0) return s;
  const double n = static_cast<double>(s.episodes);
  s.mean_reward /= n;
  s.success_rate /= n;
  s.mean_length = length / n;
  s.invalid_rate = length > 0 ? invalid / length : 0;
  // "At the end of training": the last 10% of episodes (at least one).
  const uint64_t tail = std::max<uint64_t>(1, s.episodes / 10);
  std::ifstream in(csv);
  std::getline(in, line);
  for (uint64_t i = 0; std::getline(in, line); ++i)
    if (i >= s.episodes - tail) s.final_reward += parse_row(csv, line, i + 2).reward;
  s.final_reward /= static_cast<double>(tail);
  return s;
}

nlohmann::json stats_json(const RunStats& s) {
  return {{"episodes", s.episodes},         {"steps", s.steps},
          {"mean_reward", s.mean_reward},   {"final_reward", s.final_reward},
          {"success_rate", s.success_rate}, {"invalid_action_rate", s.invalid_rate},
          {"mean_length", s.mean_length}};
}

RunStats stats_from_json(const nlohmann::json& j) {
  RunStats s;
  s.episodes = j.at("episodes");
  s.steps = j.at("steps");
  s.mean_reward = j.at("mean_reward");
  s.final_reward = j.at("final_reward");
  s.success_rate = j.at("success_rate");
  s.invalid_rate = j.at("invalid_action_rate");
  s.mean_length = j.at("mean_length");
  return s;
}

std::string emit(const YAML::Node& n) {
  YAML::Emitter e;
  e << n;
  return std::string(e.c_str()) + "\n";
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The first line where two texts differ, for a readable "different spec" message.
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  int line = 1;
  while (true) {
    bool ga = static_cast<bool>(std::getline(sa, la)), gb = static_cast<bool>(std::getline(sb, lb));
    if (!ga && !gb) return "";
    if (!ga || !gb || la != lb)
      return "line " + std::to_string(line) + ": was '" + (ga ? la : "") + "', now '" +
             (gb ? lb : "") + "'";
    ++line;
  }
}

Params learner_params(const Spec& spec, const host::Registry& reg, uint64_t run) {
  Params p = spec.learner.params;
  const auto& lib = reg.get(Kind::Learner, spec.learner.name);
  for (const auto& s : lib.params()) {
    if (s.name != "seed" || s.type != ParamType::Int) continue;
    // Run k uses seed + k: of the learner block if given there, else of the spec.
    const int64_t base = p.has("seed") ? p.get_int("seed") : static_cast<int64_t>(spec.seed);
    p.set("seed", base + static_cast<int64_t>(run));  // load_spec checked that it fits
  }
  return p;
}

// Mean and sample standard deviation over runs of each run's figures.
ActivitySummary summarize(const std::string& activity, const std::vector<RunStats>& done) {
  auto mean_sd = [&](double RunStats::*field) {
    double m = 0, v = 0;
    for (const auto& s : done) m += s.*field;
    m /= static_cast<double>(std::max<size_t>(1, done.size()));
    for (const auto& s : done) v += (s.*field - m) * (s.*field - m);
    const double sd = done.size() > 1 ? std::sqrt(v / static_cast<double>(done.size() - 1)) : 0.0;
    return std::make_pair(m, sd);
  };
  ActivitySummary a;
  a.activity = activity;
  a.runs = done.size();
  std::tie(a.mean_reward, a.mean_reward_sd) = mean_sd(&RunStats::mean_reward);
  std::tie(a.final_reward, a.final_reward_sd) = mean_sd(&RunStats::final_reward);
  a.success_rate = mean_sd(&RunStats::success_rate).first;
  a.invalid_action_rate = mean_sd(&RunStats::invalid_rate).first;
  return a;
}

void write_summary(const fs::path& out, const std::vector<ActivitySummary>& rows) {
  std::string csv =
      "activity,runs,mean_reward,mean_reward_sd,final_reward,final_reward_sd,success_rate,"
      "invalid_action_rate\n";
  nlohmann::json json = nlohmann::json::array();
  for (const auto& r : rows) {
    csv += r.activity + "," + std::to_string(r.runs) + "," + detail::csv_number(r.mean_reward) +
           "," + detail::csv_number(r.mean_reward_sd) + "," + detail::csv_number(r.final_reward) +
           "," + detail::csv_number(r.final_reward_sd) + "," + detail::csv_number(r.success_rate) +
           "," + detail::csv_number(r.invalid_action_rate) + "\n";
    json.push_back({{"activity", r.activity},
                    {"runs", r.runs},
                    {"mean_reward", r.mean_reward},
                    {"mean_reward_sd", r.mean_reward_sd},
                    {"final_reward", r.final_reward},
                    {"final_reward_sd", r.final_reward_sd},
                    {"success_rate", r.success_rate},
                    {"invalid_action_rate", r.invalid_action_rate}});
  }
  host::write_file_atomic(out / "summary.csv", csv);
  host::write_file_atomic(out / "summary.json", json.dump(2) + "\n");
}

// What a complete run says it is; resume checks a result.json against it.
struct RunIdentity {
  host::TextChecksum spec_digest;  // of the resolved spec
  std::string job, activity;
  uint64_t run = 0;
  int64_t seed = 0;
  std::string source_checksum;  // transfer runs: the source policy they started from
};

// A result.json found on resume: the run's figures when it verifies, else why it is redone.
// A result.json that is not this run's (another spec, job, activity, run or seed) or is not
// JSON is an error: something else wrote into the folder, and guessing would mix results
// silently.
struct Verified {
  std::optional<RunStats> stats;
  nlohmann::json result;
  std::string redo_reason;
};

// `check_source`: also require the source policy recorded to be want.source_checksum (known
// only once the scratch runs are done); a different one means the run is redone.
Verified verify_run(const fs::path& dir, const RunIdentity& want, bool check_source) {
  const fs::path file = dir / "result.json";
  auto refuse = [&](const std::string& why) -> Verified {
    throw host::SpecError(host::SourceLocation{file.string(), 0, 0}, "",
                          why + "; delete the run folder " + dir.string() +
                              " to redo the run, or choose another --out");
  };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_text(file));
  } catch (const nlohmann::json::exception& e) {
    return refuse(std::string("not valid JSON (") + e.what() + ")");
  }
  try {
    if (!j.contains("spec_digest"))
      return refuse(
          "records no spec digest (written by an older lithe?), so it cannot be verified");
    if (j.at("activity") != want.activity)
      return refuse("belongs to activity '" + j.at("activity").get<std::string>() + "', not '" +
                    want.activity + "'");
    if (j.at("job") != want.job)
      return refuse("belongs to run '" + j.at("job").get<std::string>() + "', not '" + want.job +
                    "'");
    if (j.at("run") != want.run || j.at("seed") != want.seed)
      return refuse("belongs to run " + j.at("run").dump() + " with seed " + j.at("seed").dump() +
                    ", not run " + std::to_string(want.run) + " with seed " +
                    std::to_string(want.seed));
    if (!want.spec_digest.matches(j.at("spec_digest").get<std::string>()))
      return refuse("made with a different spec (digest " + j.at("spec_digest").get<std::string>() +
                    ", this spec " + want.spec_digest.str() + ")");
    for (const auto& [name, key] :
         {std::pair<std::string, std::string>{"episodes.csv", "episodes_checksum"},
          {"policy", "policy_checksum"}}) {
      const fs::path f = dir / name;
      if (!fs::exists(f)) return Verified{std::nullopt, {}, f.string() + " is missing"};
      const std::string sum = host::checksum(f, j.at(key).get<std::string>());
      if (sum != j.at(key))
        return Verified{std::nullopt,
                        {},
                        f.string() + " does not match the checksum its result.json records (" +
                            sum + ", recorded " + j.at(key).get<std::string>() +
                            "): truncated or replaced"};
    }
    if (check_source && j.value("source_policy_checksum", "") != want.source_checksum)
      return Verified{std::nullopt,
                      {},
                      file.string() + " was trained from another source policy (" +
                          j.value("source_policy_checksum", "none") + ", now " +
                          want.source_checksum + ")"};
    return Verified{stats_from_json(j.at("stats")), j, ""};
  } catch (const nlohmann::json::exception& e) {
    return refuse(std::string("lacks a field or has a wrong type (") + e.what() + ")");
  }
}

// The seed run k gets (docs/specs.md): the learner's `seed` + k, else the spec's seed + k.
int64_t run_seed(const Spec& spec, const Params& learner, uint64_t run) {
  return learner.has("seed") ? learner.get_int("seed")
                             : static_cast<int64_t>(spec.seed) + static_cast<int64_t>(run);
}

// One run of the study: a scratch run, a scratch baseline of a transfer target, or a transfer
// learner. Everything it needs is fixed before any run starts (but the source policy, fixed
// after the scratch runs), so jobs share nothing mutable.
struct RunPlan {
  std::string study, source, target, variant;  // as in curves.csv
  uint64_t index = 0;                          // run k, or seed index k
  fs::path dir;
  RunIdentity id;
  const ActivityChoice* activity = nullptr;  // the activity trained on
  Params learner;
  Budget budget;
  const Params* init_options = nullptr;  // transfer: the variant's init_from options
  std::string source_policy;             // transfer: the source policy's file
  std::string no_source;                 // transfer: why there is no source policy
  std::string label;                     // for progress lines
};

nlohmann::json cache_json(const CachedEncoder::Stats& c) {
  return {{"hits", c.hits}, {"misses", c.misses}, {"hit_rate", c.hit_rate()}};
}

// The job of a run: reuse a verified complete one, else train, and write result.json last.
// Throws on failure, after recording why in error.txt.
std::string do_run(const RunPlan& p, const Spec& spec, const host::Registry& reg,
                   const activity::Taxonomy* taxonomy, const RunOptions& opt) {
  const fs::path& dir = p.dir;
  const bool transfer = p.init_options != nullptr;
  if (fs::exists(dir / "result.json")) {
    Verified v = verify_run(dir, p.id, transfer);
    if (v.stats) {
      return nlohmann::json{{"reused", true},
                            {"stats", v.result.at("stats")},
                            {"encoder_cache", v.result.value("encoder_cache", nlohmann::json())}}
          .dump();
    }
    say(opt.warnings, "warning: " + v.redo_reason + "; run redone\n");
  }
  fs::create_directories(dir);
  // Not complete while it is redone.
  fs::remove(dir / "result.json");
  fs::remove(dir / "error.txt");
  try {
    if (transfer && p.source_policy.empty()) throw Error(p.no_source);
    const ActivityData activity = load_activity(reg, *p.activity, taxonomy);
    auto encoder = reg.make_encoder(spec.encoder.name, spec.encoder.params);
    const auto* cache = dynamic_cast<const CachedEncoder*>(encoder.get());
    RegistryEnvSource envs(reg, spec.simulator, activity);
    auto learner = reg.make_learner(spec.learner.name, p.learner);
    if (transfer) learner->init_from(p.source_policy, *p.init_options);
    Recorder recorder(dir / "episodes.csv", p.label, p.budget.max_episodes, opt.progress != nullptr,
                      cache);
    const auto start = std::chrono::steady_clock::now();
    learner->train(envs, *encoder, p.budget, recorder);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    recorder.close();
    // Stopped by a signal: what is on disk is partial, so it never gets a result.json.
    if (recorder.stopped())
      throw Error(std::string(kInterrupted) + ": stopped after " +
                  std::to_string(recorder.episodes()) + " episodes");
    learner->save((dir / "policy").string());
    host::sync_tree(dir / "policy");
    recorder.print(true);
    RunStats st = stats_of(dir / "episodes.csv");
    nlohmann::json result{{"spec_digest", p.id.spec_digest.str()},
                          {"job", p.id.job},
                          {"study", p.study},
                          {"source", p.source},
                          {"target", p.target},
                          {"variant", p.variant},
                          {"activity", p.id.activity},
                          {"activity_version", activity.version},
                          {"run", p.index},
                          {"seed", p.id.seed},
                          {"episodes_checksum", host::checksum(dir / "episodes.csv")},
                          {"policy_checksum", host::checksum(dir / "policy")},
                          {"stats", stats_json(st)},
                          {"encoder_cache", cache ? cache_json(cache->stats()) : nlohmann::json()},
                          {"wall_seconds", seconds}};
    if (transfer) result["source_policy_checksum"] = p.id.source_checksum;
    host::write_file_atomic(dir / "result.json", result.dump(2) + "\n");
    return nlohmann::json{
        {"reused", false}, {"stats", result["stats"]}, {"encoder_cache", result["encoder_cache"]}}
        .dump();
  } catch (const std::exception& e) {
    if (stop_requested()) throw;  // interrupted, not failed: no error.txt
    std::string why = e.what();
    try {
      host::write_file_atomic(dir / "error.txt", why + "\n");
    } catch (const std::exception& also) {
      why += " (and " + std::string(also.what()) + ")";
    }
    progress_note("  " + p.label + ": FAILED: " + why);
    throw Error(why);
  }
}

// A complete run's learning curve, read back from its episodes.csv.
Curve read_curve(const RunPlan& p) {
  Curve c{p.study, p.source, p.target, p.variant, p.index, {}, {}};
  const fs::path csv = p.dir / "episodes.csv";
  std::ifstream in(csv);
  std::string line;
  if (!in || !std::getline(in, line)) throw Error("cannot read " + csv.string());
  for (uint64_t n = 2; std::getline(in, line); ++n) {
    const EpisodeRow r = parse_row(csv, line, n);
    c.reward.push_back(r.reward);
    c.steps.push_back(r.total_steps);
  }
  return c;
}

std::string job_id(const RunPlan& p) { return p.id.job; }

// What every results.json records about where its numbers came from.
nlohmann::json study_provenance(const Spec& spec, const host::Registry& reg,
                                const std::string& resolved, const std::vector<RunPlan>& scratch,
                                const std::vector<RunPlan>& transfer) {
  nlohmann::json p = build_provenance();
  p["name"] = spec.name;
  p["study"] = spec.study;
  p["spec"] = resolved;
  auto plugin = [&](Kind k, const PluginChoice& c) {
    nlohmann::json j{{"name", c.name}, {"version", reg.get(k, c.name).version()}};
    for (const PathChecksum& f : path_checksums(c, k, reg))  // the files its parameters name
      j["files"].push_back({{"param", f.param}, {"path", f.path}, {"checksum", f.checksum}});
    return j;
  };
  nlohmann::json plugins;
  if (!spec.simulator.name.empty()) plugins["simulator"] = plugin(Kind::Simulator, spec.simulator);
  if (!spec.encoder.name.empty()) plugins["encoder"] = plugin(Kind::Encoder, spec.encoder);
  if (!spec.learner.name.empty()) plugins["learner"] = plugin(Kind::Learner, spec.learner);
  plugins["activities"] = nlohmann::json::array();
  for (const auto& a : spec.activities) {
    nlohmann::json j = plugin(Kind::Activity, a.plugin);
    j["activity"] = a.label;
    plugins["activities"].push_back(j);
  }
  plugins["encoders"] = nlohmann::json::array();
  for (const auto& e : spec.encoders) {
    nlohmann::json j = plugin(Kind::Encoder, e.plugin);
    j["label"] = e.label;
    plugins["encoders"].push_back(j);
  }
  p["plugins"] = plugins;
  nlohmann::json seeds;
  seeds["spec"] = spec.seed;
  seeds["bootstrap"] = spec.analysis.seed;
  for (const auto& r : scratch) seeds["scratch"][r.target].push_back(r.id.seed);
  std::vector<int64_t> transfer_seeds;
  for (const auto& r : transfer)
    if (r.source.empty() && r.target == spec.transfer.targets.front())
      transfer_seeds.push_back(r.id.seed);
  if (spec.runs_transfer()) seeds["transfer"] = transfer_seeds;
  p["seeds"] = seeds;
  return p;
}

AnalysisOptions analysis_options(const Spec& spec) {
  AnalysisOptions o;
  if (spec.runs_transfer()) o.windows = spec.transfer.windows;
  o.reward_floor = spec.analysis.reward_floor;
  o.head_episodes = spec.analysis.head_episodes;
  o.bootstrap.resamples = spec.analysis.resamples;
  o.bootstrap.seed = spec.analysis.seed;
  return o;
}

}  // namespace

StudyOutcome run_study(const Spec& spec, const host::Registry& reg, const RunOptions& opt) {
  StudyOutcome outcome;
  // With MPI every rank builds the same jobs; rank 0 alone locks, checks and writes the
  // study-level files, the others only run jobs into their run folders.
  const bool writer = writes_results();
  const std::string resolved = emit(resolved_spec(spec, reg));
  const host::TextChecksum digest(resolved);
  const fs::path spec_file = opt.out / "spec.yaml";
  std::optional<host::FolderLock> lock;
  if (writer) {
    fs::create_directories(opt.out);
    // One process per results folder: two would compute the same runs into the same files.
    lock.emplace(opt.out);
    if (fs::exists(spec_file)) {
      const std::string before = read_text(spec_file);
      if (before != resolved)
        throw host::SpecError(host::SourceLocation{spec.file, 0, 0}, "",
                              "the output folder " + opt.out.string() +
                                  " holds results of a different spec (" +
                                  first_difference(before, resolved) +
                                  "); choose another --out or delete the folder");
    }
  }

  // Every run, planned before any starts. Seeds come from (spec seed, run index) alone.
  std::vector<RunPlan> scratch, transfer;
  if (spec.runs_scratch())
    for (const ActivityChoice* choice : spec.scratch_activities())
      for (uint64_t k = 0; k < spec.train.runs; ++k) {
        RunPlan p;
        p.study = "scratch";
        p.target = choice->label;
        p.variant = kScratchVariant;
        p.index = k;
        p.dir = opt.out / "runs" / choice->label / ("run_" + std::to_string(k));
        p.activity = choice;
        p.learner = learner_params(spec, reg, k);
        p.id = RunIdentity{digest,
                           "scratch/" + choice->label + "/run_" + std::to_string(k),
                           choice->label,
                           k,
                           run_seed(spec, p.learner, k),
                           ""};
        p.budget = Budget{spec.train.steps, spec.train.episodes};
        p.label = "scratch " + choice->label + " run " + std::to_string(k);
        scratch.push_back(std::move(p));
      }
  if (spec.runs_transfer()) {
    const TransferSpec& t = spec.transfer;
    auto seed_plan = [&](const std::string& target, uint64_t k) {
      RunPlan p;
      p.study = "transfer";
      p.target = target;
      p.index = k;
      p.activity = &spec.activity(target);
      p.learner = learner_params(spec, reg, k);
      p.budget = Budget{0, t.episodes};
      p.id = RunIdentity{digest, "", target, k, run_seed(spec, p.learner, k), ""};
      return p;
    };
    // Baselines first, targets in spec order: the analysis orders activities by first sight.
    for (const auto& target : t.targets) {
      bool has_pair = false;
      for (const auto& pr : t.pairs()) has_pair = has_pair || pr.second == target;
      if (!has_pair) continue;
      for (uint64_t k = 0; k < t.seeds; ++k) {
        RunPlan p = seed_plan(target, k);
        p.variant = kScratchVariant;
        p.dir = opt.out / "baseline" / target / ("seed_" + std::to_string(k));
        p.id.job = "baseline/" + target + "/seed_" + std::to_string(k);
        p.label = "baseline " + target + " seed " + std::to_string(k);
        transfer.push_back(std::move(p));
      }
    }
    for (const auto& v : t.variants)
      for (const auto& pr : t.pairs())
        for (uint64_t k = 0; k < t.seeds; ++k) {
          RunPlan p = seed_plan(pr.second, k);
          p.source = pr.first;
          p.variant = v.name;
          p.init_options = &v.options;
          p.dir =
              opt.out / "transfer" / v.name / pr.first / pr.second / ("seed_" + std::to_string(k));
          p.id.job = "transfer/" + v.name + "/" + pr.first + "/" + pr.second + "/seed_" +
                     std::to_string(k);
          p.label = "transfer " + pr.first + " -> " + pr.second + " (" + v.name + ") seed " +
                    std::to_string(k);
          transfer.push_back(std::move(p));
        }
  }

  // Every complete run found is verified before anything is written, so a refused folder is
  // left as it was (no spec.yaml claiming settings its results were not made with).
  for (const auto* plans : {&scratch, &transfer})
    for (const RunPlan& p : *plans)
      if (fs::exists(p.dir / "result.json")) verify_run(p.dir, p.id, false);
  if (writer && !fs::exists(spec_file)) host::write_file_atomic(spec_file, resolved);

  std::optional<activity::Taxonomy> taxonomy_store;
  if (!spec.taxonomy.empty()) taxonomy_store = activity::Taxonomy::load(spec.taxonomy);
  const activity::Taxonomy* taxonomy = taxonomy_store ? &*taxonomy_store : nullptr;
  outcome.runs_total = scratch.size() + transfer.size();

  auto jobs_of = [&](const std::vector<RunPlan>& plans) {
    std::vector<Job> jobs;
    for (const RunPlan& p : plans) {
      const RunPlan* plan = &p;
      jobs.push_back({job_id(p), [plan, &spec, &reg, taxonomy, &opt] {
                        return do_run(*plan, spec, reg, taxonomy, opt);
                      }});
    }
    return jobs;
  };
  StudyData data;
  nlohmann::json cache_totals = nlohmann::json::object();
  // Per activity, its finished scratch runs' statistics (the table lithe run prints), taken from
  // the job summaries rather than by reading every episodes.csv again.
  std::map<std::string, std::vector<RunStats>> scratch_stats;
  auto collect = [&](const std::vector<RunPlan>& plans, const std::vector<JobOutcome>& outs,
                     std::vector<Curve>& curves) {
    for (size_t i = 0; i < plans.size(); ++i) {
      const RunPlan& p = plans[i];
      const JobOutcome& o = outs.at(i);
      if (!o.ok && is_interrupted(o)) {
        outcome.interrupted = true;
        ++outcome.runs_interrupted;
        continue;
      }
      if (!o.ok) {
        data.failures.push_back({p.study, p.source, p.target, p.variant, p.index, o.error});
        outcome.failures.push_back(p.label + ": " + o.error);
        continue;
      }
      const auto j = nlohmann::json::parse(o.summary);
      ++(j.value("reused", false) ? outcome.runs_resumed : outcome.runs_done);
      if (p.study == "scratch") scratch_stats[p.target].push_back(stats_from_json(j.at("stats")));
      curves.push_back(read_curve(p));
      const auto& c = j.at("encoder_cache");
      if (c.is_object()) {
        auto& total = cache_totals["policy"];
        total["encoder"] = spec.encoder.name;
        total["runs"] = total.value("runs", 0) + 1;
        total["hits"] = total.value("hits", uint64_t{0}) + c.at("hits").get<uint64_t>();
        total["misses"] = total.value("misses", uint64_t{0}) + c.at("misses").get<uint64_t>();
      }
    }
  };

  std::vector<Curve> scratch_curves, transfer_curves;
  if (!scratch.empty()) {
    ExecOptions eo;
    eo.threads = spec.threads;
    eo.label = spec.name + " (scratch)";
    eo.progress = opt.progress;
    collect(scratch, execute_jobs(jobs_of(scratch), eo), scratch_curves);
  }

  // The source policy of each source activity: its scratch run with the highest final reward
  // (mean over the last 10% of its episodes; the lowest run index on ties).
  if (!transfer.empty()) {
    const double fraction = AnalysisOptions().final_fraction;
    std::map<std::string, std::pair<fs::path, std::string>> policy;  // source -> (file, checksum)
    for (const auto& source : spec.transfer.sources) {
      std::vector<double> finals;
      std::vector<const Curve*> runs;
      for (const Curve& c : scratch_curves)
        if (c.target == source && !c.reward.empty()) {
          finals.push_back(final_reward(c.reward, fraction));
          runs.push_back(&c);
        }
      if (finals.empty()) continue;
      const Curve* best = runs[best_run(finals)];
      const fs::path file =
          opt.out / "runs" / source / ("run_" + std::to_string(best->run)) / "policy";
      policy[source] = {file, host::checksum(file)};
    }
    for (RunPlan& p : transfer) {
      if (p.source.empty()) continue;
      auto it = policy.find(p.source);
      if (it == policy.end()) {
        p.no_source = "no source policy: no scratch run of " + p.source + " finished";
        continue;
      }
      p.source_policy = it->second.first.string();
      p.id.source_checksum = it->second.second;
    }
    ExecOptions eo;
    eo.threads = spec.threads;
    eo.label = spec.name + " (transfer)";
    eo.progress = opt.progress;
    collect(transfer, execute_jobs(jobs_of(transfer), eo), transfer_curves);
  }
  if (!writer) return outcome;

  // Baselines first (see above), then the scratch study, then the transfer learners.
  for (auto& c : transfer_curves)
    if (c.source.empty()) data.curves.push_back(std::move(c));
  for (auto& c : scratch_curves) data.curves.push_back(std::move(c));
  for (auto& c : transfer_curves)
    if (!c.source.empty()) data.curves.push_back(std::move(c));

  // Similarity of the activities' descriptions, per encoder: cheap, computed here each time.
  if (!spec.encoders.empty()) {
    std::vector<std::string> names, texts;
    for (const auto& a : spec.activities) {
      names.push_back(a.label);
      texts.push_back(load_activity(reg, a, taxonomy).description_text);
    }
    for (const auto& e : spec.encoders) {
      try {
        auto enc = reg.make_encoder(e.plugin.name, e.plugin.params);
        SimilarityMatrix m{e.label, names, cosine_similarity(*enc, texts)};
        if (const auto* cache = dynamic_cast<const CachedEncoder*>(enc.get())) {
          nlohmann::json j = cache_json(cache->stats());
          j["encoder"] = e.plugin.name;
          j["runs"] = 1;
          cache_totals["similarity"][e.label] = j;
        }
        data.similarity.push_back(std::move(m));
      } catch (const std::exception& ex) {
        data.failures.push_back({"similarity", "", "", e.label, 0, ex.what()});
        outcome.failures.push_back("similarity under " + e.label + ": " + ex.what());
      }
    }
  }
  if (cache_totals.contains("policy")) {
    auto& total = cache_totals["policy"];
    const double h = total.value("hits", 0.0), m = total.value("misses", 0.0);
    total["hit_rate"] = h + m > 0 ? h / (h + m) : 0.0;
  }

  try {
    if (spec.runs_scratch()) {
      for (const ActivityChoice* a : spec.scratch_activities())
        outcome.summary.push_back(summarize(a->label, scratch_stats[a->label]));
      write_summary(opt.out, outcome.summary);
    }
    write_inputs(opt.out, data);
    nlohmann::json metrics{{"encoder_cache", cache_totals}};
    ReportOutcome r = write_outputs(opt.out, data, analysis_options(spec),
                                    study_provenance(spec, reg, resolved, scratch, transfer),
                                    opt.progress, metrics);
    outcome.missing = r.analysis.missing;
    outcome.figures = r.figures.size();
    outcome.figures_note = r.figures_note;
  } catch (const std::exception& e) {
    outcome.failures.push_back(std::string("summary: ") + e.what());
  }
  return outcome;
}

}  // namespace lithe::study
