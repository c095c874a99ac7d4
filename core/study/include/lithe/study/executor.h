// Running a study's jobs (one per run): on a thread pool, and over MPI ranks when the process was
// started by mpirun or srun (docs/cluster.md). Results never depend on how the jobs were spread:
// a job's numbers come from its id and the spec only (seeds too), and the outcomes come back in
// the order of the jobs.
//
// Faults: a job that throws is an outcome with its error, the others go on. SIGINT or SIGTERM
// stops the study cleanly: no new job starts, running jobs may poll stop_requested() and give
// up (throwing, so that nothing partial is taken as finished), every job not finished comes back
// with an error starting with kInterrupted. A second signal ends the process at once (finished
// runs are on disk atomically, so the next invocation resumes from them).
//
// Progress: one line per study on `progress`; a bar redrawn in place (done/total runs, failures,
// ETA, the latest note) when it is a terminal, plain log lines otherwise.
#ifndef LITHE_STUDY_EXECUTOR_H_
#define LITHE_STUDY_EXECUTOR_H_

#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace lithe::study {

struct Job {
  std::string id;                    // unique and stable, e.g. "scratch/<activity>/run_<k>"
  std::function<std::string()> run;  // does the run (writes its own folder atomically, or
                                     // reuses a verified finished one), returns a small JSON
                                     // summary; throws on failure. A summary holding
                                     // "reused": true is counted apart (and kept out of the ETA).
};

struct JobOutcome {
  std::string id;
  bool ok = false;
  std::string summary;
  std::string error;
};

struct ExecOptions {
  int threads = 0;                      // worker threads (per rank); 0 = core count (per rank)
  std::string label;                    // names the study on the progress line, e.g. "scratch"
  std::ostream* progress = &std::cerr;  // nullptr: silent
};

// Runs every job; outcomes come back in the order of `jobs`, whatever order they finished in.
// With MPI every rank calls it with the same jobs and every rank gets all outcomes (rank 0
// gathers and broadcasts them after the last job: the call is a barrier), so a study plans its
// next batch (the transfer runs, from the chosen sources) alike on every rank.
std::vector<JobOutcome> execute_jobs(const std::vector<Job>& jobs, const ExecOptions& options);

// True on the process that writes study-level files (always, without MPI; rank 0 with it).
bool writes_results();

// How an outcome that did not finish because of a stop request starts its error.
inline constexpr const char* kInterrupted = "interrupted";
bool is_interrupted(const JobOutcome& outcome);

// A stop was requested (SIGINT, SIGTERM, request_stop). It stays requested for the rest of the
// process (a later execute_jobs starts nothing) until clear_stop().
bool stop_requested();
void request_stop();
void clear_stop();  // tests and long-lived hosts

// A job's own progress (e.g. "storing_food run 2: episode 40/64 ..."): a log line when the
// progress stream is not a terminal, the bar's trailing text when it is. Thread-safe; silent
// outside execute_jobs or when its progress is off.
void progress_note(const std::string& line);

// Worker threads for `threads` = 0: the cores, shared among the ranks on this node.
int default_threads();

// MPI for the life of the process. Initialises MPI only when the process was started by
// mpirun/srun (a plain launch never touches MPI); finalises it at the end. The runner makes one
// in main. Built without MPI and started by mpirun with more than one rank: prints why and exits.
class MpiSession {
 public:
  MpiSession(int* argc, char*** argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
};

// This rank and the number of ranks (0 and 1 without MPI).
int mpi_rank();
int mpi_size();
// Ends every rank with `code` (MPI_Abort) when there are several; a no-op otherwise. For errors
// rank 0 meets alone before the jobs (a locked or foreign results folder), which would leave the
// other ranks waiting for work.
void abort_ranks(int code);

}  // namespace lithe::study

#endif  // LITHE_STUDY_EXECUTOR_H_
