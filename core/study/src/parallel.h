// A deterministic parallel loop for the analysis: each index's work writes only its own slot,
// so the result is the same for any thread count.
#ifndef LITHE_STUDY_SRC_PARALLEL_H_
#define LITHE_STUDY_SRC_PARALLEL_H_

#include <cstddef>
#include <functional>

namespace lithe::study::detail {

// Calls fn(i) for every i in [0, n) on up to `threads` worker threads (0: default_threads()),
// indices handed out in order as workers become free. The first exception a call throws is
// rethrown here after every worker has stopped (no new index starts once one has thrown).
void parallel_for(size_t n, int threads, const std::function<void(size_t)>& fn);

}  // namespace lithe::study::detail

#endif  // LITHE_STUDY_SRC_PARALLEL_H_
