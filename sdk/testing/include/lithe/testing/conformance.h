// lithe SDK conformance suites: what every plugin of a kind must do, checked the same way for
// in-tree and third-party plugins (in the spirit of Gymnasium's check_env and OpenSpiel's
// RandomSimTest). Each check returns a Report; a plugin's own test asserts report.ok() and
// prints report.text() on failure. No test framework is assumed.
//
//   auto report = lithe::testing::check_simulator([&] { return make_my_sim(); });
//   REQUIRE(report.ok());   // Catch2; or ASSERT_TRUE / assert / if (!ok) return 1
#ifndef LITHE_TESTING_CONFORMANCE_H_
#define LITHE_TESTING_CONFORMANCE_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lithe/sdk/activity.h"
#include "lithe/sdk/encoder.h"
#include "lithe/sdk/learner.h"
#include "lithe/sdk/simulator.h"
#include "lithe/sdk/validate.h"

namespace lithe::testing {

// Checks made and the ones that failed (the SDK's class, shared with validate_activity).
using Report = CheckReport;

struct SimulatorCheck {
  int episodes = 4;                    // random episodes played
  uint64_t seed = 1;                   // base seed
  bool expect_seed_variation = false;  // different seeds must give different first states
  bool expect_text = true;             // state and goal text must be non-empty when asked for
};

// Plays random episodes (executable and non-executable actions) and checks the contract:
// spaces, step-before-reset, mask agreement, unchanged state after non-executable actions,
// termination/truncation and the step after them, bad actions, observation parts, and
// determinism (same seed and actions on a fresh instance give identical results).
Report check_simulator(const std::function<std::unique_ptr<Simulator>()>& make,
                       const SimulatorCheck& options = {});

// What check_activity checks against (lithe/sdk/validate.h).
using ActivityCheck = ActivityRules;

// Structural checks of an activity as simulators receive it: known predicates and operators,
// goal depth (at most 512), unique names, indices in range, arities, bound variables,
// quantified categories that exist, introduced categories with valid fields, known categories,
// options, texts. Wraps lithe::check_activity_data (lithe/sdk/validate.h).
Report check_activity(const ActivityData& activity, const ActivityCheck& options);
Report check_activity(const ActivityData& activity, bool expect_completed = true);

// Fixed dimension, determinism, batch equals single calls, finite values, every two different
// texts differ, (if offered) sparse equals dense, and (if it needs fitting) fitting twice on the
// same corpus gives the same encoder. An encoder that needs fitting is fitted on `corpus` first.
Report check_encoder(Encoder& encoder, const std::vector<std::string>& corpus = {});

struct LearnerCheck {
  uint64_t episodes = 3;          // training budget for the check
  std::string scratch_dir = ".";  // where save/load writes its file
  // Transfer: the policy trained on `envs` is loaded with init_from into a fresh learner under
  // each of `transfer_options`, which then trains and acts on `transfer_envs`, an action space
  // of another size (default: Switches with 6 lights; the default `envs` have 4).
  EnvSource* transfer_envs = nullptr;
  std::vector<Params> transfer_options{Params{}};
  // A learner without transfer throws lithe::Unsupported from init_from; true makes that a
  // failure.
  bool expect_transfer = false;
};

// Trains briefly, checks callbacks (episode order, early stop), act() stays in the action
// space, and save -> load into a fresh instance gives the same deterministic actions. Then
// init_from: the saved policy into a differently sized action space (train, act in range),
// an undeclared option and a missing file refused with messages naming them.
Report check_learner(const std::function<std::unique_ptr<Learner>()>& make, EnvSource& envs,
                     Encoder& encoder, const LearnerCheck& options = {});

}  // namespace lithe::testing

#endif  // LITHE_TESTING_CONFORMANCE_H_
