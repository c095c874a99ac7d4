// BEHAVIOR's kinematic predicates measured on bodies at their current poses
// (research/igibson.md section 3.2; docs/simbody.md "Predicates"):
//
//   touching(a, b)  the contact model finds a contact between them (gap <= tolerance)
//   ontop(a, b)     touching and above(a, b): b is pierced by the ray down from a's centre
//                   and not by the ray up
//   under(a, b)     b is pierced by the ray up from a's centre and not by the ray down
//   inside(a, b)    a's centre is in b's bounding box, and b is on both sides of it along z
//                   and along one of 10 horizontal axes, or on both sides of both axes of
//                   one of 5 horizontal planes
//   nextto(a, b)    bounding-box gap <= mean(size a + size b) / 6, and one's 20 horizontal
//                   rays (1 m) pierce the other
// Rays pierce everything within their range (iGibson collects all hits, not the first), up to
// 5 m vertically and 1 m horizontally.
#ifndef LITHE_PLUGINS_SIMULATOR_SIMBODY_MEASURE_H_
#define LITHE_PLUGINS_SIMULATOR_SIMBODY_MEASURE_H_

#include <string>
#include <vector>

#include "body.h"
#include "contact.h"
#include "lithe/sdk/types.h"

namespace lithe::simbody {

class Measurer {
 public:
  // Colliders of every body at its current pose.
  explicit Measurer(const Bodies& bodies);

  const Collider& collider(BodyIndex body) const { return colliders_[body]; }
  const Aabb& box(BodyIndex body) const { return colliders_[body].box; }
  // Body::center(), from the collider's bounding box.
  V3 center(BodyIndex body) const;

  bool touching(BodyIndex a, BodyIndex b, double tolerance) const;
  // ontop without its touching, which the caller has
  bool above(BodyIndex a, BodyIndex b) const;
  bool under(BodyIndex a, BodyIndex b) const;
  bool inside(BodyIndex a, BodyIndex b) const;
  bool nextto(BodyIndex a, BodyIndex b) const;
  // True if the ray pierces `body` within max_t.
  bool ray_hits(BodyIndex body, V3 origin, V3 dir, double max_t) const;
  // The smallest gap between two bodies' contact geometry, up to `reach` (negative when they
  // interpenetrate; reach when farther).
  double gap(BodyIndex a, BodyIndex b, double reach) const;
  // The parts each predicate is made of, measured, as one line ("touching: gap 0.012 m;
  // ray down hits; ray up misses").
  std::string explain(Predicate p, BodyIndex a, BodyIndex b, double tolerance) const;

 private:
  // a's centre over b's box, and b pierced by the vertical ray from it along `dir` (+1 up,
  // -1 down) but not by the opposite one.
  bool vertical(BodyIndex a, BodyIndex b, double dir) const;

  const Bodies& bodies_;
  IndexedVector<BodyIndex, Collider> colliders_;
};

}  // namespace lithe::simbody

#endif  // LITHE_PLUGINS_SIMULATOR_SIMBODY_MEASURE_H_
