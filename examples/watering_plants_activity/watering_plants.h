// watering_plants: an activity written out of tree against the installed SDK only, that
// brings objects lithe's category table does not have.
//
// Two potted plants stand on the living-room floor and the watering can sits in the kitchen
// sink. The goal: both plants and the can on the plant stand by the window. The watering can
// and the plant stand are categories this activity introduces
// (ActivityData::introduced_categories, with the category table's fields: size, mass, roles,
// shape); the plants, the sink and the floors come from lithe's table.
//
// Version history: 1.0.0 first version.
#ifndef WATERING_PLANTS_H_
#define WATERING_PLANTS_H_

#include <lithe/sdk/activity.h>
#include <lithe/sdk/plugin.h>

class WateringPlantsActivity : public lithe::Activity {
 public:
  static lithe::PluginInfo info();
  explicit WateringPlantsActivity(const lithe::Params& params);
  const lithe::ActivityData& data() const override { return data_; }

 private:
  lithe::ActivityData data_;
};

#endif  // WATERING_PLANTS_H_
