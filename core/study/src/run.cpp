#include "lithe/study/run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "lithe/host/spec_error.h"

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

struct EpisodeRow {
  uint64_t episode = 0, total_steps = 0;
  double reward = 0;
  int32_t length = 0, invalid = 0, satisfied = 0, total = 0;
  bool success = false, truncated = false;
};

constexpr const char* kEpisodesHeader =
    "episode,total_steps,reward,length,success,truncated,invalid_actions,subgoals_satisfied,"
    "subgoals_total";

std::string format_reward(double r) {
  std::ostringstream os;
  os << std::setprecision(10) << r;
  return os.str();
}

// Writes each episode as it finishes and prints progress now and then.
class Recorder : public TrainCallbacks {
 public:
  Recorder(const fs::path& csv, std::string label, uint64_t budget_episodes, std::ostream* progress)
      : out_(csv, std::ios::trunc),
        progress_csv_(csv.parent_path() / "progress.csv"),
        label_(std::move(label)), budget_(budget_episodes),
        progress_(progress), last_print_(std::chrono::steady_clock::now()) {
    if (!out_) throw Error("cannot write " + csv.string());
    out_ << kEpisodesHeader << "\n";
  }

  bool on_episode(const EpisodeSummary& e) override {
    EpisodeRow r{e.episode, e.total_steps, e.reward, e.length, e.invalid_actions,
                 e.subgoals_satisfied, e.subgoals_total, e.success, e.truncated};
    rows.push_back(r);
    out_ << r.episode << "," << r.total_steps << "," << format_reward(r.reward) << "," << r.length
         << "," << (r.success ? 1 : 0) << "," << (r.truncated ? 1 : 0) << "," << r.invalid << ","
         << r.satisfied << "," << r.total << "\n";
    out_.flush();  // a killed study keeps every finished episode
    auto now = std::chrono::steady_clock::now();
    if (progress_ && now - last_print_ > std::chrono::seconds(2)) {
      last_print_ = now;
      print(false);
    }
    return true;
  }

  // Every update's metrics (SB3's keys) to progress.csv beside episodes.csv, rewritten whole so
  // a key that appears late still gets its column, as SB3's CSV logger does.
  void on_update(const std::vector<Metric>& metrics) override {
    std::map<std::string, double> row;
    for (const auto& m : metrics) {
      row[m.key] = m.value;
      if (std::find(keys_.begin(), keys_.end(), m.key) == keys_.end()) keys_.push_back(m.key);
    }
    updates_.push_back(std::move(row));
    std::ofstream out(progress_csv_, std::ios::trunc);
    for (size_t k = 0; k < keys_.size(); ++k) out << (k ? "," : "") << keys_[k];
    out << "\n";
    for (const auto& r : updates_) {
      for (size_t k = 0; k < keys_.size(); ++k) {
        auto it = r.find(keys_[k]);
        out << (k ? "," : "") << (it == r.end() ? "" : format_reward(it->second));
      }
      out << "\n";
    }
    if (!out) throw Error("cannot write " + progress_csv_.string());
  }

  void print(bool final) const {
    if (!progress_ || rows.empty()) return;
    const size_t window = std::min<size_t>(rows.size(), 20);
    double recent = 0;
    for (size_t i = rows.size() - window; i < rows.size(); ++i) recent += rows[i].reward;
    *progress_ << "  " << label_ << ": episode " << rows.size();
    if (budget_) *progress_ << "/" << budget_;
    *progress_ << ", " << rows.back().total_steps << " steps, mean reward (last " << window
               << ") " << std::fixed << std::setprecision(1) << recent / static_cast<double>(window)
               << std::defaultfloat << (final ? " done" : "") << "\n";
  }

  std::vector<EpisodeRow> rows;

 private:
  std::ofstream out_;
  fs::path progress_csv_;
  std::vector<std::string> keys_;
  std::vector<std::map<std::string, double>> updates_;
  std::string label_;
  uint64_t budget_;
  std::ostream* progress_;
  std::chrono::steady_clock::time_point last_print_;
};

struct RunStats {
  uint64_t episodes = 0, steps = 0;
  double mean_reward = 0, final_reward = 0, success_rate = 0, invalid_rate = 0, mean_length = 0;
};

