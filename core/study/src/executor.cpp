#include "lithe/study/executor.h"

#include <sched.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#ifdef LITHE_WITH_MPI
// The C API only: Open MPI's deprecated C++ bindings would need libmpi_cxx.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace lithe::study {

namespace {

using Clock = std::chrono::steady_clock;

// MPI, as MpiSession found it.
bool g_mpi = false;  // MPI initialised by MpiSession
int g_rank = 0, g_size = 1;
bool g_thread_multiple = false;

// --- stop requests ------------------------------------------------------------------------

// Set from a signal handler: lock-free, so it is async-signal-safe.
std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void on_stop_signal(int sig) {
  if (g_stop.load()) {
    // The second signal: the user means it. Default action, now (finished runs are on disk).
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  g_stop.store(true);
}

// SIGINT and SIGTERM request a stop while jobs run; the previous dispositions come back after.
// A signal the process ignores (nohup, a background job of a non-interactive shell) stays
// ignored.
class SignalScope {
 public:
  SignalScope() {
    for (size_t i = 0; i < 2; ++i) {
      struct sigaction now {};
      now.sa_handler = on_stop_signal;
      sigemptyset(&now.sa_mask);
      now.sa_flags = SA_RESTART;
      sigaction(kSignals[i], nullptr, &old_[i]);
      installed_[i] = old_[i].sa_handler != SIG_IGN;
      if (installed_[i]) sigaction(kSignals[i], &now, nullptr);
    }
  }
  ~SignalScope() {
    for (size_t i = 0; i < 2; ++i)
      if (installed_[i]) sigaction(kSignals[i], &old_[i], nullptr);
  }
  SignalScope(const SignalScope&) = delete;
  SignalScope& operator=(const SignalScope&) = delete;

 private:
  static constexpr int kSignals[2] = {SIGINT, SIGTERM};
  struct sigaction old_[2]{};
  bool installed_[2] = {false, false};
};

// --- progress -----------------------------------------------------------------------------

bool is_terminal(const std::ostream* out) {
  if (out == &std::cerr || out == &std::clog) return ::isatty(STDERR_FILENO) == 1;
  if (out == &std::cout) return ::isatty(STDOUT_FILENO) == 1;
  return false;
}

size_t terminal_width(const std::ostream* out) {
  struct winsize w {};
  const int fd = out == &std::cout ? STDOUT_FILENO : STDERR_FILENO;
  if (::ioctl(fd, TIOCGWINSZ, &w) == 0 && w.ws_col >= 20) return w.ws_col;
  return 80;
}

std::string duration(double seconds) {
  const auto s = std::llround(seconds);
  std::ostringstream os;
  if (s < 60) {
    os << s << "s";
  } else if (s < 3600) {
    os << s / 60 << "m" << std::setw(2) << std::setfill('0') << s % 60 << "s";
  } else {
    os << s / 3600 << "h" << std::setw(2) << std::setfill('0') << (s % 3600) / 60 << "m";
  }
  return os.str();
}

bool reused(const std::string& summary) {
  const auto j = nlohmann::json::parse(summary, nullptr, false);
  return j.is_object() && j.contains("reused") && j["reused"].is_boolean() &&
         j["reused"].get<bool>();
}

// One study's progress: a bar redrawn in place on a terminal, a line per finished job
// otherwise. Every method is thread-safe.
class Progress {
 public:
  Progress(std::ostream* out, std::string label, size_t total, size_t workers)
      : out_(out),
        label_(label.empty() ? "study" : std::move(label)),
        total_(total),
        workers_(std::max<size_t>(1, workers)),
        bar_(is_terminal(out)),
        start_(Clock::now()) {}

  void begin(const std::string& where) {
    std::lock_guard<std::mutex> lock(m_);
    if (!out_) return;
    line(label_ + ": " + std::to_string(total_) + " run" + (total_ == 1 ? "" : "s") + " on " +
         where);
    draw();
  }

  void finished(const JobOutcome& o, double seconds, int rank) {
    std::lock_guard<std::mutex> lock(m_);
    const bool interrupted = is_interrupted(o);
    if (interrupted)
      ++interrupted_;
    else
      ++done_;
    if (!o.ok && !interrupted) ++failed_;
    if (o.ok && reused(o.summary)) {
      ++reused_;
    } else if (o.ok) {
      worked_seconds_ += seconds;
      ++worked_;
    }
    if (!out_) return;
    if (!o.ok && !interrupted) {
      line(label_ + ": " + o.id + " FAILED: " + o.error);
    } else if (!bar_) {
      std::ostringstream os;
      os << label_ << ": " << counts() << ": " << o.id;
      if (interrupted)
        os << " " << o.error;
      else if (o.ok && reused(o.summary))
        os << " complete earlier, reused";
      else
        os << " done in " << std::fixed << std::setprecision(1) << seconds << " s";
      if (g_size > 1) os << " on rank " << rank;
      line(os.str());
    }
    draw();
  }

  void note(const std::string& text) {
    std::lock_guard<std::mutex> lock(m_);
    if (!out_) return;
    if (bar_) {
      note_ = text;
      // Redrawn by the next tick: a chatty job must not flood the terminal.
    } else {
      line(text);
    }
  }

  // Called now and then by the thread that waits: the clock moves on the bar.
  void tick() {
    std::lock_guard<std::mutex> lock(m_);
    if (out_ && bar_ && Clock::now() - last_draw_ > std::chrono::milliseconds(500)) draw();
  }

  void stopping(size_t running) {
    std::lock_guard<std::mutex> lock(m_);
    if (!out_) return;
    std::string text = label_ + ": stopping: no new runs start";
    if (running)
      text += "; " + std::to_string(running) +
              " running stop at their next episode and are redone on resume";
    line(text + " (signal again to quit at once)");
    draw();
  }

  void end() {
    std::lock_guard<std::mutex> lock(m_);
    if (!out_) return;
    if (bar_) {
      draw();
      *out_ << "\n";
    } else {
      line(label_ + ": " + counts() + " in " + duration(elapsed()));
    }
    out_->flush();
  }

 private:
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  std::string counts() const {
    std::string s = std::to_string(done_) + "/" + std::to_string(total_) + " runs";
    if (failed_) s += ", " + std::to_string(failed_) + " failed";
    if (reused_) s += ", " + std::to_string(reused_) + " reused";
    if (interrupted_) s += ", " + std::to_string(interrupted_) + " interrupted";
    const size_t left = g_stop.load() ? 0 : total_ - done_;
    // Mean time of a run that did work, the runs left shared among the workers.
    if (left && worked_)
      s += ", ETA " +
           duration(worked_seconds_ / static_cast<double>(worked_) * static_cast<double>(left) /
                    static_cast<double>(std::min(left, workers_)));
    else if (left)
      s += ", ETA ?";
    return s;
  }

  // A whole line, above the bar when there is one.
  void line(const std::string& text) {
    if (bar_) *out_ << "\r\033[K";
    *out_ << text << "\n";
    if (!bar_) out_->flush();
  }

  void draw() {
    if (!bar_) return;
    last_draw_ = Clock::now();
    constexpr size_t kCells = 24;
    const size_t full = total_ ? done_ * kCells / total_ : kCells;
    std::string s = label_ + " [" + std::string(full, '#') + std::string(kCells - full, '.') +
                    "] " + counts() + ", " + duration(elapsed()) + " elapsed";
    if (!note_.empty()) s += "  " + note_;
    const size_t width = terminal_width(out_) - 1;
    if (s.size() > width) s.resize(width);
    *out_ << "\r\033[K" << s << std::flush;
  }

  std::mutex m_;
  std::ostream* out_;
  std::string label_;
  size_t total_, workers_;
  bool bar_;
  Clock::time_point start_, last_draw_{};
  size_t done_ = 0, failed_ = 0, reused_ = 0, interrupted_ = 0, worked_ = 0;
  double worked_seconds_ = 0;
  std::string note_;
};

// The progress of the execute_jobs running now, for progress_note.
std::mutex g_active_mutex;
Progress* g_active = nullptr;

class ActiveProgress {
 public:
  explicit ActiveProgress(Progress* p) {
    std::lock_guard<std::mutex> lock(g_active_mutex);
    if (!g_active) {
      g_active = p;
      mine_ = true;
    }
  }
  ~ActiveProgress() {
    std::lock_guard<std::mutex> lock(g_active_mutex);
    if (mine_) g_active = nullptr;
  }
  ActiveProgress(const ActiveProgress&) = delete;
  ActiveProgress& operator=(const ActiveProgress&) = delete;

 private:
  bool mine_ = false;
};

// --- running jobs -------------------------------------------------------------------------

struct Ran {
  JobOutcome outcome;
  double seconds = 0;
  int rank = 0;  // that ran it
};

Ran run_job(const Job& job) {
  Ran r;
  r.outcome.id = job.id;
  const auto start = Clock::now();
  try {
    r.outcome.summary = job.run();
    r.outcome.ok = true;
  } catch (const std::exception& e) {
    r.outcome.error = e.what();
  } catch (...) {
    r.outcome.error = "unknown exception";
  }
  // A job that gave up because a stop was requested is interrupted, not failed: it is redone
  // on resume.
  if (!r.outcome.ok && stop_requested() && r.outcome.error.rfind(kInterrupted, 0) != 0)
    r.outcome.error = std::string(kInterrupted) + ": " + r.outcome.error;
  r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

// The jobs' shared state: which to hand out next, what came back.
class Board {
 public:
  Board(const std::vector<Job>& jobs, Progress& progress)
      : jobs_(jobs), progress_(progress), outcomes_(jobs.size()), finished_(jobs.size(), false) {}

  // The next job to run, or -1 when there is none or a stop was requested.
  int64_t take() {
    std::lock_guard<std::mutex> lock(m_);
    if (g_stop.load() || next_ >= jobs_.size()) return -1;
    ++running_;
    return static_cast<int64_t>(next_++);
  }

  void record(size_t index, Ran ran) {
    ran.outcome.id = jobs_[index].id;  // not sent over MPI: the index says it
    progress_.finished(ran.outcome, ran.seconds, ran.rank);
    std::lock_guard<std::mutex> lock(m_);
    outcomes_[index] = std::move(ran.outcome);
    outcomes_[index].id = jobs_[index].id;
    finished_[index] = true;
    --running_;
    cv_.notify_all();
  }

  void worker_exited() {
    std::lock_guard<std::mutex> lock(m_);
    --workers_;
    cv_.notify_all();
  }
  void worker_started() {
    std::lock_guard<std::mutex> lock(m_);
    ++workers_;
  }

  // Waits up to `timeout` for local workers to finish; true when none is left.
  bool wait_workers(std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(m_);
    return cv_.wait_for(lock, timeout, [&] { return workers_ == 0; });
  }
  size_t running() {
    std::lock_guard<std::mutex> lock(m_);
    return running_;
  }

  // Every outcome, the jobs never run as interrupted.
  std::vector<JobOutcome> outcomes() {
    std::lock_guard<std::mutex> lock(m_);
    for (size_t i = 0; i < jobs_.size(); ++i)
      if (!finished_[i])
        outcomes_[i] = JobOutcome{jobs_[i].id, false, "",
                                  std::string(kInterrupted) + ": not started (resume runs it)"};
    return outcomes_;
  }

  const Job& job(size_t i) const { return jobs_[i]; }

 private:
  const std::vector<Job>& jobs_;
  Progress& progress_;
  std::mutex m_;
  std::condition_variable cv_;
  size_t next_ = 0, running_ = 0, workers_ = 0;
  std::vector<JobOutcome> outcomes_;
  std::vector<bool> finished_;
};

// `count` threads taking jobs from the board until none is left.
std::vector<std::thread> start_workers(Board& board, size_t count) {
  std::vector<std::thread> threads;
  for (size_t t = 0; t < count; ++t) {
    board.worker_started();
    threads.emplace_back([&board] {
      for (int64_t i; (i = board.take()) >= 0;) {
        const auto index = static_cast<size_t>(i);
        board.record(index, run_job(board.job(index)));
      }
      board.worker_exited();
    });
  }
  return threads;
}

// The waiting thread's chores: redraw the clock, announce a stop once.
class Watch {
 public:
  Watch(Board& board, Progress& progress) : board_(board), progress_(progress) {}
  void poll() {
    progress_.tick();
    if (g_stop.load() && !announced_) {
      announced_ = true;
      progress_.stopping(board_.running());
    }
  }

 private:
  Board& board_;
  Progress& progress_;
  bool announced_ = false;
};

std::string threads_text(size_t n) { return std::to_string(n) + " thread" + (n == 1 ? "" : "s"); }

std::vector<JobOutcome> execute_local(const std::vector<Job>& jobs, const ExecOptions& opt,
                                      size_t threads) {
  const size_t workers = std::max<size_t>(1, std::min(threads, jobs.size()));
  Progress progress(opt.progress, opt.label, jobs.size(), workers);
  ActiveProgress active(&progress);
  SignalScope signals;
  Board board(jobs, progress);
  progress.begin(threads_text(workers));
  std::vector<std::thread> pool = start_workers(board, workers);
  Watch watch(board, progress);
  while (!board.wait_workers(std::chrono::milliseconds(200))) watch.poll();
  for (auto& t : pool) t.join();
  watch.poll();  // a stop that came after the last wait is still announced
  progress.end();
  return board.outcomes();
}

// --- MPI ----------------------------------------------------------------------------------

bool launched_by_mpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK") || std::getenv("PMI_RANK");
}

int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  if (!v) return fallback;
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  return end != v && n > 0 && n < 1 << 20 ? static_cast<int>(n) : fallback;
}

#ifdef LITHE_WITH_MPI

constexpr int kTagRequest = 1;
constexpr int kTagReply = 1000;  // + the asking thread's number

// What a worker thread sends rank 0: the outcome of its last job (index -1: none yet) and a
// request for the next.
struct Message {
  int64_t index = -1;
  int32_t thread = 0;
  bool stopping = false;
  double seconds = 0;
  JobOutcome outcome;
};

template <class T>
void put(std::string& buf, const T& v) {
  buf.append(reinterpret_cast<const char*>(&v), sizeof v);
}
void put_text(std::string& buf, const std::string& s) {
  put(buf, static_cast<uint64_t>(s.size()));
  buf.append(s);
}
template <class T>
T get(const std::string& buf, size_t& at) {
  T v{};
  if (at + sizeof v > buf.size()) throw std::runtime_error("truncated MPI message");
  std::memcpy(&v, buf.data() + at, sizeof v);
  at += sizeof v;
  return v;
}
std::string get_text(const std::string& buf, size_t& at) {
  const auto n = get<uint64_t>(buf, at);
  if (at + n > buf.size()) throw std::runtime_error("truncated MPI message");
  std::string s = buf.substr(at, n);
  at += n;
  return s;
}

std::string encode(const Message& m) {
  std::string buf;
  put(buf, m.index);
  put(buf, m.thread);
  put(buf, static_cast<uint8_t>(m.stopping));
  put(buf, static_cast<uint8_t>(m.outcome.ok));
  put(buf, m.seconds);
  put_text(buf, m.outcome.summary);
  put_text(buf, m.outcome.error);
  return buf;
}

Message decode(const std::string& buf) {
  Message m;
  size_t at = 0;
  m.index = get<int64_t>(buf, at);
  m.thread = get<int32_t>(buf, at);
  m.stopping = get<uint8_t>(buf, at) != 0;
  m.outcome.ok = get<uint8_t>(buf, at) != 0;
  m.seconds = get<double>(buf, at);
  m.outcome.summary = get_text(buf, at);
  m.outcome.error = get_text(buf, at);
  return m;
}

// Rank 0's outcomes to every rank (a barrier too: every job of the batch has finished when it
// returns), so a study's next batch can be planned from them on every rank alike.
std::vector<JobOutcome> share_outcomes(std::vector<JobOutcome> outcomes, size_t count) {
  std::string buf;
  if (g_rank == 0)
    for (const auto& o : outcomes) {
      put(buf, static_cast<uint8_t>(o.ok));
      put_text(buf, o.id);
      put_text(buf, o.summary);
      put_text(buf, o.error);
    }
  uint64_t size = buf.size();
  MPI_Bcast(&size, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  buf.resize(size);
  MPI_Bcast(buf.data(), static_cast<int>(size), MPI_BYTE, 0, MPI_COMM_WORLD);
  if (g_rank == 0) return outcomes;
  std::vector<JobOutcome> all(count);
  size_t at = 0;
  for (auto& o : all) {
    o.ok = get<uint8_t>(buf, at) != 0;
    o.id = get_text(buf, at);
    o.summary = get_text(buf, at);
    o.error = get_text(buf, at);
  }
  return all;
}

uint64_t fnv1a(const std::vector<Job>& jobs) {
  uint64_t h = 1469598103934665603ull;
  for (const auto& j : jobs) {
    for (unsigned char c : j.id + "\n") {
      h ^= c;
      h *= 1099511628211ull;
    }
  }
  return h;
}

// A worker rank's thread: asks rank 0 for jobs until told there are none.
void remote_worker(const std::vector<Job>& jobs, int32_t thread) {
  Message m;
  m.thread = thread;
  while (true) {
    m.stopping = g_stop.load();
    const std::string buf = encode(m);
    MPI_Send(buf.data(), static_cast<int>(buf.size()), MPI_BYTE, 0, kTagRequest, MPI_COMM_WORLD);
    int64_t next = -1;
    MPI_Recv(&next, 1, MPI_INT64_T, 0, kTagReply + thread, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (next < 0 || static_cast<size_t>(next) >= jobs.size()) return;
    Ran r = run_job(jobs[static_cast<size_t>(next)]);
    m.index = next;
    m.seconds = r.seconds;
    m.outcome = std::move(r.outcome);
  }
}

std::vector<JobOutcome> execute_mpi(const std::vector<Job>& jobs, const ExecOptions& opt,
                                    size_t threads) {
  // Worker ranks need MPI from several threads at once for a pool of their own.
  const size_t mine = g_rank == 0 || g_thread_multiple ? threads : 1;
  // Every rank must have built the same jobs (same spec, same lithe): compared before any runs.
  int64_t here[3] = {static_cast<int64_t>(mine), static_cast<int64_t>(jobs.size()),
                     static_cast<int64_t>(fnv1a(jobs))};
  std::vector<int64_t> all(g_rank == 0 ? 3 * static_cast<size_t>(g_size) : 0);
  MPI_Gather(here, 3, MPI_INT64_T, all.data(), 3, MPI_INT64_T, 0, MPI_COMM_WORLD);

  if (g_rank != 0) {
    SignalScope signals;
    if (mine == 1) {
      remote_worker(jobs, 0);
    } else {
      std::vector<std::thread> pool;
      for (size_t t = 0; t < mine; ++t)
        pool.emplace_back([&jobs, t] { remote_worker(jobs, static_cast<int32_t>(t)); });
      for (auto& t : pool) t.join();
    }
    return share_outcomes({}, jobs.size());
  }

  size_t remote = 0;
  for (int r = 1; r < g_size; ++r) {
    const auto* row = &all[3 * static_cast<size_t>(r)];
    if (row[1] != here[1] || row[2] != here[2]) {
      std::cerr << "error: MPI rank " << r << " built " << row[1] << " jobs, rank 0 built "
                << here[1] << (row[1] == here[1] ? " with other ids" : "")
                << ": every rank must run the same spec with the same lithe\n";
      MPI_Abort(MPI_COMM_WORLD, 2);
    }
    remote += static_cast<size_t>(row[0]);
  }
  const size_t local = std::min(threads, jobs.size());
  Progress progress(opt.progress, opt.label, jobs.size(), local + remote);
  ActiveProgress active(&progress);
  SignalScope signals;
  Board board(jobs, progress);
  progress.begin(std::to_string(g_size) + " MPI ranks, " + threads_text(local + remote));
  std::vector<std::thread> pool = start_workers(board, local);
  Watch watch(board, progress);
  // Rank 0's main thread serves the other ranks; it polls (and sleeps) rather than blocking in
  // MPI_Recv, which would spin a core away from the runs.
  bool locals_done = local == 0;
  while (remote > 0 || !locals_done) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagRequest, MPI_COMM_WORLD, &flag, &status);
    if (!flag) {
      locals_done = board.wait_workers(std::chrono::milliseconds(2));
      watch.poll();
      continue;
    }
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    std::string buf(static_cast<size_t>(count), '\0');
    MPI_Recv(buf.data(), count, MPI_BYTE, status.MPI_SOURCE, kTagRequest, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    Message m = decode(buf);
    // A rank that was signalled stops the whole study: its job is going down.
    if (m.stopping) g_stop.store(true);
    if (m.index >= 0)
      board.record(static_cast<size_t>(m.index), Ran{m.outcome, m.seconds, status.MPI_SOURCE});
    const int64_t next = board.take();
    if (next < 0) --remote;
    MPI_Send(&next, 1, MPI_INT64_T, status.MPI_SOURCE, kTagReply + m.thread, MPI_COMM_WORLD);
  }
  for (auto& t : pool) t.join();
  watch.poll();  // a stop that came after the last wait is still announced
  progress.end();
  return share_outcomes(board.outcomes(), jobs.size());
}

#endif  // LITHE_WITH_MPI

}  // namespace

bool is_interrupted(const JobOutcome& o) { return !o.ok && o.error.rfind(kInterrupted, 0) == 0; }

bool stop_requested() { return g_stop.load(); }
void request_stop() { g_stop.store(true); }
void clear_stop() { g_stop.store(false); }

void progress_note(const std::string& line) {
  std::lock_guard<std::mutex> lock(g_active_mutex);
  if (g_active) g_active->note(line);
}

int default_threads() {
  const int hw = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  int cores = hw;
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) cores = std::max(1, CPU_COUNT(&set));
  // Bound to fewer cores than the machine has (mpirun, Slurm, taskset): those are this
  // process's. Otherwise the ranks on this node share the machine.
  if (cores < hw) return cores;
  return std::max(1, cores / (g_mpi ? env_int("OMPI_COMM_WORLD_LOCAL_SIZE", 1) : 1));
}

