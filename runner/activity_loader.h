// Activities by name, as every command that runs one needs them: the activity plugin that
// serves the name makes it, and lithe completes it (display names, abilities from the
// taxonomy, ground goal options, texts) before any simulator sees it.
#ifndef LITHE_RUNNER_ACTIVITY_LOADER_H_
#define LITHE_RUNNER_ACTIVITY_LOADER_H_

#include <string>

#include "lithe/host/registry.h"
#include "lithe/sdk/activity.h"

namespace lithe::runner {

// Throws InvalidArgument naming the activity and the known ones when no plugin serves it.
ActivityData load_activity(const host::Registry& registry, const std::string& name);

}  // namespace lithe::runner

#endif  // LITHE_RUNNER_ACTIVITY_LOADER_H_
