// lithe SDK errors: the exception types plugin code throws and host code catches.
//
// Inside a plugin, throw any of these (or any std::exception); the generated C wrapper turns it
// into a status code plus message, so nothing is thrown across the library boundary. On the
// host side, the proxies in bridge.h turn a failed call back into lithe::PluginError.
#ifndef LITHE_SDK_ERROR_H_
#define LITHE_SDK_ERROR_H_

#include <stdexcept>
#include <string>

#include "lithe/sdk/abi.h"

namespace lithe {

// Base of every lithe error; carries the lithe_status code the C boundary uses.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message, lithe_status code = LITHE_ERROR_RUNTIME)
      : std::runtime_error(message), code_(code) {}
  lithe_status code() const { return code_; }

 private:
  lithe_status code_;
};

// A parameter, action or input the caller got wrong.
class InvalidArgument : public Error {
 public:
  explicit InvalidArgument(const std::string& m) : Error(m, LITHE_ERROR_INVALID_ARGUMENT) {}
};

// A call that is not allowed in the current state (step before reset, after the episode ended).
class StateError : public Error {
 public:
  explicit StateError(const std::string& m) : Error(m, LITHE_ERROR_STATE) {}
};

// An optional capability the plugin does not provide.
class Unsupported : public Error {
 public:
  explicit Unsupported(const std::string& m) : Error(m, LITHE_ERROR_UNSUPPORTED) {}
};

// A failure reported by a plugin through the C boundary, seen from the caller's side.
// what() is "<kind> '<name>': <plugin's message>".
class PluginError : public Error {
 public:
  PluginError(const std::string& plugin, const std::string& message, lithe_status code)
      : Error(plugin + ": " + message, code), plugin_(plugin), plugin_message_(message) {}
  const std::string& plugin() const { return plugin_; }
  const std::string& plugin_message() const { return plugin_message_; }

 private:
  std::string plugin_;
  std::string plugin_message_;
};

}  // namespace lithe

#endif  // LITHE_SDK_ERROR_H_
