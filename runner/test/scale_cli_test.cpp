// lithe run over long work: killed (SIGKILL) or interrupted (SIGINT) midway, the same command
// again resumes and ends with exactly the files an uninterrupted run writes (results.json
// included); progress is a bar on a terminal and plain lines elsewhere; the thread count changes
// nothing.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "lithe/study/test/study_files.h"
#include "run_lithe.h"

extern char** environ;

using lithe::test::read_file;
using lithe::test::result_files;
using lithe::test::run_lithe;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("lithe_scale_cli_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// 2 activities x 3 runs on the symbolic simulator; `episodes` sets how long a run takes.
fs::path write_spec(const fs::path& dir, int episodes, int threads) {
  const fs::path spec = dir / "spec.yaml";
  std::ofstream(spec) << "lithe: 1\nname: scale\n"
                         "activities: [locking_every_window, cleaning_microwave_oven]\n"
                         "simulator: {name: symbolic}\nencoder: {name: hashing, dim: 32}\n"
                         "learner: {name: random}\ntrain: {episodes: "
                      << episodes << ", runs: 3}\nthreads: " << threads << "\n";
  return spec;
}

// Results compared without figures/: pictures of the numbers, and their scripts.
constexpr auto kNoFigures = lithe::test::Figures::left_out;

size_t complete_runs(const fs::path& out) {
  size_t n = 0;
  if (!fs::exists(out / "runs")) return 0;
  for (const auto& e : fs::recursive_directory_iterator(out / "runs"))
    if (e.path().filename() == "result.json") ++n;
  return n;
}

// The binary started directly (not through a shell, whose background jobs ignore SIGINT).
pid_t spawn_lithe(const std::vector<std::string>& args, const fs::path& out, const fs::path& err) {
  const std::string binary = std::string(LITHE_BINARY_DIR) + "/bin/lithe";
  std::vector<std::string> words{binary};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, binary.c_str(), &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  return rc == 0 ? pid : -1;
}

// Exit code, or -signal; -1000 when it did not end in time (then it is killed).
int wait_for(pid_t pid, std::chrono::seconds limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  int status = 0;
  while (std::chrono::steady_clock::now() < until) {
    if (::waitpid(pid, &status, WNOHANG) == pid)
      return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return -1000;
}

bool wait_until(const std::function<bool()>& condition, std::chrono::seconds limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < until) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

}  // namespace

TEST_CASE("killed or interrupted midway, the same command again gives the uninterrupted files",
          "[cli][study][resume][signals]") {
  const fs::path dir = scratch("kill");
  // Long enough runs (about a second each: episodes are written through to disk one by one)
  // that a signal lands while some are unfinished.
  const fs::path spec = write_spec(dir, 3000, 2);
  const fs::path whole = dir / "whole";
  const auto ref = run_lithe("-q run " + spec.string() + " --out " + whole.string());
  REQUIRE(ref.exit_code == 0);
  REQUIRE(run_lithe("-q report " + whole.string()).exit_code == 0);
  const auto want = result_files(whole, kNoFigures);
  REQUIRE(want.count("results.json") == 1);
  REQUIRE(want.count("runs/cleaning_microwave_oven/run_2/episodes.csv") == 1);

  for (int sig : {SIGKILL, SIGINT}) {
    INFO("signal " << sig);
    const fs::path out = dir / ("out_" + std::to_string(sig));
    // What a complete earlier attempt left (its runs since redone): an interrupted study must
    // not leave it claiming completeness.
    fs::create_directories(out);
    for (const char* f : {"results.json", "report.md", "report.html", "curves.csv"})
      fs::copy_file(whole / f, out / f);
    const pid_t pid = spawn_lithe({"run", spec.string(), "--out", out.string()}, dir / "first.out",
                                  dir / "first.err");
    REQUIRE(pid > 0);
    // Midway: some runs complete, not all.
    const bool midway =
        wait_until([&] { return complete_runs(out) >= 2; }, std::chrono::seconds(120));
    ::kill(pid, sig);
    const int first = wait_for(pid, std::chrono::seconds(60));
    REQUIRE(midway);
    const size_t done_before = complete_runs(out);
    INFO(read_file(dir / "first.err"));
    REQUIRE(done_before < 6);  // else the signal came too late to test anything
    if (sig == SIGKILL) {
      CHECK(first == -SIGKILL);
    } else {
      // Clean stop: exit 130, says how to resume, writes what is finished, nothing partial
      // claims to be complete, and no run is blamed for the interruption.
      CHECK(first == 130);
      const std::string err = read_file(dir / "first.err");
      CHECK_THAT(err, Catch::Contains("stopping: no new runs start"));
      CHECK_THAT(err, Catch::Contains("run the same command again with --out " + out.string() +
                                      " to resume"));
      CHECK(fs::exists(out / "summary.csv"));
      // Only summary.*: results.json (its presence: the study is complete), the report and the
      // analysis' inputs wait for the resume (issue 23).
      for (const char* f : {"results.json", "report.md", "report.html", "curves.csv"}) {
        INFO(f);
        CHECK_FALSE(fs::exists(out / f));
      }
      CHECK_THAT(read_file(dir / "first.out"),
                 Catch::Contains(std::to_string(6 - done_before) + " not finished (interrupted)") &&
                     Catch::Contains("no results.json or report until resumed") &&
                     !Catch::Contains("report: "));
      for (const auto& e : fs::recursive_directory_iterator(out / "runs"))
        CHECK(e.path().filename() != "error.txt");
    }
    const auto again = run_lithe("-q run " + spec.string() + " --out " + out.string());
    CHECK(again.exit_code == 0);
    CHECK_THAT(again.out, Catch::Contains(std::to_string(6 - done_before) + " runs done, " +
                                          std::to_string(done_before) + " resumed, 0 failed"));
    REQUIRE(run_lithe("-q report " + out.string()).exit_code == 0);
    const auto got = result_files(out, kNoFigures);
    CHECK(got.size() == want.size());
    for (const auto& [name, text] : want) {
      INFO(name);
      CHECK(got.count(name) == 1);
      if (got.count(name)) CHECK(got.at(name) == text);
    }
  }
}

TEST_CASE("the thread count changes no result", "[cli][study][threads]") {
  const fs::path dir = scratch("threads");
  std::map<std::string, std::string> first;
  for (int threads : {1, 2}) {
    const fs::path spec = write_spec(dir, 30, threads);
    const fs::path out = dir / ("out_" + std::to_string(threads));
    REQUIRE(run_lithe("-q run " + spec.string() + " --out " + out.string()).exit_code == 0);
    REQUIRE(run_lithe("-q report " + out.string()).exit_code == 0);
    const auto files = result_files(out, kNoFigures);
    CHECK(files.count("results.json") == 1);
    if (first.empty())
      first = files;
    else
      CHECK(files == first);
  }
  // --set threads=... works like the key, and is no different spec for resume.
  const auto r = run_lithe("-q run " + (dir / "spec.yaml").string() + " --out " +
                           (dir / "out_1").string() + " --set threads=3");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("0 runs done, 6 resumed, 0 failed"));
}

