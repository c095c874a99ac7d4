// lithe encode: texts -> vectors (one JSON object a line). lithe similarity: the cosine
// similarity matrix of activities' descriptions (initial state text + goal text, as the paper).
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli.h"
#include "encoder_choice.h"
#include "lithe/activity/catalog.h"
#include "lithe/study/activities.h"
#include "lithe/study/similarity.h"

namespace lithe::runner {

namespace {

struct EncodeArgs {
  EncoderChoice encoder;
  std::vector<std::string> texts;
  std::string file;
};

int run_encode(Context& ctx, const EncodeArgs& a) {
  std::vector<std::string> texts = a.texts;
  if (!a.file.empty()) {
    std::ifstream in(a.file);
    if (!in) throw InvalidArgument("--file " + a.file + ": cannot open");
    for (std::string line; std::getline(in, line);) texts.push_back(line);
  }
  if (texts.empty()) throw InvalidArgument("nothing to encode: give TEXT... or --file F");
  auto enc = make_encoder(ctx, a.encoder);
  std::vector<std::string_view> views(texts.begin(), texts.end());
  if (enc->needs_fit()) enc->fit(views.data(), views.size());
  std::vector<float> out(views.size() * enc->dim());
  enc->encode(views.data(), views.size(), out.data());
  for (size_t i = 0; i < texts.size(); ++i) {
    nlohmann::json j;
    j["text"] = texts[i];
    j["vector"] = std::vector<float>(out.begin() + long(i * enc->dim()),
                                     out.begin() + long((i + 1) * enc->dim()));
    std::cout << j.dump() << "\n";
  }
  return kExitOk;
}

struct SimilarityArgs {
  EncoderChoice encoder;
  std::vector<std::string> activities;
  bool json = false;
};

int run_similarity(Context& ctx, const SimilarityArgs& a) {
  const std::vector<std::string> names =
      a.activities.empty() ? activity::paper_activities() : a.activities;
  std::vector<std::string> descriptions;
  descriptions.reserve(names.size());
  for (const auto& name : names)
    descriptions.push_back(study::load_activity(ctx.registry(), name).description_text);
  auto enc = make_encoder(ctx, a.encoder);
  const size_t n = names.size();
  const std::vector<std::vector<double>> m = study::cosine_similarity(*enc, descriptions);
  if (a.json) {
    std::cout << nlohmann::json{{"activities", names}, {"matrix", m}}.dump() << "\n";
    return kExitOk;
  }
  std::cout << "cosine similarity of activity descriptions, encoder " << a.encoder.name << "\n";
  for (size_t i = 0; i < n; ++i) std::cout << "  [" << i + 1 << "] " << names[i] << "\n";
  std::cout << "     ";
  for (size_t j = 0; j < n; ++j) std::cout << std::setw(6) << ("[" + std::to_string(j + 1) + "]");
  std::cout << "\n";
  for (size_t i = 0; i < n; ++i) {
    std::cout << std::setw(5) << ("[" + std::to_string(i + 1) + "]");
    for (size_t j = 0; j < n; ++j)
      std::cout << std::setw(6) << std::fixed << std::setprecision(2) << m[i][j];
    std::cout << "\n";
  }
  return kExitOk;
}

}  // namespace

void add_encoder_commands(CLI::App& app, Context& ctx, Action& run) {
  auto encode_args = std::make_shared<EncodeArgs>();
  auto* encode = app.add_subcommand(
      "encode", "print each text's vector as a JSON line {\"text\": ..., \"vector\": [...]}");
  add_encoder_options(encode, encode_args->encoder);
  encode->add_option("texts", encode_args->texts, "texts to encode")->type_name("TEXT");
  encode->add_option("--file", encode_args->file, "a file of texts, one a line")->type_name("FILE");
  encode->callback([&ctx, &run, encode_args] {
    run = [&ctx, encode_args] { return run_encode(ctx, *encode_args); };
  });

  auto sim_args = std::make_shared<SimilarityArgs>();
  auto* sim = app.add_subcommand(
      "similarity",
      "cosine similarity matrix of activities' descriptions (default: the paper's "
      "seven)");
  add_encoder_options(sim, sim_args->encoder);
  sim->add_option("--activity", sim_args->activities, "an activity by name; repeatable")
      ->type_name("NAME");
  sim->add_flag("--json", sim_args->json, "print {\"activities\": [...], \"matrix\": [[...]]}");
  sim->callback([&ctx, &run, sim_args] {
    run = [&ctx, sim_args] { return run_similarity(ctx, *sim_args); };
  });
}

}  // namespace lithe::runner
