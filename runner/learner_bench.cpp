// lithe bench learner: trains the ppo learner (through its plugin, as studies do) on the proxy
// workload or a real activity with SB3's default hyperparameters, and prints one JSON object
// with the rates of the whole run, of the rollouts and of the updates, the updates' GFLOP/s,
// and a float GEMM peak measured in this process at the update's own shapes. `--curve FILE`
// writes every episode (reward, length, steps so far) for learning-curve comparisons with SB3.
#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "activity_source.h"
#include "cli.h"
#include "encoder_choice.h"
#include "lithe/runner/bench_loop.h"
#include "lithe/sdk/cpu_clock.h"
#include "simulator_choice.h"

namespace lithe::runner {

namespace {

struct LearnerBenchArgs {
  std::string workload = "proxy";
  std::string net = "64,64";
  uint64_t steps = 20480;
  uint64_t seed = 0;
  ActivitySource source;
  std::string activity;
  SimulatorChoice simulator{"symbolic", {}};
  EncoderChoice encoder;                    // its name only: --param is the simulator's
  std::vector<std::string> learner_params;  // --ppo NAME=VALUE (integers and words)
  std::string curve;                        // --curve FILE: one line per episode
};

// The anchor's observation: fixed random vectors (N(0, 1) / sqrt(768)) for the bias, each
// (object, phase) of the state and each (object, phase) goal, summed over the proxy
// simulator's tokens "s<o>_<p>" and "g<o>_<p>". A state text also gets the bias.
class ProxyTableEncoder : public Encoder {
 public:
  static constexpr size_t kDim = 768;
  static constexpr int kObjects = 20, kPhases = 4;
  explicit ProxyTableEncoder(uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<float> n(0.f, 1.f / std::sqrt(static_cast<float>(kDim)));
    table_.resize((1 + 2 * kObjects * kPhases) * kDim);
    for (float& x : table_) x = n(rng);
  }
  size_t dim() const override { return kDim; }
  void encode(const std::string_view* texts, size_t n, float* out) override {
    for (size_t i = 0; i < n; ++i) {
      float* row = out + i * kDim;
      std::fill(row, row + kDim, 0.f);
      std::string_view t = texts[i];
      if (!t.empty() && t[0] == 's') add(row, 0);
      size_t pos = 0;
      while (pos < t.size()) {
        const size_t end = std::min(t.find(' ', pos), t.size());
        const std::string_view tok = t.substr(pos, end - pos);
        const size_t us = tok.find('_');
        if (tok.size() > 1 && us != std::string_view::npos) {
          const int o = std::stoi(std::string(tok.substr(1, us - 1)));
          const int p = std::stoi(std::string(tok.substr(us + 1)));
          if (o >= 0 && o < kObjects && p >= 0 && p < kPhases)
            add(row, 1 + (tok[0] == 'g' ? kObjects * kPhases : 0) + o * kPhases + p);
        }
        pos = end + 1;
      }
    }
  }

 private:
  void add(float* row, size_t k) const {
    const float* v = table_.data() + k * kDim;
    for (size_t j = 0; j < kDim; ++j) row[j] += v[j];
  }
  std::vector<float> table_;
};

class BenchEnvs : public EnvSource {
 public:
  BenchEnvs(std::function<std::unique_ptr<Simulator>()> make) : make_(std::move(make)) {}
  std::unique_ptr<Simulator> make() override { return make_(); }

