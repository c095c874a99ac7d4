#include "activity_loader.h"

#include "lithe/study/run.h"

namespace lithe::runner {

ActivityData load_activity(const host::Registry& registry, const std::string& name) {
  return study::load_activity(registry, name);
}

}  // namespace lithe::runner