std::vector<JobOutcome> execute_jobs(const std::vector<Job>& jobs, const ExecOptions& options) {
  const size_t threads =
      static_cast<size_t>(options.threads > 0 ? options.threads : default_threads());
#ifdef LITHE_WITH_MPI
  if (g_mpi && g_size > 1) return execute_mpi(jobs, options, threads);
#endif
  return execute_local(jobs, options, threads);
}

bool writes_results() { return g_rank == 0; }
int mpi_rank() { return g_rank; }
int mpi_size() { return g_size; }

MpiSession::MpiSession(int* argc, char*** argv) {
  if (!launched_by_mpi()) return;
#ifdef LITHE_WITH_MPI
  int provided = MPI_THREAD_SINGLE;
  MPI_Init_thread(argc, argv, MPI_THREAD_MULTIPLE, &provided);
  g_mpi = true;
  g_thread_multiple = provided >= MPI_THREAD_MULTIPLE;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
#else
  (void)argc;
  (void)argv;
  const int size = env_int("OMPI_COMM_WORLD_SIZE", env_int("PMI_SIZE", 1));
  if (size > 1) {
    // Each rank would run the whole study into the same folder.
    std::fprintf(stderr,
                 "error: this lithe was built without MPI (LITHE_WITH_MPI=OFF), but was started "
                 "as one of %d MPI ranks; run it without mpirun, or build it with Open MPI "
                 "installed (docs/cluster.md)\n",
                 size);
    std::exit(2);
  }
#endif
}

MpiSession::~MpiSession() {
#ifdef LITHE_WITH_MPI
  if (g_mpi) MPI_Finalize();
  g_mpi = false;
#endif
}

void abort_ranks(int code) {
#ifdef LITHE_WITH_MPI
  if (g_mpi && g_size > 1) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  (void)code;
}

}  // namespace lithe::study
