#include "activity_loader.h"

#include <algorithm>

#include "lithe/activity/catalog.h"
#include "lithe/activity/complete.h"
#include "lithe/activity/taxonomy.h"
#include "lithe/sdk/error.h"

namespace lithe::runner {

ActivityData load_activity(const host::Registry& registry, const std::string& name) {
  std::vector<std::string> known;
  for (const auto& plugin : registry.plugins(Kind::Activity)) {
    const auto served = registry.list_activities(plugin->short_name(), {});
    if (std::find(served.begin(), served.end(), name) == served.end()) {
      known.insert(known.end(), served.begin(), served.end());
      continue;
    }
    Params params;
    for (const auto& spec : plugin->params())
      if (spec.name == "activity") params.set("activity", name);
    ActivityData data = registry.make_activity(plugin->short_name(), params)->data();
    static const activity::Taxonomy taxonomy =
        activity::Taxonomy::load(activity::default_taxonomy_file());
    activity::complete_activity(data, &taxonomy);
    return data;
  }
  std::sort(known.begin(), known.end());
  std::string list;
  for (size_t i = 0; i < known.size() && i < 12; ++i) list += (i ? ", " : "") + known[i];
  if (known.size() > 12) list += ", ... (" + std::to_string(known.size()) + " in all)";
  throw InvalidArgument("no activity plugin serves '" + name + "'" +
                        (known.empty() ? std::string("; no activity plugin is loaded")
                                       : "; known activities: " + list));
}

}  // namespace lithe::runner
