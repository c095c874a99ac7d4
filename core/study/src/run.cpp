#include "lithe/study/run.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <sstream>

#include "lithe/host/files.h"
#include "lithe/host/spec_error.h"
#include "lithe/study/executor.h"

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

std::string format_reward(double r) {
  std::ostringstream os;
  os << std::setprecision(10) << r;
  return os.str();
}

// Writes each episode as it finishes and prints progress now and then. Memory is constant:
// the episodes live in the file, the progress line needs only the last few rewards.
class Recorder : public TrainCallbacks {
 public:
  Recorder(const fs::path& csv, std::string label, uint64_t budget_episodes, bool progress)
      : out_(csv),
        progress_csv_(csv.parent_path() / "progress.csv"),
        label_(std::move(label)),
        budget_(budget_episodes),
        progress_(progress),
        last_print_(std::chrono::steady_clock::now()) {
    out_.append(std::string(kEpisodesHeader) + "\n");
  }

  bool on_episode(const EpisodeSummary& e) override {
    // Written through at once: a killed study keeps every finished episode.
    out_.append(std::to_string(e.episode) + "," + std::to_string(e.total_steps) + "," +
                format_reward(e.reward) + "," + std::to_string(e.length) + "," +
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

  // Syncs and closes the file; throws WriteError when it could not be written completely.
  void close() { out_.close(); }

  // Every update's metrics (SB3's keys) to progress.csv beside episodes.csv, rewritten whole
  // (atomically) so a key that appears late still gets its column, as SB3's CSV logger does.
  void on_update(const std::vector<Metric>& metrics) override {
    std::map<std::string, double> row;
    for (const auto& m : metrics) {
      row[m.key] = m.value;
      if (std::find(keys_.begin(), keys_.end(), m.key) == keys_.end()) keys_.push_back(m.key);
    }
    updates_.push_back(std::move(row));
    std::string text;
    for (size_t k = 0; k < keys_.size(); ++k) text += (k ? "," : "") + keys_[k];
    text += "\n";
    for (const auto& u : updates_) {
      for (size_t k = 0; k < keys_.size(); ++k) {
        auto it = u.find(keys_[k]);
        if (k) text += ",";
        if (it != u.end()) text += format_reward(it->second);
      }
      text += "\n";
    }
    host::write_file_atomic(progress_csv_, text);
  }

  void print(bool final) const {
    if (!progress_ || episodes_ == 0) return;
    const size_t window = static_cast<size_t>(std::min<uint64_t>(episodes_, kWindow));
    double recent = 0;
    for (size_t i = 0; i < window; ++i) recent += recent_[i];
    std::ostringstream os;  // one line, whole: runs print from several threads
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
  fs::path progress_csv_;
  std::vector<std::string> keys_;
  std::vector<std::map<std::string, double>> updates_;
  std::string label_;
  uint64_t budget_;
  bool progress_;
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
    csv += r.activity + "," + std::to_string(r.runs) + "," + format_reward(r.mean_reward) + "," +
           format_reward(r.mean_reward_sd) + "," + format_reward(r.final_reward) + "," +
           format_reward(r.final_reward_sd) + "," + format_reward(r.success_rate) + "," +
           format_reward(r.invalid_action_rate) + "\n";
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
  std::string spec_digest, activity;
  uint64_t run = 0;
  int64_t seed = 0;
};

// A result.json found on resume: the run's figures when it verifies, else why it is redone.
// A result.json that is not this run's (another spec, activity, run or seed) or is not JSON is
// an error: something else wrote into the folder, and guessing would mix results silently.
struct Verified {
  std::optional<RunStats> stats;
  std::string redo_reason;
};

Verified verify_run(const fs::path& dir, const RunIdentity& want) {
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
    if (j.at("run") != want.run || j.at("seed") != want.seed)
      return refuse("belongs to run " + j.at("run").dump() + " with seed " + j.at("seed").dump() +
                    ", not run " + std::to_string(want.run) + " with seed " +
                    std::to_string(want.seed));
    if (j.at("spec_digest") != want.spec_digest)
      return refuse("made with a different spec (digest " + j.at("spec_digest").get<std::string>() +
                    ", this spec " + want.spec_digest + ")");
    for (const auto& [name, key] :
         {std::pair<std::string, std::string>{"episodes.csv", "episodes_checksum"},
          {"policy", "policy_checksum"}}) {
      const fs::path f = dir / name;
      if (!fs::exists(f)) return Verified{std::nullopt, f.string() + " is missing"};
      const std::string sum = host::checksum(f);
      if (sum != j.at(key))
        return Verified{std::nullopt, f.string() +
                                          " does not match the checksum its result.json records (" +
                                          sum + ", recorded " + j.at(key).get<std::string>() +
                                          "): truncated or replaced"};
    }
    return Verified{stats_from_json(j.at("stats")), ""};
  } catch (const nlohmann::json::exception& e) {
    return refuse(std::string("lacks a field or has a wrong type (") + e.what() + ")");
  }
}

// The seed run k gets (docs/specs.md): the learner's `seed` + k, else the spec's seed + k.
int64_t run_seed(const Spec& spec, const Params& learner, uint64_t run) {
  return learner.has("seed") ? learner.get_int("seed")
                             : static_cast<int64_t>(spec.seed) + static_cast<int64_t>(run);
}

}  // namespace

StudyOutcome run_study(const Spec& spec, const host::Registry& reg, const RunOptions& opt) {
  StudyOutcome outcome;
  // With MPI every rank builds the same jobs; rank 0 alone locks, checks and writes the
  // study-level files, the others only run jobs into their run folders.
  const bool writer = writes_results();
  const std::string resolved = emit(resolved_spec(spec, reg));
  const std::string digest = host::checksum_text(resolved);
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

  // Every complete run found is verified before anything is written, so a refused folder is
  // left as it was (no spec.yaml claiming settings its results were not made with).
  struct Planned {
    const ActivityChoice* choice;
    uint64_t run;
    fs::path dir;
    RunIdentity id;
    Params learner;
    bool checked = false;  // `found` holds the verification (rank 0 did it up front)
    Verified found;
  };
  std::vector<Planned> plan;
  for (const auto& choice : spec.activities) {
    for (uint64_t k = 0; k < spec.train.runs; ++k) {
      Planned p{&choice,
                k,
                opt.out / "runs" / choice.label / ("run_" + std::to_string(k)),
                {},
                learner_params(spec, reg, k),
                false,
                {}};
      p.id = RunIdentity{digest, choice.label, k, run_seed(spec, p.learner, k)};
      if (writer) {
        p.checked = true;
        if (fs::exists(p.dir / "result.json")) {
          p.found = verify_run(p.dir, p.id);
          if (!p.found.stats && opt.warnings)
            *opt.warnings << "warning: " << p.found.redo_reason << "; run redone\n";
        }
      }
      plan.push_back(std::move(p));
    }
  }
  if (writer && !fs::exists(spec_file)) host::write_file_atomic(spec_file, resolved);

  std::optional<activity::Taxonomy> taxonomy;  // shared read-only by the jobs
  if (!spec.taxonomy.empty()) taxonomy = activity::Taxonomy::load(spec.taxonomy);
  outcome.runs_total = plan.size();

  // One job per run. A job owns everything it runs (activity, simulators, encoder, learner):
  // jobs share only the registry and the taxonomy, both read-only. Its seed comes from the
  // spec and the run number, never from the order jobs happen to run in.
  auto run_one = [&](const Planned& p) -> std::string {
    const ActivityChoice& choice = *p.choice;
    const fs::path& dir = p.dir;
    Verified found = p.found;
    if (!p.checked && fs::exists(dir / "result.json")) found = verify_run(dir, p.id);
    if (found.stats)
      return nlohmann::json{{"reused", true}, {"stats", stats_json(*found.stats)}}.dump();
    fs::create_directories(dir);
    // Not complete while it is redone.
    fs::remove(dir / "result.json");
    fs::remove(dir / "error.txt");
    try {
      const ActivityData activity = load_activity(reg, choice, taxonomy ? &*taxonomy : nullptr);
      auto encoder = reg.make_encoder(spec.encoder.name, spec.encoder.params);
      RegistryEnvSource envs(reg, spec.simulator, activity);
      auto learner = reg.make_learner(spec.learner.name, p.learner);
      Recorder recorder(dir / "episodes.csv", choice.label + " run " + std::to_string(p.run),
                        spec.train.episodes, opt.progress != nullptr);
      const auto start = std::chrono::steady_clock::now();
      learner->train(envs, *encoder, Budget{spec.train.steps, spec.train.episodes}, recorder);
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
      nlohmann::json result{{"spec_digest", p.id.spec_digest},
                            {"activity", choice.label},
                            {"activity_version", activity.version},
                            {"run", p.run},
                            {"seed", p.id.seed},
                            {"episodes_checksum", host::checksum(dir / "episodes.csv")},
                            {"policy_checksum", host::checksum(dir / "policy")},
                            {"stats", stats_json(st)},
                            {"wall_seconds", seconds}};
      host::write_file_atomic(dir / "result.json", result.dump(2) + "\n");
      return nlohmann::json{{"stats", stats_json(st)}}.dump();
    } catch (const std::exception& e) {
      if (stop_requested()) throw;  // interrupted, not failed: no error.txt
      std::string why = e.what();
      try {
        host::write_file_atomic(dir / "error.txt", why + "\n");
      } catch (const std::exception& also) {
        why += " (and " + std::string(also.what()) + ")";
      }
      throw Error(why);
    }
  };
  std::vector<Job> jobs;
  for (const auto& p : plan)
    jobs.push_back(Job{"scratch/" + p.choice->label + "/run_" + std::to_string(p.run),
                       [&run_one, &p] { return run_one(p); }});
  ExecOptions exec;
  exec.threads = spec.threads;
  exec.label = spec.name + " (" + spec.study + ")";
  exec.progress = opt.progress;
  const std::vector<JobOutcome> outcomes = execute_jobs(jobs, exec);
  if (!writer) return outcome;  // rank 0 gathers and writes

  std::vector<RunStats> done;
  for (size_t i = 0; i < plan.size(); ++i) {
    const Planned& p = plan[i];
    const JobOutcome& o = outcomes[i];
    if (o.ok) {
      const auto j = nlohmann::json::parse(o.summary);
      done.push_back(stats_from_json(j.at("stats")));
      ++(j.value("reused", false) ? outcome.runs_resumed : outcome.runs_done);
    } else if (is_interrupted(o)) {
      outcome.interrupted = true;
      ++outcome.runs_interrupted;
    } else {
      outcome.failures.push_back(p.choice->label + " run " + std::to_string(p.run) + ": " +
                                 o.error);
    }
    if (p.run + 1 == spec.train.runs) {  // the activity's last run: its summary row
      outcome.summary.push_back(summarize(p.choice->label, done));
      done.clear();
    }
  }
  // What is finished is written, interrupted or not.
  try {
    write_summary(opt.out, outcome.summary);
  } catch (const host::WriteError& e) {
    outcome.failures.push_back(std::string("summary: ") + e.what());
  }
  return outcome;
}

}  // namespace lithe::study
