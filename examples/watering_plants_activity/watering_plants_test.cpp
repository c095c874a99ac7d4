// The activity's own test: lithe's activity conformance suite on the raw data the plugin
// gives (the host completes it later: display names, options, texts), with no test
// framework. The full suite on the completed activity runs through the installed lithe
// (`lithe activity check`, registered by lithe_add_plugin_test in CMakeLists.txt).
#include <iostream>

#include <lithe/testing/conformance.h>

#include "watering_plants.h"

int main() {
  const WateringPlantsActivity activity(
      lithe::Params::with_defaults(WateringPlantsActivity::info().params));
  lithe::testing::ActivityCheck raw;
  raw.expect_completed = false;
  const auto report = lithe::testing::check_activity(activity.data(), raw);
  std::cout << report.text() << "\n";
  return report.ok() ? 0 : 1;
}
