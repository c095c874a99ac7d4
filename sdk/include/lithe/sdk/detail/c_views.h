// lithe SDK bridge, internal: C views of C++ data and the collectors a caller hands to a callee.
// Used by the host and by the SDK's own proxies; not installed (plugin authors include
// plugin.h only).
#ifndef LITHE_SDK_DETAIL_C_VIEWS_H_
#define LITHE_SDK_DETAIL_C_VIEWS_H_

#include <string>
#include <vector>

#include "lithe/sdk/abi.h"
#include "lithe/sdk/bridge.h"
#include "lithe/sdk/params.h"
#include "lithe/sdk/types.h"

namespace lithe::bridge {

// ---- errors (sdk/src/bridge/errors.cpp) ------------------------------------------------------

// Collects what a callee reports, for the caller to turn into an exception.
class ErrorCollector {
 public:
  lithe_error_sink sink();
  lithe_status code() const { return code_; }
  const std::string& message() const { return message_; }
  // Throws PluginError(label, message, status) when status != LITHE_OK.
  void check(lithe_status status, const std::string& label) const;

 private:
  static void on_report(void* ctx, lithe_status code, const char* message, uint64_t size);
  lithe_status code_ = LITHE_OK;
  std::string message_;
};

// Collects strings pushed through a lithe_string_sink.
class StringCollector {
 public:
  lithe_string_sink sink();
  // The strings, or the exception that stopped collecting them (out of memory).
  std::vector<std::string> take();

 private:
  static void on_push(void* ctx, const char* text, uint64_t size);
  std::vector<std::string> strings_;
  std::exception_ptr error_;
};

// ---- parameters (sdk/src/bridge/c_params.cpp) ------------------------------------------------

// A lithe_params view over a Params (the Params must outlive it).
class CParams {
 public:
  explicit CParams(const Params& params);
  CParams(const CParams&) = delete;
  CParams& operator=(const CParams&) = delete;
  const lithe_params* get() const { return &c_; }

 private:
  std::vector<lithe_param> items_;
  std::vector<std::vector<lithe_str>> string_lists_;
  lithe_params c_{};
};

lithe_value value_to_c(const ParamValue& v, std::vector<lithe_str>& string_list_storage);
ParamValue value_from_c(const lithe_value& v);
ParamSpec spec_from_c(const lithe_param_spec& spec);

// ---- activities (sdk/src/bridge/c_activity.cpp) ----------------------------------------------

// A lithe_activity_desc view over an ActivityData (the data must outlive it).
class CActivity {
 public:
  explicit CActivity(const ActivityData& data);
  CActivity(const CActivity&) = delete;
  CActivity& operator=(const CActivity&) = delete;
  const lithe_activity_desc* get() const { return &c_; }

 private:
  std::vector<lithe_object_desc> objects_;
  std::vector<lithe_str> rooms_;
  std::vector<lithe_str> variables_;
  std::vector<lithe_formula_node> nodes_;
  std::vector<lithe_option> options_;
  std::vector<lithe_category_desc> categories_;
  lithe_activity_desc c_{};
};

// ---- simulator results (sdk/src/bridge/c_step_result.cpp) ------------------------------------

// C views over a Spaces / StepResult (which must outlive the view until the next assign).
class CSpaces {
 public:
  void assign(const Spaces& spaces);
  const lithe_spaces* get() const { return &c_; }

 private:
  std::vector<lithe_str> primitive_names_, object_names_;
  lithe_spaces c_{};
};
// Refuses spaces of another struct_size (docs/abi.md).
Spaces from_c(const lithe_spaces& spaces);

void observation_to_c(const Observation& obs, lithe_observation& out);
void info_to_c(const Info& info, std::vector<lithe_metric>& metric_storage, lithe_info& out);
void observation_from_c(const lithe_observation& obs, Observation& out);
void info_from_c(const lithe_info& info, Info& out);

class CStepResult {
 public:
  void assign(const StepResult& result);
  const lithe_step_result* get() const { return &c_; }

 private:
  std::vector<lithe_metric> metrics_;
  lithe_step_result c_{};
};
// Copies into out, reusing its buffers.
void from_c(const lithe_step_result& result, StepResult& out);

}  // namespace lithe::bridge

#endif  // LITHE_SDK_DETAIL_C_VIEWS_H_
