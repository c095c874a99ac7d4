// Bodies of a physical scene: rigid parts made of convex solids, probe points for contact,
// and joints for the moving parts of furniture (doors, drawers, window sashes).
#ifndef LITHE_PLUGINS_SIMULATOR_SIMBODY_BODY_H_
#define LITHE_PLUGINS_SIMULATOR_SIMBODY_BODY_H_

#include <string>
#include <vector>

#include "geometry.h"
#include "index.h"

namespace lithe::simbody {

// A one-degree-of-freedom joint between a furniture body and one of its parts. The part's
// frame is origin * motion(q): a rotation about origin's z (revolute) or a translation along
// it (prismatic). q = closed at `closed`, fully open at `open` (either order).
struct Joint {
  enum class Type { Revolute, Prismatic };
  Type type = Type::Revolute;
  Frame origin;
  double closed = 0, open = 0;
  double q = 0;
  Frame motion() const;
  // iGibson's Open: beyond 5% of the range from the closed end.
  bool is_open() const;
};

// One rigid piece: solids with their contact probes (points on the solids' surfaces, body
// frame). joint < 0: the base part, fixed to the body frame.
struct Part {
  std::vector<Solid> solids;
  std::vector<V3> probes;
  int joint = -1;
};

struct Body {
  std::string name;
  std::string shape;     // shapes.h
  V3 size;               // nominal size from the category table
  bool movable = false;  // movable objects are free rigid bodies; furniture stays put
  double mass = 0;       // kg, movable only
  Frame pose;            // base frame in the world; its origin is the centre of mass
  std::vector<Part> parts;
  std::vector<Joint> joints;
  // A movable body that is one sphere: contact against it is analytic instead of by probes.
  double sphere_radius = 0;
  // Where PLACE_ON_TOP and PLACE_INSIDE put things, and the floor beneath furniture on
  // legs (PLACE_INSIDE on a table puts things under it), in the base frame.
  std::vector<Region> tops, cavities, beneath;

  // A part's frame in the world, with the base at its pose or at `base`.
  Frame part_frame(size_t part) const { return part_frame(part, pose); }
  Frame part_frame(size_t part, const Frame& base) const;
  // World bounding box of every part.
  Aabb world_aabb() const;
  // Where the body is, for distances and BEHAVIOR's rays: its pose origin (the centre of
  // mass) for movable bodies, its bounding-box centre for furniture (whose origin is on the
  // floor).
  V3 center() const { return movable ? pose.p : world_aabb().center(); }
  // Bounding box of the base part in the base frame (the object's size when upright).
  Aabb local_aabb() const;
};

// Builders for the solids bodies are made of. Each adds the solid and its probes to `part`.
// Probes lie on corners, along edges (at most `spacing` apart) and on face centres.
void add_box(Part& part, const Frame& local, V3 half, double spacing);
// Upright cylinder (axis along local z): rim points on both caps and the cap centres.
void add_cylinder(Part& part, const Frame& local, double radius, double half_height,
                  int rim_points);
void add_sphere(Part& part, const Frame& local, double radius);

// The bodies of a scene, by body index.
using Bodies = IndexedVector<BodyIndex, Body>;

}  // namespace lithe::simbody

#endif  // LITHE_PLUGINS_SIMULATOR_SIMBODY_BODY_H_
