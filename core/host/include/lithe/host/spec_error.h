// Errors in user input (YAML specs, command-line overrides) that point at where the mistake is.
#ifndef LITHE_HOST_SPEC_ERROR_H_
#define LITHE_HOST_SPEC_ERROR_H_

#include <string>
#include <vector>

#include "lithe/sdk/error.h"

namespace lithe::host {

struct SourceLocation {
  std::string file;         // "" when the input did not come from a file (e.g. --set)
  int line = 0;             // 1-based; 0 = unknown
  int column = 0;           // 1-based; 0 = unknown
  std::string str() const;  // "file:line:col", "file", or "<input>"
};

// what() = "<file>:<line>:<col>: <key.path>: <message>"
class SpecError : public Error {
 public:
  SpecError(SourceLocation where, std::string key_path, std::string message);
  const SourceLocation& where() const { return where_; }
  const std::string& key_path() const { return key_path_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string key_path_;
  std::string message_;
};

// Loading a plugin library failed: what() names the file and the reason.
class LoadError : public Error {
 public:
  LoadError(const std::string& path, const std::string& reason)
      : Error(path + ": " + reason, LITHE_ERROR_INVALID_ARGUMENT), path_(path), reason_(reason) {}
  const std::string& path() const { return path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string path_;
  std::string reason_;
};

}  // namespace lithe::host

#endif  // LITHE_HOST_SPEC_ERROR_H_
