// lithe findings DIR [--into FILE] [--block NAME] [--parts claims,similarity]: the paper's claims
// and the similarity answer from a study's results.json (docs/findings.md's generated sections),
// printed, or written between the markers of FILE's block NAME.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli.h"
#include "lithe/host/files.h"
#include "lithe/sdk/error.h"
#include "lithe/study/findings.h"

namespace lithe::runner {

namespace {

struct FindingsArgs {
  std::string dir, into, block;
  std::vector<std::string> parts{"claims", "similarity"};
};

int findings(const FindingsArgs& args) {
  namespace fs = std::filesystem;
  const fs::path file = fs::path(args.dir) / "results.json";
  if (!fs::exists(file))
    throw InvalidArgument(file.string() + ": no results.json (run or report the study first)");
  nlohmann::json results;
  try {
    results = nlohmann::json::parse(host::read_text(file));
  } catch (const nlohmann::json::exception& e) {
    throw InvalidArgument(file.string() + ": not JSON (" + e.what() + ")");
  }
  study::FindingsParts parts{false, false};
  for (const auto& p : args.parts) (p == "claims" ? parts.claims : parts.similarity) = true;
  const std::string section = study::findings_markdown(results, args.dir, parts);
  if (args.into.empty()) {
    std::cout << section;
    return kExitOk;
  }
  const std::string before = fs::exists(args.into) ? host::read_text(args.into) : "";
  host::write_file_atomic(args.into, study::replace_findings(before, section, args.block));
  std::cout << "findings: " << args.into << " (between its " << study::findings_begin(args.block)
            << " markers)\n";
  return kExitOk;
}

}  // namespace

void add_findings_command(CLI::App& app, Context&, Action& run) {
  auto args = std::make_shared<FindingsArgs>();
  auto* cmd = app.add_subcommand(
      "findings", "check the paper's claims against a study's results.json (docs/findings.md)");
  cmd->add_option("DIR", args->dir, "the study's output folder")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--into", args->into,
                  "write the section between the findings markers of this markdown file "
                  "(appended with markers when it has none) instead of printing it")
      ->type_name("FILE");
  cmd->add_option("--block", args->block,
                  "the named block of FILE to write (<!-- lithe findings NAME: begin ... -->), one "
                  "per study; default the unnamed one")
      ->type_name("NAME");
  cmd->add_option("--parts", args->parts,
                  "which parts: claims (the paper's claims table), similarity (did similarity "
                  "predict transfer, per encoder); default both")
      ->delimiter(',')
      ->check(CLI::IsMember({"claims", "similarity"}));
  cmd->callback([&run, args] { run = [args] { return findings(*args); }; });
}

}  // namespace lithe::runner
