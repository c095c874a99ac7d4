// Errors across the boundary: exceptions -> status + message (export side), and the sinks a
// caller passes to collect what the callee reports.
#include <exception>
#include <stdexcept>

#include "lithe/sdk/bridge.h"
#include "lithe/sdk/detail/c_views.h"

namespace lithe::bridge {

void report(lithe_error_sink err, lithe_status code, std::string_view message) {
  if (err.report != nullptr) err.report(err.ctx, code, message.data(), message.size());
}

lithe_status report_current_exception(lithe_error_sink err) noexcept {
  lithe_status code = LITHE_ERROR_RUNTIME;
  try {
    try {
      throw;
    } catch (const Error& e) {
      code = e.code();
      report(err, code, e.what());
    } catch (const std::invalid_argument& e) {
      code = LITHE_ERROR_INVALID_ARGUMENT;
      report(err, code, e.what());
    } catch (const std::exception& e) {
      report(err, code, e.what());
    } catch (...) {
      report(err, code, "unknown exception");
    }
  } catch (...) {
    // The sink itself failed (out of memory); the status code still says what happened.
  }
  return code;
}

lithe_error_sink ErrorCollector::sink() {
  return lithe_error_sink{this, &ErrorCollector::on_report};
}

void ErrorCollector::on_report(void* ctx, lithe_status code, const char* message, uint64_t size) {
  auto* self = static_cast<ErrorCollector*>(ctx);
  self->code_ = code;
  try {
    self->message_.assign(message, size);
  } catch (...) {
    // Out of memory for the message: check() still throws, saying the message was lost.
    self->message_.clear();
  }
}

void ErrorCollector::check(lithe_status status, const std::string& label) const {
  if (status == LITHE_OK) return;
  throw PluginError(label, message_.empty() ? "failed without saying why" : message_, status);
}

lithe_string_sink StringCollector::sink() { return {this, &StringCollector::on_push}; }

void StringCollector::on_push(void* ctx, const char* text, uint64_t size) {
  auto* self = static_cast<StringCollector*>(ctx);
  if (self->error_) return;
  try {
    self->strings_.emplace_back(text, size);
  } catch (...) {
    // Not thrown through the callee's frames; take() rethrows it.
    self->error_ = std::current_exception();
  }
}

std::vector<std::string> StringCollector::take() {
  if (error_) std::rethrow_exception(error_);
  return std::move(strings_);
}

}  // namespace lithe::bridge
