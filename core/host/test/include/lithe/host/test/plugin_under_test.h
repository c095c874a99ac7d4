// The plugin a test was built for (lithe_add_test ... PLUGINS <target> defines LITHE_PLUGIN_FILE),
// opened from its built .so through the loader's checks, as a third party's plugin is.
#ifndef LITHE_HOST_TEST_PLUGIN_UNDER_TEST_H_
#define LITHE_HOST_TEST_PLUGIN_UNDER_TEST_H_

#include "lithe/host/library.h"
#include "lithe/host/registry.h"

#ifndef LITHE_PLUGIN_FILE
#error "LITHE_PLUGIN_FILE: build the test with lithe_add_test(... PLUGINS <one plugin target>)"
#endif

namespace lithe::host::test {

// A registry holding only that plugin.
inline Registry plugin_under_test() {
  Registry registry;
  registry.add(PluginLibrary::open(LITHE_PLUGIN_FILE));
  return registry;
}

}  // namespace lithe::host::test

#endif  // LITHE_HOST_TEST_PLUGIN_UNDER_TEST_H_