RunStats stats_of(const std::vector<EpisodeRow>& rows) {
  RunStats s;
  s.episodes = rows.size();
  if (rows.empty()) return s;
  s.steps = rows.back().total_steps;
  double invalid = 0, length = 0;
  for (const auto& r : rows) {
    s.mean_reward += r.reward;
    s.success_rate += r.success ? 1 : 0;
    invalid += r.invalid;
    length += r.length;
  }
  const double n = static_cast<double>(rows.size());
  s.mean_reward /= n;
  s.success_rate /= n;
  s.mean_length = length / n;
  s.invalid_rate = length > 0 ? invalid / length : 0;
  // "At the end of training": the last 10% of episodes (at least one).
  const size_t tail = std::max<size_t>(1, rows.size() / 10);
  for (size_t i = rows.size() - tail; i < rows.size(); ++i) s.final_reward += rows[i].reward;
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

void write_text(const fs::path& p, const std::string& text) {
  const fs::path tmp = p.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    if (!out) throw Error("cannot write " + p.string());
  }
  fs::rename(tmp, p);  // complete or absent, never half-written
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
    p.set("seed", base + static_cast<int64_t>(run));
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
  write_text(out / "summary.csv", csv);
  write_text(out / "summary.json", json.dump(2) + "\n");
}

}  // namespace

StudyOutcome run_study(const Spec& spec, const host::Registry& reg, const RunOptions& opt) {
  StudyOutcome outcome;
  fs::create_directories(opt.out);
  const std::string resolved = emit(resolved_spec(spec, reg));
  const fs::path spec_file = opt.out / "spec.yaml";
  if (fs::exists(spec_file)) {
    const std::string before = read_text(spec_file);
    if (before != resolved)
      throw host::SpecError(host::SourceLocation{spec.file, 0, 0}, "",
                            "the output folder " + opt.out.string() +
                                " holds results of a different spec (" +
                                first_difference(before, resolved) +
                                "); choose another --out or delete the folder");
  } else {
    write_text(spec_file, resolved);
  }

  std::unique_ptr<Encoder> encoder;  // made only if some run needs it
  std::optional<activity::Taxonomy> taxonomy;
  if (!spec.taxonomy.empty()) taxonomy = activity::Taxonomy::load(spec.taxonomy);
  outcome.runs_total = spec.activities.size() * spec.train.runs;
  size_t index = 0;
  for (const auto& choice : spec.activities) {
    std::vector<RunStats> done;
    std::unique_ptr<ActivityData> activity;  // loaded only if some run needs it
    for (uint64_t k = 0; k < spec.train.runs; ++k) {
      ++index;
      const fs::path dir = opt.out / "runs" / choice.label / ("run_" + std::to_string(k));
      const fs::path result_file = dir / "result.json";
      const std::string label = "[" + std::to_string(index) + "/" +
                                std::to_string(outcome.runs_total) + "] " + choice.label +
                                " run " + std::to_string(k);
      if (fs::exists(result_file)) {
        done.push_back(stats_from_json(nlohmann::json::parse(read_text(result_file)).at("stats")));
        ++outcome.runs_resumed;
        if (opt.progress) *opt.progress << "  " << label << ": complete earlier, skipped\n";
        continue;
      }
      fs::create_directories(dir);
      fs::remove(dir / "error.txt");
      try {
        if (!activity) activity = std::make_unique<ActivityData>(load_activity(reg, choice, taxonomy ? &*taxonomy : nullptr));
        if (!encoder) encoder = reg.make_encoder(spec.encoder.name, spec.encoder.params);
        RegistryEnvSource envs(reg, spec.simulator, *activity);
        const Params lp = learner_params(spec, reg, k);
        auto learner = reg.make_learner(spec.learner.name, lp);
        Recorder recorder(dir / "episodes.csv", label, spec.train.episodes, opt.progress);
        const auto start = std::chrono::steady_clock::now();
        learner->train(envs, *encoder, Budget{spec.train.steps, spec.train.episodes}, recorder);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        learner->save((dir / "policy").string());
        recorder.print(true);
        RunStats st = stats_of(recorder.rows);
        nlohmann::json result{{"activity", choice.label},
                              {"activity_version", activity->version},
                              {"run", k},
                              {"learner_seed", lp.has("seed") ? lp.get_int("seed") : 0},
                              {"stats", stats_json(st)},
                              {"wall_seconds", seconds}};
        write_text(result_file, result.dump(2) + "\n");
        done.push_back(st);
        ++outcome.runs_done;
      } catch (const std::exception& e) {
        write_text(dir / "error.txt", std::string(e.what()) + "\n");
        outcome.failures.push_back(choice.label + " run " + std::to_string(k) + ": " + e.what());
        if (opt.progress) *opt.progress << "  " << label << ": FAILED: " << e.what() << "\n";
      }
    }
    outcome.summary.push_back(summarize(choice.label, done));
  }
  write_summary(opt.out, outcome.summary);
  return outcome;
}

}  // namespace lithe::study
