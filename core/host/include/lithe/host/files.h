// Writing files so that nothing is lost and nothing is silently wrong: every write, flush and
// close is checked, whole files appear complete or not at all, and a folder can be locked.
//
// Failures throw WriteError, "cannot write FILE: <OS error>".
//
// Test hook: when the environment variable LITHE_TEST_FAIL_WRITES names a file (its last path
// component, e.g. "result.json"), every write to a file of that name through this header fails
// with ENOSPC ("No space left on device"), as on a full disk. Tests use it to check that a
// failed write is reported; it is read on every open, so a test can set it per process.
#ifndef LITHE_HOST_FILES_H_
#define LITHE_HOST_FILES_H_

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "lithe/sdk/error.h"

namespace lithe::host {

class WriteError : public Error {
 public:
  // "cannot write FILE: WHAT"
  WriteError(const std::filesystem::path& file, const std::string& what);
};

// Writes `text` to `path` completely or not at all: a temporary file unique to this process
// beside it, written, fsynced and closed (each checked), renamed over `path`, then the folder
// fsynced so the rename survives a crash. An existing device or pipe (/dev/full) is written in
// place, with every write checked.
void write_file_atomic(const std::filesystem::path& path, std::string_view text);

// Removes the temporaries write_file_atomic left in `dir` (not below it) when a process was
// killed between writing and renaming (`NAME.tmp.PID`), of processes that no longer exist; a
// living process's are its writes in progress and stay. Returns how many it removed.
size_t remove_stale_temporaries(const std::filesystem::path& dir);

// Makes a file or folder tree someone else wrote (a plugin's saved policy) durable: fsyncs every
// file and then the folders. Throws WriteError when it is missing or cannot be synced.
void sync_tree(const std::filesystem::path& path);

// A file written front to back (episodes.csv): every append is written through at once, so a
// killed process keeps what was appended; errors throw WriteError; close() syncs and checks.
class AppendFile {
 public:
  // create: the file is created or truncated. extend: appends follow what it holds (created if
  // missing), e.g. after write_file_atomic put its first part in place whole.
  enum class Mode { create, extend };
  explicit AppendFile(const std::filesystem::path& path, Mode mode = Mode::create);
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;
  void append(std::string_view text);
  void close();

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  bool fail_ = false;  // the test hook names this file
};

// Checksums name their algorithm: "sha256:<64 hex digits>", the SHA-256 (FIPS 180-4) of a file's
// bytes, or for a folder of its `sha256sum` listing (docs/specs.md says how to recompute both with
// standard tools). They find truncated, replaced or swapped files. Throws lithe::Error when the
// path cannot be read.
std::string checksum(const std::filesystem::path& path);
std::string checksum_text(std::string_view text);
// The checksum in the algorithm that `like` (a recorded checksum) names, to compare with it:
// sha256, or the 16 hex digits without a name that lithe wrote before (FNV-1a 64's prime with a
// non-standard offset basis), so older results folders still verify. Throws lithe::Error naming
// `path` when `like` names no algorithm lithe reads.
std::string checksum(const std::filesystem::path& path, std::string_view like);
std::string checksum_text(std::string_view text, std::string_view like);

// A text (a resolved spec) and its checksum, which can be compared with a checksum recorded in
// any algorithm lithe reads. Copies share the text.
class TextChecksum {
 public:
  TextChecksum() = default;
  explicit TextChecksum(std::string text);
  const std::string& str() const { return sum_; }  // in the algorithm lithe writes
  bool matches(std::string_view recorded) const;   // false for an unknown algorithm

 private:
  std::shared_ptr<const std::string> text_;
  std::string sum_;
};

// The whole of a file's bytes. Throws lithe::Error "cannot read FILE: <OS error>" when it cannot
// be opened or read (a missing file is an error, never "").
std::string read_text(const std::filesystem::path& path);

// An exclusive lock on a folder: flock(2) on `<dir>/.lock`, which holds the owner's pid. The
// kernel releases it when the process ends, however it ends, so a stale lock cannot exist.
class FolderLock {
 public:
  // Throws lithe::Error naming the holder's pid when another process holds the lock.
  explicit FolderLock(const std::filesystem::path& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace lithe::host

#endif  // LITHE_HOST_FILES_H_
