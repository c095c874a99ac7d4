// lithe bench encoder: texts per second of an encoder on the state texts of the paper's
// activities (random episodes of the symbolic simulator), through the plugin boundary, with the
// host's cache off. For bert also tokens/s and GFLOP/s, and when asked, ONNX Runtime (--ort,
// plugins/encoder/bert/bench_ort.sh) and PyTorch (--torch, bench_torch.sh) on one thread with the
// same checkpoint and texts in the same run, and the GEMM peak of the kernels the plugin runs
// (ppo_gemm_peak_<level> beside bin/lithe, when built); with --model a randomly initialised
// base-size checkpoint made at bench time. Nothing runs PyTorch or fetches anything unasked.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>

#include "cli.h"
#include "encoder_choice.h"
#include "lithe/activity/catalog.h"
#include "lithe/host/sentence_encoder.h"
#include "lithe/runner/bench_loop.h"
#include "lithe/sdk/cpu_clock.h"
#include "lithe/sdk/encoder_cache.h"
#include "lithe/study/activities.h"

namespace lithe::runner {

namespace {

namespace fs = std::filesystem;

struct EncoderBenchArgs {
  EncoderChoice encoder;
  size_t texts = 0;  // 0: 448, or 32 for bert
  std::vector<size_t> batches = {1, 32};
  std::string model;  // bert: bert-base | distilbert-base
  std::string tools;  // default: share/lithe/tools/bert beside bin/lithe (installed or built)
  bool torch = false, ort = false;
  uint64_t seed = 0;
  bool cache_check = true;
  std::string against;  // NAME=VALUE: also time the encoder with this parameter instead
};

// The bert tools' folder: --tools, else share/lithe/tools/bert relative to this program (the
// build tree links it to plugins/encoder/bert), so no build path is compiled in.
std::string tools_folder(const EncoderBenchArgs& a) {
  if (!a.tools.empty()) return a.tools;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return (exe.parent_path() / ".." / "share" / "lithe" / "tools" / "bert")
      .lexically_normal()
      .string();
}

// Distinct state texts of random episodes, the same number from each paper activity.
std::vector<std::string> state_texts(Context& ctx, size_t count, uint64_t seed) {
  const auto& names = activity::paper_activities();
  std::vector<std::string> out;
  for (size_t a = 0; a < names.size(); ++a) {
    const size_t quota = (count - out.size()) / (names.size() - a);
    const ActivityData activity = study::load_activity(ctx.registry(), names[a]);
    auto sim = ctx.registry().make_simulator("symbolic", {}, activity);
    ActionSource next = random_actions(sim->spaces(), seed);
    std::set<std::string> seen;
    const StepResult* r = &sim->reset(seed, {}, kObsText | kObsMask);
    for (size_t steps = 0; seen.size() < quota && steps < 100 * quota; ++steps) {
      if (seen.insert(r->observation.state_text).second) out.push_back(r->observation.state_text);
      r = r->terminated || r->truncated ? &sim->reset(seed + steps + 1, {}, kObsText | kObsMask)
                                        : &sim->step(next(*r), kObsText | kObsMask);
    }
  }
  return out;
}

int run_shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string param(const EncoderChoice& c, const std::string& name) {
  for (const auto& p : c.params)
    if (p.rfind(name + "=", 0) == 0) return p.substr(name.size() + 1);
  return "";
}

// Runs a reference script of the bert tools on the same checkpoint and texts; its JSON.
nlohmann::json reference_run(const EncoderBenchArgs& a, const std::string& script,
                             const fs::path& texts, const fs::path& work) {
  std::string command = quoted(tools_folder(a) + "/" + script) + " " +
                        quoted(param(a.encoder, "checkpoint")) + " " + quoted(texts.string());
  for (size_t b : a.batches) command += " --batch " + std::to_string(b);
  if (!param(a.encoder, "max_length").empty())
    command += " --max-length " + param(a.encoder, "max_length");
  const fs::path result = work / (script + ".json");
  if (run_shell(command + " > " + quoted(result.string())) != 0)
    throw std::runtime_error("the reference failed: " + command);
  std::ifstream in(result);
  return nlohmann::json::parse(in);
}

// The float GEMM peak of the kernels the bert plugin runs, at a feed-forward shape, from
// ppo_gemm_peak_<level> beside this program (built on demand: `cmake --build --preset release
// --target ppo_gemm_peak_<level>`); null with the command to build it when it is not there.
nlohmann::json lithe_gemm_peak() {
  std::error_code ec;
  const fs::path bin = fs::read_symlink("/proc/self/exe", ec).parent_path();
  const char* pinned = std::getenv("LITHE_ISA");
  for (const char* level : {"x86-64-v4", "x86-64-v3", "x86-64"}) {
    if (pinned && std::string(pinned) != level) continue;
    if (level == std::string("x86-64-v4") && !__builtin_cpu_supports("avx512f")) continue;
    if (level == std::string("x86-64-v3") && !__builtin_cpu_supports("avx2")) continue;
    const fs::path exe = bin / ("ppo_gemm_peak_" + std::string(level));
    if (!fs::exists(exe))
      return {{"missing", exe.string()},
              {"build", "cmake --build --preset release --target " + exe.filename().string()}};
    const fs::path out = fs::temp_directory_path() / "lithe_bench_encoder" / "gemm_peak.json";
    if (run_shell(quoted(exe.string()) + " 3072 768 256 > " + quoted(out.string())) != 0)
      return nullptr;
    std::ifstream in(out);
    nlohmann::json j = nlohmann::json::parse(in);
    j["level"] = level;
    j["shape"] = "3072x768 by 768x256";
    return j;
  }
  return nullptr;
}

// --model: a randomly initialised base-size checkpoint, made once in `work`; then the bench's
// defaults: no host cache, bert's SimCSE pooling.
void prepare_encoder(EncoderBenchArgs& a, const fs::path& work, bool bert) {
  if (!a.model.empty()) {
    if (!bert) throw InvalidArgument("--model is for --encoder bert");
    if (a.model != "bert-base" && a.model != "distilbert-base")
      throw InvalidArgument("--model " + a.model + ": valid are bert-base, distilbert-base");
    const fs::path folder = work / a.model;
    if (!fs::exists(folder / "model.safetensors")) {
      std::cerr << "making a random " << a.model << " checkpoint in " << folder << "\n";
      const std::string layout = a.model == "bert-base" ? "bert" : "distilbert";
      if (run_shell("/usr/bin/python3 " + quoted(tools_folder(a) + "/make_fixtures.py") +
                    " --base " + "--layout " + layout + " " + quoted(folder.string())) != 0)
        throw std::runtime_error("could not make the checkpoint (needs Debian's python3-torch)");
    }
    a.encoder.params.push_back("checkpoint=" + folder.string());
  }
  if (param(a.encoder, "cache_size").empty()) a.encoder.params.emplace_back("cache_size=0");
  if (bert && param(a.encoder, "pooling").empty())
    a.encoder.params.emplace_back("pooling=cls_before_pooler");
}

// The references, each on the same texts: {name, its JSON}, which has tokens, flops and seconds
// per batch size; the first one's tokens and flops, and the references' versions, go into `j`.
using References = std::vector<std::pair<std::string, nlohmann::json>>;
References run_references(const EncoderBenchArgs& a, const std::vector<std::string>& texts,
                          const fs::path& work, nlohmann::json& j) {
  References refs;
  const fs::path file = work / "texts.txt";
  {
    std::ofstream f(file);
    for (const auto& t : texts) f << t << "\n";
  }
  if (a.ort) refs.emplace_back("onnxruntime", reference_run(a, "bench_ort.sh", file, work));
  if (a.torch) refs.emplace_back("torch", reference_run(a, "bench_torch.sh", file, work));
  const nlohmann::json& first = refs.front().second;
  size_t tokens = 0;
  for (size_t t : first["tokens"].get<std::vector<size_t>>()) tokens += t;
  j["tokens"] = tokens;
  j["flops"] = first["flops"];
  for (const auto& [name, r] : refs) {
    if (r.contains("gemm_peak_gflops")) j["torch_gemm_peak_gflops"] = r["gemm_peak_gflops"];
    if (r.contains("onnxruntime_version")) j["onnxruntime_version"] = r["onnxruntime_version"];
  }
  return refs;
}

// Passes over the texts in batches of b; fast encoders (not bert) repeat for a second at least.
struct PassTimer {
  const std::vector<std::string_view>& views;
  std::vector<float>& out;
  bool bert;
  double cpu_seconds = 0;  // of the last call: this thread's CPU time

