// lithe bench learner: trains a learner (ppo by default, any with --learner; through its plugin,
// as studies do) on the proxy workload or a real activity, and prints one JSON object with the
// rate of the whole run. For ppo (SB3's default hyperparameters) also the rates of the rollouts
// and of the updates, the updates' GFLOP/s, and a float GEMM peak measured in this process at
// the update's own shapes. `--curve FILE` writes every episode (reward, length, steps so far)
// for learning-curve comparisons with SB3.
#include <Eigen/Dense>
#include <algorithm>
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
#include "lithe/host/yaml_params.h"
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
  EncoderChoice encoder;  // --param is the simulator's: --encoder-param
  std::string learner = "ppo";
  std::vector<std::string> learner_params;  // --learner-param (or --ppo) NAME=VALUE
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
  uint64_t steps = 0;  // of the last finished episode: every learner reports it
  double reward_sum = 0;
  uint64_t episodes = 0;
  bool on_episode(const EpisodeSummary& e) override {
    if (curve) *curve << e.reward << ',' << e.length << ',' << e.total_steps << '\n';
    steps = e.total_steps;
    reward_sum += e.reward;
    ++episodes;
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

// The learner's parameters: the given ones (typed by its specification), and for ppo the bench's
// workload settings unless given.
Params learner_params(Context& ctx, const LearnerBenchArgs& args) {
  const auto& lib = ctx.registry().get(Kind::Learner, args.learner);
  Params lp = host::params_from_assignments(args.learner_params, lib.params(), lib.label());
  auto set_default = [&](const std::string& key, ParamValue value) {
    const auto& specs = lib.params();
    const bool declared =
        std::any_of(specs.begin(), specs.end(), [&](const ParamSpec& p) { return p.name == key; });
    if (declared && !lp.has(key)) lp.set(key, std::move(value));
  };
  set_default("seed", static_cast<int64_t>(args.seed));
  if (args.learner == "ppo") {
    set_default("net_arch", parse_net(args.net));
    if (args.workload == "proxy") {
      // the anchor's 768-d observation is the sum of the state and goal vectors, and its SB3
      // policy has one Discrete(7 x 20) head (--ppo action_head=factored for lithe's two heads)
      set_default("observation", std::string("sum"));
      set_default("action_head", std::string("joint"));
    }
  }
  return lp;
}

// ppo's own timings (update metrics), when the learner reports them.
void add_ppo_rates(nlohmann::json& j, const Record& rec, double steps, const LearnerBenchArgs& args,
                   size_t encoder_dim) {
  if (std::isnan(rec.get("time/update_seconds"))) return;
  const auto widths = parse_net(args.net);
  const int input = static_cast<int>(encoder_dim) * (args.workload == "proxy" ? 1 : 2);
  j["net"] = args.net;
  j["rollout_steps_per_s"] = steps / rec.get("time/rollout_seconds");
  j["update_steps_per_s"] = steps / rec.get("time/update_seconds");
  j["update_gflops"] = rec.get("time/update_gflop") / rec.get("time/update_seconds");
  // per CPU second of the learner's thread: the fair rates on a shared machine
  j["rollout_steps_per_cpu_s"] = steps / rec.get("time/rollout_cpu_seconds");
  j["update_steps_per_cpu_s"] = steps / rec.get("time/update_cpu_seconds");
  j["update_gflops_per_cpu_s"] = rec.get("time/update_gflop") / rec.get("time/update_cpu_seconds");
  j["gemm_peak_gflops"] = gemm_peak_gflops(static_cast<int>(widths[0]), input);
  j["final_ep_rew_mean"] = rec.get("rollout/ep_rew_mean");
}

int bench_learner(Context& ctx, const LearnerBenchArgs& args) {
  const auto& reg = ctx.registry();
  std::unique_ptr<Encoder> encoder;
  std::unique_ptr<ActivityData> activity;
  std::function<std::unique_ptr<Simulator>()> make;
  if (args.workload == "proxy") {
    if (!args.encoder.params.empty())
      throw InvalidArgument("--encoder-param: the proxy workload has its own fixed encoder");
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
  auto learner = reg.make_learner(args.learner, learner_params(ctx, args));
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
  // ppo reports the steps of whole rollouts; every learner those of its finished episodes
  const double reported = rec.get("time/total_timesteps");
  const double steps = std::isnan(reported) ? static_cast<double>(rec.steps) : reported;
  nlohmann::json j{{"workload", args.workload},
                   {"learner", args.learner},
                   {"steps", steps},
                   {"episodes", rec.episodes},
                   {"seconds", wall},
                   {"steps_per_s", steps / wall},
                   {"cpu_seconds", cpu},
                   {"steps_per_cpu_s", steps / cpu},
                   {"mean_episode_reward", rec.episodes ? rec.reward_sum / rec.episodes : 0.0}};
  add_ppo_rates(j, rec, steps, args, encoder->dim());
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
      "train a learner (ppo with SB3's defaults unless --learner) on the proxy workload or an "
      "activity and print its speed as one JSON object");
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
  cmd->add_option("--learner", args->learner, "learner plugin")->capture_default_str();
  cmd->add_option("--learner-param,--ppo", args->learner_params,
                  "a learner parameter NAME=VALUE (repeatable; lithe plugins lists them)")
      ->type_name("NAME=VALUE");
  cmd->add_option("--encoder-param", args->encoder.params,
                  "an encoder parameter NAME=VALUE (workload activity; repeatable)")
      ->type_name("NAME=VALUE");
  cmd->add_option("--curve", args->curve,
                  "write every episode as CSV (r,l,steps) to this file, for learning curves");
  add_simulator_options(cmd, args->simulator, "simulator plugin (workload activity)");
  cmd->callback([&ctx, &run, args] { run = [&ctx, args] { return bench_learner(ctx, *args); }; });
}

}  // namespace lithe::runner
