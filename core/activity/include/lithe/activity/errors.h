// Errors of lithe_activity. Both kinds point into the BDDL source:
// what() = "<file>:<line>:<col>: <message>" ("<file>: <message>" without a position).
#ifndef LITHE_ACTIVITY_ERRORS_H_
#define LITHE_ACTIVITY_ERRORS_H_

#include <cstdint>
#include <string>

#include "lithe/sdk/error.h"

namespace lithe::activity {

// 1-based line and column (columns count bytes; a tab is one column). 0 = unknown.
struct Location {
  uint32_t line = 0;
  uint32_t column = 0;
};

// "<file>:<line>:<col>: " or "<file>: ".
std::string location_prefix(const std::string& file, Location where);

// The definition is wrong: syntax, names, arities, or a goal upstream bddl cannot ground. The
// message says what was expected and what was found.
class BddlError : public InvalidArgument {
 public:
  BddlError(std::string file, Location where, std::string message);
  const std::string& file() const { return file_; }
  Location where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  Location where_;
  std::string message_;
};

// The definition is valid but expanding it would exceed one of lithe's limits (the option cap,
// the size of the expanded goal), where upstream bddl would try and exhaust memory or time.
class LimitError : public Error {
 public:
  LimitError(std::string file, Location where, std::string message);
  const std::string& file() const { return file_; }
  Location where() const { return where_; }

 private:
  std::string file_;
  Location where_;
};

}  // namespace lithe::activity

#endif  // LITHE_ACTIVITY_ERRORS_H_
