#include <memory>

#include "lithe/activity/catalog.h"
#include "lithe/activity/complete.h"
#include "lithe/activity/taxonomy.h"
#include "lithe/study/run.h"

namespace lithe::study {

ActivityData load_activity(const host::Registry& registry, const ActivityChoice& choice) {
  auto act = registry.make_activity(choice.plugin.name, choice.plugin.params);
  ActivityData data = act->data();
  // Plugins may leave abilities, options and texts to the host; the taxonomy is read once.
  static const std::shared_ptr<const activity::Taxonomy> taxonomy =
      std::make_shared<const activity::Taxonomy>(
          activity::Taxonomy::load(activity::default_taxonomy_file()));
  activity::complete_activity(data, taxonomy.get());
  return data;
}

}  // namespace lithe::study
