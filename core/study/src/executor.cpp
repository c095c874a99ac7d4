#include "lithe/study/executor.h"

#include <exception>

namespace lithe::study {

// One job after another on the calling thread (the thread pool and MPI replace this body).
std::vector<JobOutcome> execute_jobs(const std::vector<Job>& jobs, const ExecOptions& /*options*/) {
  std::vector<JobOutcome> out;
  out.reserve(jobs.size());
  for (const Job& job : jobs) {
    JobOutcome o;
    o.id = job.id;
    try {
      o.summary = job.run();
      o.ok = true;
    } catch (const std::exception& e) {
      o.error = e.what();
    } catch (...) {
      o.error = "unknown exception";
    }
    out.push_back(std::move(o));
  }
  return out;
}

bool writes_results() { return true; }

}  // namespace lithe::study
