#include "lithe/host/spec_error.h"

namespace lithe::host {

std::string SourceLocation::str() const {
  if (file.empty() && line == 0) return "<input>";
  std::string s = file.empty() ? "<input>" : file;
  if (line > 0) s += ":" + std::to_string(line);
  if (column > 0) s += ":" + std::to_string(column);
  return s;
}

SpecError::SpecError(SourceLocation where, std::string key_path, std::string message)
    : Error(where.str() + ": " + (key_path.empty() ? "" : key_path + ": ") + message,
            LITHE_ERROR_INVALID_ARGUMENT),
      where_(std::move(where)),
      key_path_(std::move(key_path)),
      message_(std::move(message)) {}

}  // namespace lithe::host
