#include "lithe/activity/errors.h"

namespace lithe::activity {

std::string location_prefix(const std::string& file, Location where) {
  if (where.line == 0) return file + ": ";
  return file + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) + ": ";
}

BddlError::BddlError(std::string file, Location where, std::string message)
    : InvalidArgument(location_prefix(file, where) + message),
      file_(std::move(file)),
      where_(where),
      message_(std::move(message)) {}

LimitError::LimitError(std::string file, Location where, std::string message)
    : Error(location_prefix(file, where) + std::move(message), LITHE_ERROR_RUNTIME),
      file_(std::move(file)),
      where_(where) {}

}  // namespace lithe::activity
