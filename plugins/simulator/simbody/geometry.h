// Rigid-body geometry for the simbody simulator, free of Simbody so that scene building,
// predicate measurement and rendering compile fast and stay out of the Simbody TU.
//
// Units: metres, kilograms, radians. World frame: z up, floor at z = 0.
#ifndef LITHE_PLUGINS_SIMULATOR_SIMBODY_GEOMETRY_H_
#define LITHE_PLUGINS_SIMULATOR_SIMBODY_GEOMETRY_H_

#include <array>
#include <cmath>
#include <vector>

namespace lithe::simbody {

struct V3 {
  double x = 0, y = 0, z = 0;
  double operator[](int i) const { return i == 0 ? x : i == 1 ? y : z; }
  double& operator[](int i) { return i == 0 ? x : i == 1 ? y : z; }
};
inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator-(V3 a) { return {-a.x, -a.y, -a.z}; }
inline V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline V3& operator+=(V3& a, V3 b) { return a = a + b; }
inline V3& operator-=(V3& a, V3 b) { return a = a - b; }
inline double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(V3 a) { return std::sqrt(dot(a, a)); }
inline V3 vmin(V3 a, V3 b) {
  return {std::fmin(a.x, b.x), std::fmin(a.y, b.y), std::fmin(a.z, b.z)};
}
inline V3 vmax(V3 a, V3 b) {
  return {std::fmax(a.x, b.x), std::fmax(a.y, b.y), std::fmax(a.z, b.z)};
}

// Rotation matrix, rows r[0..2].
struct M3 {
  std::array<V3, 3> r{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  V3 operator*(V3 v) const { return {dot(r[0], v), dot(r[1], v), dot(r[2], v)}; }
  V3 col(int j) const { return {r[0][j], r[1][j], r[2][j]}; }
  M3 transposed() const;
  M3 operator*(const M3& o) const;
  static M3 rot_z(double angle);
  static M3 rot_x(double angle);
  static M3 rot_y(double angle);
};

// A rigid transform: world = R * local + p.
struct Frame {
  M3 R;
  V3 p;
  V3 apply(V3 local) const { return R * local + p; }
  V3 rotate(V3 local) const { return R * local; }
  V3 inverse_apply(V3 world) const { return R.transposed() * (world - p); }
  V3 inverse_rotate(V3 world) const { return R.transposed() * world; }
  Frame operator*(const Frame& local) const { return {R * local.R, apply(local.p)}; }
  Frame inverse() const {
    const M3 t = R.transposed();
    return {t, -(t * p)};
  }
  static Frame at(V3 p, double yaw = 0) { return {M3::rot_z(yaw), p}; }
};

struct Aabb {
  V3 lo{1e300, 1e300, 1e300};
  V3 hi{-1e300, -1e300, -1e300};
  void add(V3 p) {
    lo = vmin(lo, p);
    hi = vmax(hi, p);
  }
  void add(const Aabb& b) {
    lo = vmin(lo, b.lo);
    hi = vmax(hi, b.hi);
  }
  bool empty() const { return lo.x > hi.x; }
  V3 size() const { return hi - lo; }
  V3 center() const { return 0.5 * (lo + hi); }
  bool overlaps(const Aabb& b, double margin = 0) const {
    return lo.x <= b.hi.x + margin && b.lo.x <= hi.x + margin && lo.y <= b.hi.y + margin &&
           b.lo.y <= hi.y + margin && lo.z <= b.hi.z + margin && b.lo.z <= hi.z + margin;
  }
  bool contains(V3 p) const {
    return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
  }
  // Euclidean gap between the boxes (0 when they overlap): BEHAVIOR's nextto distance.
  double gap(const Aabb& b) const;
};

// A convex solid of a body, placed in the body frame. Box: half extents `half`. Cylinder:
// axis along local z, radius half.x, half height half.z. Sphere: radius half.x.
enum class SolidType { Box, Cylinder, Sphere };
struct Solid {
  SolidType type = SolidType::Box;
  Frame local;
  V3 half;
};

// Deepest-exit penetration of a point into a solid: how far and along which outward normal
// (world) the point must move to leave it. depth < 0 means outside by at least -depth along
// the returned normal (only computed within `reach`).
struct Penetration {
  double depth = -1;
  V3 normal;
};
// Returns false when the point is farther than `reach` outside the solid.
bool point_penetration(const Solid& s, const Frame& body, V3 p, double reach, Penetration* out);
// Sphere of radius r at c against a solid: depth = r - distance to the solid's surface.
bool sphere_penetration(const Solid& s, const Frame& body, V3 c, double r, double reach,
                        Penetration* out, V3* surface_point);
// Distance along the unit ray to the solid's surface (0 if the origin is inside), or < 0 when
// the ray misses within max_t.
double ray_solid(const Solid& s, const Frame& body, V3 origin, V3 dir, double max_t);
Aabb solid_aabb(const Solid& s, const Frame& body);
// Volume of a solid (mass properties, render ordering).
double solid_volume(const Solid& s);

// A horizontal rectangle of a body, in the body frame: centre (x, y) at height z with half
// sizes hx, hy. Tops are where PLACE_ON_TOP puts things; cavities (with their clear height)
// are where PLACE_INSIDE puts them.
struct Region {
  V3 center;
  double hx = 0, hy = 0;
  double height = 0;  // clear height above the floor of the region (cavities)
};

}  // namespace lithe::simbody

#endif  // LITHE_PLUGINS_SIMULATOR_SIMBODY_GEOMETRY_H_
