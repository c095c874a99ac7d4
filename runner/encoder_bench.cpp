// lithe bench encoder: texts per second of an encoder on the state texts of the paper's
// activities (random episodes of the symbolic simulator), through the plugin boundary, with the
// host's cache off. For bert also tokens/s and GFLOP/s, next to PyTorch on one thread with the
// same checkpoint and texts in the same run (plugins/encoder/bert/bench_torch.sh), and with
// --model a randomly initialised base-size checkpoint made at bench time.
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
#include "lithe/runner/bench_loop.h"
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
  bool torch = true;
  uint64_t seed = 0;
  bool cache_check = true;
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

int bench_encoder(Context& ctx, EncoderBenchArgs a) {
  const bool bert = a.encoder.name == "bert";
  const fs::path work = fs::temp_directory_path() / "lithe_bench_encoder";
  fs::create_directories(work);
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
  const size_t count = a.texts ? a.texts : bert ? 32 : 448;
  const std::vector<std::string> texts = state_texts(ctx, count, a.seed);
  std::vector<std::string_view> views(texts.begin(), texts.end());
  auto enc = make_encoder(ctx, a.encoder);
  if (enc->needs_fit()) enc->fit(views.data(), views.size());
  std::vector<float> out(views.size() * enc->dim());

  nlohmann::json j{
      {"encoder", a.encoder.name}, {"params", a.encoder.params}, {"texts", texts.size()}};
  nlohmann::json torch;
  if (bert && a.torch) {
    const fs::path file = work / "texts.txt";
    {
      std::ofstream f(file);
      for (const auto& t : texts) f << t << "\n";
    }
    std::string command = quoted(tools_folder(a) + "/bench_torch.sh") + " " +
                          quoted(param(a.encoder, "checkpoint")) + " " + quoted(file.string());
    for (size_t b : a.batches) command += " --batch " + std::to_string(b);
    if (!param(a.encoder, "max_length").empty())
      command += " --max-length " + param(a.encoder, "max_length");
    const fs::path result = work / "torch.json";
    if (run_shell(command + " > " + quoted(result.string())) != 0)
      throw std::runtime_error("the PyTorch side failed: " + command);
    std::ifstream in(result);
    torch = nlohmann::json::parse(in);
    size_t tokens = 0;
    for (size_t t : torch["tokens"].get<std::vector<size_t>>()) tokens += t;
    j["tokens"] = tokens;
    j["flops"] = torch["flops"];
    j["gemm_peak_gflops"] = torch["gemm_peak_gflops"];
  }
  enc->encode(views.data(), std::min<size_t>(views.size(), 2), out.data());  // warm up
  // Passes over the texts in batches of b; fast encoders repeat for a second at least.
  auto timed = [&](Encoder& e, size_t b, size_t min_passes, size_t& passes) {
    const auto start = std::chrono::steady_clock::now();
    double seconds = 0;
    for (passes = 0; passes < min_passes || (!bert && seconds < 1.0); ++passes) {
      for (size_t first = 0; first < views.size(); first += b)
        e.encode(views.data() + first, std::min(b, views.size() - first),
                 out.data() + first * e.dim());
      seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    return seconds;
  };
  for (size_t b : a.batches) {
    size_t passes = 0;
    const double total = timed(*enc, b, 1, passes);
    const double seconds = total / double(passes);  // one pass
    nlohmann::json row{{"batch", b},
                       {"passes", passes},
                       {"seconds", seconds},
                       {"texts_per_second", double(texts.size()) / seconds}};
    if (j.contains("tokens")) {
      row["tokens_per_second"] = j["tokens"].get<double>() / seconds;
      row["gflops"] = j["flops"].get<double>() / seconds / 1e9;
      const double torch_seconds = torch["seconds"][std::to_string(b)];
      row["torch"] = {{"seconds", torch_seconds},
                      {"tokens_per_second", j["tokens"].get<double>() / torch_seconds},
                      {"gflops", j["flops"].get<double>() / torch_seconds / 1e9}};
      row["speed_vs_torch"] = torch_seconds / seconds;
    }
    j["runs"].push_back(row);
  }
  // The host's cache (docs/encoders.md) on the same texts: the first pass misses, the rest hit.
  if (a.cache_check) {
    EncoderChoice cached = a.encoder;
    std::erase(cached.params, std::string("cache_size=0"));
    auto with_cache = make_encoder(ctx, cached);
    if (with_cache->needs_fit()) with_cache->fit(views.data(), views.size());
    if (auto* c = dynamic_cast<CachedEncoder*>(with_cache.get())) {
      size_t passes = 0;
      const double seconds = timed(*c, a.batches.back(), 2, passes);
      const auto st = c->stats();
      j["encoder_cache"] = {{"passes", passes},
                            {"texts_per_second", double(passes * texts.size()) / seconds},
                            {"hits", st.hits},
                            {"misses", st.misses},
                            {"hit_rate", st.hit_rate()},
                            {"size", st.size},
                            {"capacity", st.capacity}};
    }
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
      "GFLOP/s and PyTorch beside), as JSON");
  add_encoder_options(cmd, args->encoder);
  cmd->add_option("--texts", args->texts, "state texts to encode (default 448; bert 32)");
  cmd->add_option("--batch", args->batches, "batch sizes (default 1 and 32)")
      ->allow_extra_args(false);
  cmd->add_option("--model", args->model,
                  "bert: a randomly initialised bert-base or distilbert-base checkpoint, made now");
  cmd->add_option("--tools", args->tools,
                  "folder of make_fixtures.py and bench_torch.sh (default: "
                  "<prefix>/share/lithe/tools/bert)")
      ->capture_default_str();
  cmd->add_flag("--torch,!--no-torch", args->torch, "bert: compare with PyTorch (default) or not");
  cmd->add_flag("--cache,!--no-cache", args->cache_check,
                "also time the host's cache on the same texts (default) or not");
  add_seed_option(cmd, args->seed, "seed of the episodes the texts come from");
  cmd->callback([&ctx, &run, args] { run = [&ctx, args] { return bench_encoder(ctx, *args); }; });
}

}  // namespace lithe::runner