TEST_CASE("progress: a bar on a terminal, plain lines in a log", "[cli][study][progress]") {
  const fs::path dir = scratch("progress");
  const fs::path spec = write_spec(dir, 30, 2);
  // A log: one line per finished run, with counts and an ETA, and no carriage returns.
  const auto plain = run_lithe("run " + spec.string() + " --out " + (dir / "plain").string());
  REQUIRE(plain.exit_code == 0);
  CHECK(plain.err.find('\r') == std::string::npos);
  // The scratch batch: 6 runs and the 2 activities' reference runs (random policy, planner).
  CHECK_THAT(plain.err, Catch::Contains("scale (scratch): 8 runs on 2 threads\n"));
  CHECK_THAT(plain.err, Catch::Contains("scale (scratch): 1/8 runs, ETA "));
  CHECK_THAT(plain.err, Catch::Contains("scale (scratch): 8/8 runs: "));
  // A terminal (script(1) gives it one): the bar redrawn in place.
  const fs::path screen = dir / "screen";
  const std::string cmd = "script -qfec '" + std::string(LITHE_BINARY_DIR) + "/bin/lithe run " +
                          spec.string() + " --out " + (dir / "tty").string() + "' /dev/null >" +
                          screen.string() + " 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  const std::string shown = read_file(screen);
  CHECK_THAT(shown, Catch::Contains("\r\033[Kscale (scratch) [") && Catch::Contains("] 8/8 runs") &&
                        Catch::Contains(" elapsed"));
  CHECK_THAT(shown, Catch::Contains("ETA "));
}