 private:
  std::function<std::unique_ptr<Simulator>()> make_;
};

struct Record : TrainCallbacks {
  std::vector<Metric> last;
  std::ofstream* curve = nullptr;
  bool on_episode(const EpisodeSummary& e) override {
    if (curve) *curve << e.reward << ',' << e.length << ',' << e.total_steps << '\n';
    return true;
  }
  void on_update(const std::vector<Metric>& m) override { last = m; }
  double get(const std::string& key) const {
    for (const auto& x : last)
      if (x.key == key) return x.value;
    return std::nan("");
  }
};

// GFLOP/s of float products at the update's shapes (width x input times input x 64), best of
// a few repetitions, in this process, per CPU second (so the machine's load does not lower it).
double gemm_peak_gflops(int width, int input) {
  Eigen::setNbThreads(1);
  const Eigen::MatrixXf w = Eigen::MatrixXf::Random(width, input);
  const Eigen::MatrixXf x = Eigen::MatrixXf::Random(input, 64);
  Eigen::MatrixXf z(width, 64);
  double best = 0;
  for (int rep = 0; rep < 5; ++rep) {
    const int n = 200;
    const double t0 = process_cpu_seconds();
    for (int i = 0; i < n; ++i) z.noalias() = w * x;
    const double s = process_cpu_seconds() - t0;
    best = std::max(best, 2.0 * width * input * 64 * n / s * 1e-9);
  }
  if (!std::isfinite(z.sum())) throw std::runtime_error("gemm produced a non-finite value");
  return best;
}

std::vector<int64_t> parse_net(const std::string& net) {
  std::vector<int64_t> widths;
  std::stringstream ss(net);
  std::string part;
  while (std::getline(ss, part, ',')) {
    size_t used = 0;
    int64_t w = 0;
    try {
      w = std::stoll(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != part.size() || w <= 0)
      throw std::runtime_error("--net " + net + ": expected positive widths like 64,64");
    widths.push_back(w);
  }
  if (widths.empty()) throw std::runtime_error("--net is empty: expected widths like 64,64");
  return widths;
}

int bench_learner(Context& ctx, const LearnerBenchArgs& args) {
  const auto& reg = ctx.registry();
  Params lp;
  lp.set("net_arch", parse_net(args.net));
  lp.set("seed", static_cast<int64_t>(args.seed));
  std::unique_ptr<Encoder> encoder;
  std::unique_ptr<ActivityData> activity;
  std::function<std::unique_ptr<Simulator>()> make;
  if (args.workload == "proxy") {
    // the anchor's 768-d observation is the sum of the state and goal vectors, and its SB3
    // policy has one Discrete(7 x 20) head (--ppo action_head=factored for lithe's two heads)
    lp.set("observation", std::string("sum"));
    lp.set("action_head", std::string("joint"));
    encoder = std::make_unique<ProxyTableEncoder>(0);  // fixed tables, as the anchor's table_seed
    activity = std::make_unique<ActivityData>();
    make = [&reg, &activity] { return reg.make_simulator("proxy", {}, *activity); };
  } else if (args.workload == "activity") {
    if (args.activity.empty())
      throw std::runtime_error("--workload activity needs --activity NAME");
    activity = std::make_unique<ActivityData>(args.source.load(ctx, args.activity));
    check_categories(ctx, args.simulator, *activity);
    encoder = make_encoder(ctx, args.encoder);
    make = [&ctx, &args, &activity] { return make_simulator(ctx, args.simulator, *activity); };
  } else {
    throw std::runtime_error("--workload " + args.workload + ": expected proxy or activity");
  }
  for (const auto& kv : args.learner_params) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) throw std::runtime_error("--ppo " + kv + ": expected NAME=VALUE");
    const std::string key = kv.substr(0, eq), value = kv.substr(eq + 1);
    char* end = nullptr;
    const double num = std::strtod(value.c_str(), &end);
    if (end && *end == 0 && !value.empty()) {
      if (value.find_first_of(".eE") == std::string::npos)
        lp.set(key, static_cast<int64_t>(num));
      else
        lp.set(key, num);
    } else if (value == "true" || value == "false") {
      lp.set(key, value == "true");
    } else {
      lp.set(key, value);
    }
  }
  auto learner = reg.make_learner("ppo", lp);
  BenchEnvs envs(make);
  Record rec;
  std::ofstream curve;
  if (!args.curve.empty()) {
    curve.open(args.curve, std::ios::trunc);
    if (!curve) throw std::runtime_error("--curve " + args.curve + ": cannot write the file");
    curve << "r,l,steps\n";
    rec.curve = &curve;
  }
  // CPU time of the process (the bench runs one thread), the fair clock on a shared machine.
  const double cpu0 = process_cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  learner->train(envs, *encoder, Budget{args.steps, 0}, rec);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = process_cpu_seconds() - cpu0;
  if (curve.is_open()) {
    curve.close();
    if (!curve) throw std::runtime_error("--curve " + args.curve + ": writing failed");
  }
  const double steps = rec.get("time/total_timesteps");
  const auto widths = parse_net(args.net);
  const int input = static_cast<int>(encoder->dim()) * (args.workload == "proxy" ? 1 : 2);
  nlohmann::json j{{"workload", args.workload},
                   {"net", args.net},
                   {"steps", steps},
                   {"seconds", wall},
                   {"steps_per_s", steps / wall},
                   {"cpu_seconds", cpu},
                   {"steps_per_cpu_s", steps / cpu},
                   {"rollout_steps_per_s", steps / rec.get("time/rollout_seconds")},
                   {"update_steps_per_s", steps / rec.get("time/update_seconds")},
                   {"update_gflops", rec.get("time/update_gflop") / rec.get("time/update_seconds")},
                   // per CPU second of the learner's thread: the fair rates on a shared machine
                   {"rollout_steps_per_cpu_s", steps / rec.get("time/rollout_cpu_seconds")},
                   {"update_steps_per_cpu_s", steps / rec.get("time/update_cpu_seconds")},
                   {"update_gflops_per_cpu_s",
                    rec.get("time/update_gflop") / rec.get("time/update_cpu_seconds")},
                   {"gemm_peak_gflops", gemm_peak_gflops(static_cast<int>(widths[0]), input)},
                   {"final_ep_rew_mean", rec.get("rollout/ep_rew_mean")}};
  if (activity && args.workload == "activity") {
    j["activity"] = activity->name;
    j["simulator"] = args.simulator.name;
    j["encoder"] = args.encoder.name;
  }
  std::cout << j.dump() << "\n";
  return kExitOk;
}

}  // namespace

