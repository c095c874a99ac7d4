#include "lithe/host/files.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

namespace lithe::host {

namespace fs = std::filesystem;

WriteError::WriteError(const fs::path& file, const std::string& what)
    : Error("cannot write " + file.string() + ": " + what) {}

namespace {

std::string os_error(int err) { return std::strerror(err); }

// The test hook (files.h): does LITHE_TEST_FAIL_WRITES name this file?
bool injected_failure(const fs::path& path) {
  const char* name = std::getenv("LITHE_TEST_FAIL_WRITES");
  return name != nullptr && *name != '\0' && path.filename() == name;
}

// write(2) until everything is written; false with errno set on failure.
bool write_all(int fd, std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    text.remove_prefix(static_cast<size_t>(n));
  }
  return true;
}

void sync_fd_of(const fs::path& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0) throw WriteError(path, os_error(errno));
  const bool ok = ::fsync(fd) == 0 || errno == EINVAL;  // some folders cannot be synced
  const int err = errno;
  ::close(fd);
  if (!ok) throw WriteError(path, os_error(err));
}

void sync_dir(const fs::path& dir) { sync_fd_of(dir.empty() ? "." : dir, O_RDONLY | O_DIRECTORY); }

}  // namespace

namespace {
// A device or pipe (/dev/full, /dev/stdout) is written in place: renaming over it would replace
// the device node.
void write_in_place(const fs::path& path, std::string_view text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) throw WriteError(path, os_error(errno));
  int err = write_all(fd, text) ? 0 : errno;
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err != 0) throw WriteError(path, os_error(err));
}
}  // namespace

void write_file_atomic(const fs::path& path, std::string_view text) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (!ec && fs::exists(status) && !fs::is_regular_file(status)) {
    if (fs::is_directory(status)) throw WriteError(path, "it is a folder");
    return write_in_place(path, text);
  }
  const fs::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw WriteError(path, os_error(errno));
  bool ok = !injected_failure(path);
  int err = ok ? 0 : ENOSPC;
  if (ok && !write_all(fd, text)) ok = false, err = errno;
  if (ok && ::fsync(fd) != 0) ok = false, err = errno;
  if (::close(fd) != 0 && ok) ok = false, err = errno;
  if (!ok) {
    ::unlink(tmp.c_str());
    throw WriteError(path, os_error(err));
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    err = errno;
    ::unlink(tmp.c_str());
    throw WriteError(path, os_error(err));
  }
  sync_dir(path.parent_path());
}

void sync_tree(const fs::path& path) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw WriteError(path, "it was not written (missing)");
  if (fs::is_directory(status)) {
    for (const auto& e : fs::recursive_directory_iterator(path)) {
      if (e.is_regular_file())
        sync_fd_of(e.path(), O_RDONLY);
      else if (e.is_directory())
        sync_dir(e.path());
    }
    sync_dir(path);
  } else {
    sync_fd_of(path, O_RDONLY);
  }
  sync_dir(path.parent_path());
}

AppendFile::AppendFile(const fs::path& path, Mode mode)
    : path_(path), fail_(injected_failure(path)) {
  const int how = mode == Mode::extend ? O_APPEND : O_TRUNC;
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | how | O_CLOEXEC, 0644);
  if (fd_ < 0) throw WriteError(path, os_error(errno));
}

AppendFile::~AppendFile() {
  if (fd_ >= 0) ::close(fd_);
}

void AppendFile::append(std::string_view text) {
  if (fail_) throw WriteError(path_, os_error(ENOSPC));
  if (!write_all(fd_, text)) throw WriteError(path_, os_error(errno));
}

void AppendFile::close() {
  if (fd_ < 0) return;
  int err = ::fsync(fd_) == 0 ? 0 : errno;
  if (::close(fd_) != 0 && err == 0) err = errno;
  fd_ = -1;
  if (err != 0) throw WriteError(path_, os_error(err));
  sync_dir(path_.parent_path());
}

namespace {
constexpr uint64_t kFnvOffset = 1469598103934665603ull, kFnvPrime = 1099511628211ull;

uint64_t fnv1a(uint64_t h, std::string_view bytes) {
  for (unsigned char c : bytes) h = (h ^ c) * kFnvPrime;
  return h;
}

uint64_t fnv1a_file(uint64_t h, const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read " + path.string());
  std::vector<char> buf(1 << 16);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    h = fnv1a(h, std::string_view(buf.data(), static_cast<size_t>(in.gcount())));
  }
  if (in.bad()) throw Error("cannot read " + path.string());
  return h;
}

std::string hex(uint64_t h) {
  static const char* digits = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, h >>= 4) s[static_cast<size_t>(i)] = digits[h & 15];
  return s;
}
}  // namespace

std::string checksum_text(std::string_view text) { return hex(fnv1a(kFnvOffset, text)); }

std::string checksum(const fs::path& path) {
  if (!fs::is_directory(path)) return hex(fnv1a_file(kFnvOffset, path));
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(path))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());  // a folder's checksum does not depend on listing order
  uint64_t h = kFnvOffset;
  for (const auto& f : files) {
    h = fnv1a(h, fs::relative(f, path).generic_string());
    h = fnv1a(h, std::string_view("\0", 1));
    h = fnv1a_file(h, f);
  }
  return hex(h);
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read " + path.string() + ": " + os_error(errno));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw Error("cannot read " + path.string() + ": " + os_error(errno));
  return text;
}

FolderLock::FolderLock(const fs::path& dir) {
  const fs::path file = dir / ".lock";
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw Error("cannot lock " + dir.string() + ": " + file.string() + ": " + os_error(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    std::string holder;
    char buf[32] = {};
    if (::pread(fd_, buf, sizeof(buf) - 1, 0) > 0) holder = buf;
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw Error("the results folder " + dir.string() + " is in use by process " +
                  (holder.empty() ? "(unknown pid)" : holder) +
                  " (another lithe run); wait for it to finish or choose another --out");
    throw Error("cannot lock " + dir.string() + ": " + os_error(err));
  }
  // Ours now: record who holds it, for the message another process prints.
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    throw WriteError(file, os_error(err));
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the flock
}

}  // namespace lithe::host
