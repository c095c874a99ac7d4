// Sampling poses (docs/simbody.md "Initial states", "Primitives"): where a group of bodies can
// rest in the regions of a support (tops, cavities, the floor beneath it, a strip of floor),
// clear of everything else, and which literal places each object of an initial state, in
// which order. The scene drives both: reset for every movable object, PLACE for the held one.
#ifndef LITHE_PLUGINS_SIMULATOR_SIMBODY_SAMPLER_H_
#define LITHE_PLUGINS_SIMULATOR_SIMBODY_SAMPLER_H_

#include <string>
#include <vector>

#include "body.h"
#include "contact.h"
#include "index.h"
#include "layout.h"
#include "lithe/sdk/activity.h"

namespace lithe::simbody {

// Bodies moving together with the held one (first), with their offsets.
struct Group {
  std::vector<BodyIndex> bodies;
  std::vector<Frame> offsets;  // pose of each relative to the held body
};

// Poses every body of the group with the held one at `held_pose`.
void pose_group(Bodies& bodies, const Group& g, const Frame& held_pose);

struct SampleRules {
  bool cavity = false;      // regions are cavities: the group must fit below their ceiling
  bool keep_clear = false;  // stay out of the layout's kept-clear floor areas
  bool stack = false;       // when no free spot is left, rest it on what is already there
};

// Samples poses in the scene's bodies, clear of every body not `ignored` (in the hand).
class PoseSampler {
 public:
  // Sampled poses sit `drop` above their support and keep `clearance` from everything else.
  PoseSampler(Bodies& bodies, const IndexedVector<BodyIndex, bool>& ignored, const Layout& layout,
              double drop, double clearance);

  // Samples a pose for group `g` resting in one of `regions` of `owner` (regions in the
  // owner's frame; no owner: world frame); poses the group on success.
  bool sample_in(const Group& g, const std::vector<Region>& regions, BodyIndex owner,
                 SampleRules rules, Rng& rng, int tries);
  // The floor strip in front of a piece of furniture (the side its robot spot is on) where
  // the group can lie beside it, in the frame of `floor`.
  Region front_strip(BodyIndex furniture, const Group& g, const Body& floor) const;

 private:
  struct Sampling;  // one group's options and colliders (sampler.cpp)
  bool attempt(const Sampling& sm, int t, bool stack, Rng& rng);
  bool rest_on_movables(const Sampling& sm, const Region& reg, const Frame& pose);
  bool lower(const Group& g);
  // Colliders of everything the group could hit, and whether it hits any at its pose.
  std::vector<Collider> colliders_around(const Group& g) const;
  bool collides(const Group& g, const std::vector<Collider>& others) const;

  Bodies& bodies_;
  const IndexedVector<BodyIndex, bool>& ignored_;
  const Layout& layout_;
  double drop_, clearance_;
};

// The regions of a piece of furniture clipped to a room's floor (the part of the floor beneath
// a bridging piece that lies in the room its onfloor literal names). Only an unturned piece is
// clipped (bridging pieces stand square to the rooms).
std::vector<Region> clip_to_room(const Body& furniture, const std::vector<Region>& regions,
                                 const Room& room);

// Which initial literal places each movable object, and the order they are placed in.
struct InitialPlan {
  // Per object: inside, else ontop, under, onfloor; null when no literal places it.
  IndexedVector<ObjectIndex, const Literal*> primary;
  std::vector<ObjectIndex> order;  // supports before what rests on them
};

// `init` holds the kinematic initial literals of movable objects; `fixed` and `names` are per
// object. Throws lithe::Error for a literal the scene cannot sample (nextto, touching), one
// that moves furniture, and objects resting on each other in a cycle.
InitialPlan plan_initial(const std::vector<Literal>& init,
                         const IndexedVector<ObjectIndex, bool>& fixed, ObjectIndex agent,
                         const IndexedVector<ObjectIndex, std::string>& names);

}  // namespace lithe::simbody

#endif  // LITHE_PLUGINS_SIMULATOR_SIMBODY_SAMPLER_H_
