// Contact between bodies: the one definition behind the contact forces of the simulation
// (physics.cpp) and the touching predicate (measure.cpp), so that "touching" is exactly
// "the contact model pushes these two apart".
//
// Model: a probe point of one body inside a solid of the other is a contact, with the depth
// and outward normal of the deepest exit (vertex-in-solid). Spheres are analytic: centre to
// nearest surface point. Simbody 3.7's own contact pairs do not cover box against box
// (docs/simbody.md), hence this model.
#ifndef LITHE_PLUGINS_SIMULATOR_SIMBODY_CONTACT_H_
#define LITHE_PLUGINS_SIMULATOR_SIMBODY_CONTACT_H_

#include <vector>

#include "body.h"
#include "geometry.h"

namespace lithe::simbody {

// One body's geometry in world coordinates, for repeated queries at fixed poses.
struct Collider {
  std::vector<Solid> solids;  // solid frames in the world
  std::vector<Aabb> solid_boxes;
  std::vector<V3> probes;  // world
  Aabb box;
  double sphere_radius = 0;  // > 0: one sphere centred at `center`
  V3 center;
};

// The collider of a body at its current pose (and joint positions).
Collider make_collider(const Body& body);
// Refreshes a body's collider for its base at `pose`, reusing the collider's storage.
void place_collider(const Body& body, const Frame& pose, Collider& out);

struct ContactPoint {
  V3 point;      // world, where the pair touches
  V3 normal;     // unit, world: the direction that separates body a from body b
  double depth;  // > 0 interpenetrating, <= 0 a gap of -depth (within the tolerance)
};

// Appends the contacts between a and b with depth > -tolerance.
void collide(const Collider& a, const Collider& b, double tolerance,
             std::vector<ContactPoint>& out);
// True if any contact between a and b has depth > -tolerance.
bool touching(const Collider& a, const Collider& b, double tolerance);

}  // namespace lithe::simbody

#endif  // LITHE_PLUGINS_SIMULATOR_SIMBODY_CONTACT_H_
