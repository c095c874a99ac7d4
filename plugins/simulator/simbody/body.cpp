#include "body.h"

#include <algorithm>
#include <cmath>

namespace lithe::simbody {

Frame Joint::motion() const {
  if (type == Type::Revolute) return {M3::rot_z(q), {}};
  return {M3{}, {0, 0, q}};
}

bool Joint::is_open() const {
  const double threshold = 0.95 * closed + 0.05 * open;
  return open > closed ? q > threshold : q < threshold;
}

Frame Body::part_frame(size_t part, const Frame& base) const {
  const int j = parts[part].joint;
  if (j < 0) return base;
  const Joint& joint = joints[static_cast<size_t>(j)];
  return base * joint.origin * joint.motion();
}

Aabb Body::world_aabb() const {
  Aabb box;
  for (size_t k = 0; k < parts.size(); ++k) {
    const Frame f = part_frame(k);
    for (const Solid& s : parts[k].solids) box.add(solid_aabb(s, f));
  }
  return box;
}

Aabb Body::local_aabb() const {
  Aabb box;
  for (const Solid& s : parts.front().solids) box.add(solid_aabb(s, Frame{}));
  return box;
}

void add_box(Part& part, const Frame& local, V3 half, double spacing) {
  part.solids.push_back({SolidType::Box, local, half});
  auto add = [&](V3 q) { part.probes.push_back(local.apply(q)); };
  // Corners, then points along the 12 edges, then the 6 face centres.
  for (int sx = -1; sx <= 1; sx += 2)
    for (int sy = -1; sy <= 1; sy += 2)
      for (int sz = -1; sz <= 1; sz += 2) add({sx * half.x, sy * half.y, sz * half.z});
  for (int axis = 0; axis < 3; ++axis) {
    const int n = static_cast<int>(std::ceil(2 * half[axis] / spacing));
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int i = 1; i < n; ++i) {
      const double t = -half[axis] + 2 * half[axis] * i / n;
      for (int su = -1; su <= 1; su += 2)
        for (int sv = -1; sv <= 1; sv += 2) {
          V3 q;
          q[axis] = t;
          q[u] = su * half[u];
          q[v] = sv * half[v];
          add(q);
        }
    }
  }
  for (int axis = 0; axis < 3; ++axis)
    for (int s = -1; s <= 1; s += 2) {
      V3 q;
      q[axis] = s * half[axis];
      add(q);
    }
}

void add_cylinder(Part& part, const Frame& local, double radius, double half_height,
                  int rim_points) {
  part.solids.push_back({SolidType::Cylinder, local, {radius, radius, half_height}});
  for (int s = -1; s <= 1; s += 2) {
    for (int i = 0; i < rim_points; ++i) {
      const double a = 2 * M_PI * i / rim_points;
      part.probes.push_back(
          local.apply({radius * std::cos(a), radius * std::sin(a), s * half_height}));
    }
    part.probes.push_back(local.apply({0, 0, s * half_height}));
  }
}

void add_sphere(Part& part, const Frame& local, double radius) {
  // No probes: contact with a sphere is computed analytically from its centre (contact.cpp).
  part.solids.push_back({SolidType::Sphere, local, {radius, radius, radius}});
}

}  // namespace lithe::simbody