void add_learner_bench(CLI::App* bench_cmd, Context& ctx, Action& run) {
  auto args = std::make_shared<LearnerBenchArgs>();
  auto* cmd = bench_cmd->add_subcommand(
      "learner",
      "train ppo with SB3's defaults on the proxy workload or an activity and print its speed "
      "as one JSON object");
  cmd->add_option("--workload", args->workload, "proxy or activity")
      ->check(CLI::IsMember({"proxy", "activity"}))
      ->capture_default_str();
  cmd->add_option("--net", args->net, "hidden widths of pi and vf, e.g. 256,256")
      ->capture_default_str();
  cmd->add_option("--steps", args->steps, "training budget in steps (whole rollouts, as SB3)")
      ->capture_default_str()
      ->check(whole_number(1));
  add_seed_option(cmd, args->seed, "learner seed (the proxy's tables stay fixed)");
  cmd->add_option("--activity", args->activity, "activity name (workload activity)");
  args->source.add_to(cmd);
  cmd->add_option("--encoder", args->encoder.name, "encoder plugin (workload activity)")
      ->capture_default_str();
  cmd->add_option("--ppo", args->learner_params, "a ppo parameter NAME=VALUE (repeatable)");
  cmd->add_option("--curve", args->curve,
                  "write every episode as CSV (r,l,steps) to this file, for learning curves");
  add_simulator_options(cmd, args->simulator, "simulator plugin (workload activity)");
  cmd->callback([&ctx, &run, args] { run = [&ctx, args] { return bench_learner(ctx, *args); }; });
}

}  // namespace lithe::runner
