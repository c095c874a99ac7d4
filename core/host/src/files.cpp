#include "lithe/host/files.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "sha256.h"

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

size_t remove_stale_temporaries(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return 0;
  std::vector<fs::path> stale;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    const size_t at = n.rfind(".tmp.");
    if (at == std::string::npos || at == 0) continue;
    const std::string digits = n.substr(at + 5);
    if (digits.empty() || digits.size() > 9 ||
        digits.find_first_not_of("0123456789") != std::string::npos)
      continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    // ESRCH: no such process. EPERM: it exists (another user's), so its file stays.
    if (pid > 0 && ::kill(pid, 0) != 0 && errno == ESRCH) stale.push_back(e.path());
  }
  size_t removed = 0;
  for (const auto& p : stale) removed += fs::remove(p, ec) ? 1 : 0;
  return removed;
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

// Reads `path` in pieces into `sink`.
template <class Sink>
void read_file(const fs::path& path, Sink&& sink) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read " + path.string());
  std::vector<char> buf(1 << 16);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    sink(std::string_view(buf.data(), static_cast<size_t>(in.gcount())));
  }
  if (in.bad()) throw Error("cannot read " + path.string());
}

// The regular files below a folder, by relative name.
std::vector<fs::path> files_below(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files.push_back(e.path());
  return files;
}

constexpr std::string_view kSha256 = "sha256:";

std::string sha256_file(const fs::path& path) {
  Sha256 h;
  read_file(path, [&](std::string_view b) { h.update(b); });
  return h.hex_digest();
}

// A folder's SHA-256 is that of its `sha256sum` listing: "<digest>  <relative name>\n" per
// file, sorted by name byte for byte (LC_ALL=C sort), so standard tools can recompute it.
std::string sha256_folder(const fs::path& dir) {
  std::vector<std::string> lines;
  for (const auto& f : files_below(dir)) lines.push_back(fs::relative(f, dir).generic_string());
  std::sort(lines.begin(), lines.end());
  Sha256 h;
  for (const auto& name : lines) h.update(sha256_file(dir / name) + "  " + name + "\n");
  return h.hex_digest();
}

// What lithe wrote before: FNV-1a 64's prime with an offset basis one digit short of the
// standard 14695981039346656037, as 16 hex digits. Only read, so older folders still verify.
namespace legacy {
constexpr uint64_t kOffset = 1469598103934665603ull, kPrime = 1099511628211ull;

uint64_t fnv(uint64_t h, std::string_view bytes) {
  for (unsigned char c : bytes) h = (h ^ c) * kPrime;
  return h;
}

uint64_t fnv_file(uint64_t h, const fs::path& path) {
  read_file(path, [&](std::string_view b) { h = fnv(h, b); });
  return h;
}

std::string hex(uint64_t h) {
  static const char* digits = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, h >>= 4) s[static_cast<size_t>(i)] = digits[h & 15];
  return s;
}

std::string checksum(const fs::path& path) {
  if (!fs::is_directory(path)) return hex(fnv_file(kOffset, path));
  std::vector<fs::path> files = files_below(path);
  std::sort(files.begin(), files.end());
  uint64_t h = kOffset;
  for (const auto& f : files) {
    h = fnv(h, fs::relative(f, path).generic_string());
    h = fnv(h, std::string_view("\0", 1));
    h = fnv_file(h, f);
  }
  return hex(h);
}

bool is_checksum(std::string_view s) {
  return s.size() == 16 && std::all_of(s.begin(), s.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}
}  // namespace legacy

bool known_algorithm(std::string_view recorded) {
  return recorded.substr(0, kSha256.size()) == kSha256 || legacy::is_checksum(recorded);
}

void check_algorithm(std::string_view recorded, const std::string& what) {
  if (!known_algorithm(recorded))
    throw Error("cannot verify " + what + ": its recorded checksum '" +
                std::string(recorded.substr(0, 80)) +
                "' names no algorithm this lithe reads (sha256:<64 hex digits>, or the 16 hex "
                "digits earlier versions wrote)");
}

}  // namespace

std::string checksum_text(std::string_view text) {
  Sha256 h;
  h.update(text);
  return std::string(kSha256) + h.hex_digest();
}

std::string checksum(const fs::path& path) {
  return std::string(kSha256) + (fs::is_directory(path) ? sha256_folder(path) : sha256_file(path));
}

std::string checksum_text(std::string_view text, std::string_view like) {
  check_algorithm(like, "a text");
  if (!legacy::is_checksum(like)) return checksum_text(text);
  return legacy::hex(legacy::fnv(legacy::kOffset, text));
}

std::string checksum(const fs::path& path, std::string_view like) {
  check_algorithm(like, path.string());
  return legacy::is_checksum(like) ? legacy::checksum(path) : checksum(path);
}

TextChecksum::TextChecksum(std::string text)
    : text_(std::make_shared<const std::string>(std::move(text))), sum_(checksum_text(*text_)) {}

bool TextChecksum::matches(std::string_view recorded) const {
  return text_ && known_algorithm(recorded) && checksum_text(*text_, recorded) == recorded;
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
