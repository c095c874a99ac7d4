// Bare bodies for the physics test and bench: static slabs and movable boxes, cylinders and
// balls, with the probe spacing the shapes use.
#ifndef LITHE_PLUGINS_SIMULATOR_SIMBODY_TEST_BODIES_H_
#define LITHE_PLUGINS_SIMULATOR_SIMBODY_TEST_BODIES_H_

#include "body.h"

namespace lithe::simbody::test {

// A static body with one empty part, to add panels to.
inline Body fixed(const char* name, V3 at = {}) {
  Body b;
  b.name = name;
  b.pose = Frame::at(at);
  b.parts.emplace_back();
  return b;
}

inline Body slab(V3 center, V3 half) {
  Body b = fixed("slab");
  add_box(b.parts[0], Frame::at(center), half, 0.15);
  return b;
}

inline Body movable(const char* name, double mass, V3 at) {
  Body b = fixed(name, at);
  b.movable = true;
  b.mass = mass;
  return b;
}

inline Body box(V3 half, double mass, V3 at = {}) {
  Body b = movable("box", mass, at);
  add_box(b.parts[0], Frame{}, half, 0.08);
  return b;
}

inline Body cylinder(double r, double half_height, double mass, V3 at = {}) {
  Body b = movable("cylinder", mass, at);
  add_cylinder(b.parts[0], Frame{}, r, half_height, 12);
  return b;
}

inline Body ball(double r, double mass, V3 at = {}) {
  Body b = movable("ball", mass, at);
  b.sphere_radius = r;
  add_sphere(b.parts[0], Frame{}, r);
  return b;
}

}  // namespace lithe::simbody::test

#endif  // LITHE_PLUGINS_SIMULATOR_SIMBODY_TEST_BODIES_H_
