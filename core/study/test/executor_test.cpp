// The job executor: every job runs once, outcomes come back in job order whatever order they
// finished in, a throwing job is an outcome and not the end, a stop request starts nothing new,
// and the progress stream says where the study is.
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <sstream>
#include <thread>

#include "lithe/study/executor.h"

using namespace lithe::study;

namespace {

// Jobs that take longer the earlier they come, so that on several threads they finish out of
// order; each counts its runs.
std::vector<Job> sleepy_jobs(size_t n, std::vector<std::atomic<int>>& runs) {
  std::vector<Job> jobs;
  for (size_t i = 0; i < n; ++i)
    jobs.push_back(Job{"job/" + std::to_string(i), [i, n, &runs] {
                         std::this_thread::sleep_for(std::chrono::milliseconds(2 * (n - i)));
                         ++runs[i];
                         return "{\"i\": " + std::to_string(i) + "}";
                       }});
  return jobs;
}

}  // namespace

TEST_CASE("every job runs once and outcomes keep the jobs' order", "[study][executor]") {
  for (int threads : {1, 2, 5}) {
    INFO("threads " << threads);
    std::vector<std::atomic<int>> runs(17);
    const auto jobs = sleepy_jobs(runs.size(), runs);
    ExecOptions opt;
    opt.threads = threads;
    opt.progress = nullptr;
    const auto out = execute_jobs(jobs, opt);
    REQUIRE(out.size() == jobs.size());
    for (size_t i = 0; i < out.size(); ++i) {
      CHECK(runs[i] == 1);
      CHECK(out[i].id == jobs[i].id);
      CHECK(out[i].ok);
      CHECK(out[i].summary == "{\"i\": " + std::to_string(i) + "}");
    }
  }
}

TEST_CASE("the jobs really run at once on several threads", "[study][executor]") {
  // Two jobs that each wait for the other to have started: on one thread this could never
  // finish, so a bounded wait that succeeds shows two ran at the same time.
  std::atomic<int> started{0};
  std::atomic<bool> met{true};
  auto meet = [&] {
    ++started;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (started < 2 && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    if (started < 2) met = false;
    return std::string("{}");
  };
  ExecOptions opt;
  opt.threads = 2;
  opt.progress = nullptr;
  const auto out = execute_jobs({Job{"a", meet}, Job{"b", meet}}, opt);
  CHECK(met);
  CHECK(out[0].ok);
  CHECK(out[1].ok);
}

TEST_CASE("a throwing job is recorded and the others finish", "[study][executor]") {
  std::vector<Job> jobs;
  for (int i = 0; i < 6; ++i)
    jobs.push_back(Job{"j" + std::to_string(i), [i]() -> std::string {
                         if (i == 2) throw std::runtime_error("plugin threw on purpose");
                         if (i == 4) throw 42;  // not even a std::exception
                         return "{}";
                       }});
  ExecOptions opt;
  opt.threads = 3;
  std::ostringstream log;
  opt.progress = &log;
  opt.label = "demo";
  const auto out = execute_jobs(jobs, opt);
  for (int i : {0, 1, 3, 5}) CHECK(out[static_cast<size_t>(i)].ok);
  CHECK_FALSE(out[2].ok);
  CHECK(out[2].error == "plugin threw on purpose");
  CHECK_FALSE(is_interrupted(out[2]));
  CHECK_FALSE(out[4].ok);
  CHECK(out[4].error == "unknown exception");
  CHECK_THAT(log.str(), Catch::Contains("demo: j2 FAILED: plugin threw on purpose") &&
                            Catch::Contains("6/6 runs, 2 failed"));
}

TEST_CASE("a stop request starts no new job, the rest come back interrupted", "[study][executor]") {
  clear_stop();
  std::vector<std::atomic<int>> runs(8);
  std::vector<Job> jobs;
  for (size_t i = 0; i < runs.size(); ++i)
    jobs.push_back(Job{"s" + std::to_string(i), [i, &runs]() -> std::string {
                         ++runs[i];
                         if (i == 2) {
                           request_stop();  // as SIGINT would
                           throw std::runtime_error("gave up");
                         }
                         return "{}";
                       }});
  ExecOptions opt;
  opt.threads = 1;
  std::ostringstream log;
  opt.progress = &log;
  const auto out = execute_jobs(jobs, opt);
  CHECK(out[0].ok);
  CHECK(out[1].ok);
  CHECK(is_interrupted(out[2]));  // threw after the request: interrupted, not failed
  CHECK_THAT(out[2].error, Catch::Contains("gave up"));
  for (size_t i = 3; i < runs.size(); ++i) {
    CHECK(runs[i] == 0);
    CHECK(is_interrupted(out[i]));
    CHECK(out[i].id == jobs[i].id);
  }
  CHECK_THAT(log.str(), Catch::Contains("stopping: no new runs start"));
  // It stays requested: a later study starts nothing either.
  CHECK(stop_requested());
  const auto later = execute_jobs({jobs[0]}, opt);
  CHECK(is_interrupted(later[0]));
  CHECK(runs[0] == 1);
  clear_stop();
}

TEST_CASE("progress off a terminal is plain lines with counts and an ETA", "[study][executor]") {
  std::vector<Job> jobs;
  for (int i = 0; i < 4; ++i)
    jobs.push_back(Job{"p" + std::to_string(i), [i] {
                         progress_note("note from p" + std::to_string(i));
                         std::this_thread::sleep_for(std::chrono::milliseconds(20));
                         // The first is a finished run found on disk.
                         return std::string(i == 0 ? "{\"reused\": true}" : "{}");
                       }});
  ExecOptions opt;
  opt.threads = 1;
  opt.label = "demo";
  std::ostringstream log;
  opt.progress = &log;
  execute_jobs(jobs, opt);
  const std::string text = log.str();
  CHECK(text.find('\r') == std::string::npos);
  CHECK_THAT(text, Catch::Contains("demo: 4 runs on 1 thread\n"));
  CHECK_THAT(text, Catch::Contains("demo: 1/4 runs, 1 reused, ETA ?: p0 complete earlier, reused"));
  // After a run that did work the ETA is an estimate (20 ms a run: 0s).
  CHECK_THAT(text, Catch::Contains("demo: 2/4 runs, 1 reused, ETA 0s: p1 done in 0."));
  CHECK_THAT(text, Catch::Contains("demo: 4/4 runs, 1 reused: p3 done in"));
  CHECK_THAT(text, Catch::Contains("note from p2\n"));
  // Outside execute_jobs a note goes nowhere (and does not crash).
  progress_note("nobody listens");
}
