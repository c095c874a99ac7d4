// How a study's runs are executed: every run is a Job, and execute_jobs runs a list of them.
// The study runner (run.cpp) only builds jobs and reads their outcomes; how they are spread
// (one after another, a thread pool, MPI ranks) is this file's business alone.
#ifndef LITHE_STUDY_EXECUTOR_H_
#define LITHE_STUDY_EXECUTOR_H_

#include <functional>
#include <string>
#include <vector>

namespace lithe::study {

struct Job {
  std::string id;                    // unique and stable, e.g. "scratch/<activity>/run_<k>"
  std::function<std::string()> run;  // does the run (writes its own folder atomically, or
                                     // reuses a verified finished one), returns a small JSON
                                     // summary; throws on failure
};

struct JobOutcome {
  std::string id;
  bool ok = false;
  std::string summary;  // the job's JSON summary when ok
  std::string error;    // why it failed otherwise
};

struct ExecOptions {
  int threads = 0;    // 0 = the core count
  std::string label;  // what the jobs are ("scratch", "transfer"), for progress
};

// Runs every job; outcomes come back in the order of `jobs`, whatever order they finished in.
std::vector<JobOutcome> execute_jobs(const std::vector<Job>& jobs, const ExecOptions& options);

// True on the process that writes study-level files (always, without MPI; rank 0 with it).
bool writes_results();

}  // namespace lithe::study

#endif  // LITHE_STUDY_EXECUTOR_H_