  double operator()(Encoder& e, size_t b, size_t min_passes, size_t& passes) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = thread_cpu_seconds();
    double seconds = 0;
    for (passes = 0; passes < min_passes || (!bert && seconds < 1.0); ++passes) {
      for (size_t first = 0; first < views.size(); first += b)
        e.encode(views.data() + first, std::min(b, views.size() - first),
                 out.data() + first * e.dim());
      seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    cpu_seconds = thread_cpu_seconds() - cpu_start;
    return seconds;
  }
};

// A batch row's tokens/s, GFLOP/s and each reference beside lithe (`j` has tokens and flops).
void add_reference_columns(nlohmann::json& row, const nlohmann::json& j, const References& refs,
                           size_t b, double seconds, double cpu, size_t n_texts) {
  row["tokens_per_second"] = j["tokens"].get<double>() / seconds;
  row["gflops"] = j["flops"].get<double>() / seconds / 1e9;
  for (const auto& [name, r] : refs) {
    const double ref_seconds = r["seconds"][std::to_string(b)];
    row[name] = {{"seconds", ref_seconds},
                 {"texts_per_second", double(n_texts) / ref_seconds},
                 {"tokens_per_second", j["tokens"].get<double>() / ref_seconds},
                 {"gflops", j["flops"].get<double>() / ref_seconds / 1e9}};
    row["speed_vs_" + name + "_wall"] = ref_seconds / seconds;
    // On a shared machine CPU time is the fair clock (both run one thread).
    if (r.contains("cpu_seconds")) {
      const double ref_cpu = r["cpu_seconds"][std::to_string(b)];
      row[name]["cpu_seconds"] = ref_cpu;
      row[name]["gflops_per_cpu_second"] = j["flops"].get<double>() / ref_cpu / 1e9;
      row["speed_vs_" + name] = ref_cpu / cpu;
    }
  }
  row["gflops_per_cpu_second"] = j["flops"].get<double>() / cpu / 1e9;
}

// The host's cache (docs/encoders.md) on the same texts: the first pass misses, the rest hit;
// null when the encoder made is not a cached one.
nlohmann::json cache_run(Context& ctx, const EncoderBenchArgs& a, PassTimer& timed) {
  EncoderChoice cached = a.encoder;
  std::erase(cached.params, std::string("cache_size=0"));
  auto with_cache = make_encoder(ctx, cached);
  if (with_cache->needs_fit()) with_cache->fit(timed.views.data(), timed.views.size());
  const auto* c = host::encoder_cache(*with_cache);
  if (!c) return nullptr;
  size_t passes = 0;
  const double seconds = timed(*with_cache, a.batches.back(), 2, passes);
  const auto st = c->stats();
  return {{"passes", passes},
          {"texts_per_second", double(passes * timed.views.size()) / seconds},
          {"hits", st.hits},
          {"misses", st.misses},
          {"hit_rate", st.hit_rate()},
          {"size", st.size},
          {"capacity", st.capacity}};
}

// --against NAME=VALUE: the bench's encoder with that one parameter changed (replaced or added).
std::unique_ptr<Encoder> against_encoder(Context& ctx, const EncoderBenchArgs& a) {
  const size_t eq = a.against.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InvalidArgument("--against " + a.against + ": expected NAME=VALUE");
  EncoderChoice other = a.encoder;
  const std::string prefix = a.against.substr(0, eq + 1);
  std::erase_if(other.params, [&](const std::string& p) { return p.starts_with(prefix); });
  other.params.push_back(a.against);
  return make_encoder(ctx, other);
}

int bench_encoder(Context& ctx, EncoderBenchArgs a) {
  const bool bert = a.encoder.name == "bert";
  const fs::path work = fs::temp_directory_path() / "lithe_bench_encoder";
  fs::create_directories(work);
  prepare_encoder(a, work, bert);
  const size_t count = a.texts ? a.texts : bert ? 32 : 448;
  const std::vector<std::string> texts = state_texts(ctx, count, a.seed);
  std::vector<std::string_view> views(texts.begin(), texts.end());
  auto enc = make_encoder(ctx, a.encoder);
  if (enc->needs_fit()) enc->fit(views.data(), views.size());
  std::vector<float> out(views.size() * enc->dim());

  nlohmann::json j{
      {"encoder", a.encoder.name}, {"params", a.encoder.params}, {"texts", texts.size()}};
  References refs;
  if (bert && (a.torch || a.ort)) refs = run_references(a, texts, work, j);
  if (!refs.empty()) j["gemm_peak"] = lithe_gemm_peak();  // beside the references' GFLOP/s
  enc->encode(views.data(), std::min<size_t>(views.size(), 2), out.data());  // warm up
  std::unique_ptr<Encoder> other = a.against.empty() ? nullptr : against_encoder(ctx, a);
  if (other) other->encode(views.data(), std::min<size_t>(views.size(), 2), out.data());
  PassTimer timed{views, out, bert};
  for (size_t b : a.batches) {
    size_t passes = 0;
    const double total = timed(*enc, b, 1, passes);
    const double seconds = total / double(passes);  // one pass
    const double cpu = timed.cpu_seconds / double(passes);
    nlohmann::json row{{"batch", b},
                       {"passes", passes},
                       {"seconds", seconds},
                       {"cpu_seconds", cpu},
                       {"texts_per_second", double(texts.size()) / seconds}};
    if (j.contains("tokens")) add_reference_columns(row, j, refs, b, seconds, cpu, texts.size());
    if (other) {  // right after, on the same texts: the ratio is on CPU seconds
      const double other_seconds = timed(*other, b, 1, passes) / double(passes);
      const double other_cpu = timed.cpu_seconds / double(passes);
      row["against"] = {{"param", a.against},
                        {"seconds", other_seconds},
                        {"cpu_seconds", other_cpu},
                        {"texts_per_second", double(texts.size()) / other_seconds}};
      row["speed_vs_against"] = other_cpu / cpu;
    }
    j["runs"].push_back(row);
  }
  if (a.cache_check) {
    nlohmann::json cache = cache_run(ctx, a, timed);
    if (!cache.is_null()) j["encoder_cache"] = std::move(cache);
  }
  if (const char* isa = std::getenv("LITHE_ISA")) j["LITHE_ISA"] = isa;
  std::cout << j.dump(2) << "\n";
  return kExitOk;
}

}  // namespace

void add_encoder_bench(CLI::App* bench, Context& ctx, Action& run) {
  auto args = std::make_shared<EncoderBenchArgs>();
  auto* cmd = bench->add_subcommand(
      "encoder",
      "texts/s of an encoder on the paper activities' state texts (bert: tokens/s, "
      "GFLOP/s, ONNX Runtime or PyTorch beside when asked), as JSON");
  add_encoder_options(cmd, args->encoder);
  cmd->add_option("--texts", args->texts, "state texts to encode (default 448; bert 32)");
  cmd->add_option("--batch", args->batches, "batch sizes (default 1 and 32)")
      ->allow_extra_args(false);
  cmd->add_option("--model", args->model,
                  "bert: a randomly initialised bert-base or distilbert-base checkpoint, made now");
  cmd->add_option("--tools", args->tools,
                  "folder of make_fixtures.py, bench_ort.sh and bench_torch.sh (default: "
                  "<prefix>/share/lithe/tools/bert)")
      ->capture_default_str();
  cmd->add_flag("--ort", args->ort,
                "bert: time ONNX Runtime 1.20 beside lithe (npm onnxruntime-node, installed on "
                "first use; export with Debian's python3-torch)");
  cmd->add_flag("--torch,!--no-torch", args->torch,
                "bert: time PyTorch beside lithe (Debian's python3-torch with OpenBLAS)");
  cmd->add_flag("--cache,!--no-cache", args->cache_check,
                "also time the host's cache on the same texts (default) or not");
  cmd->add_option("--against", args->against,
                  "NAME=VALUE: also time the encoder with this parameter instead (e.g. "
                  "precision=fp32), right after each batch size; speed_vs_against on CPU seconds");
  add_seed_option(cmd, args->seed, "seed of the episodes the texts come from");
  cmd->callback([&ctx, &run, args] { run = [&ctx, args] { return bench_encoder(ctx, *args); }; });
}

}  // namespace lithe::runner
