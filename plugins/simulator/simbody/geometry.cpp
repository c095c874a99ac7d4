#include "geometry.h"

#include <algorithm>
#include <limits>

namespace lithe::simbody {

M3 M3::transposed() const {
  M3 t;
  for (int i = 0; i < 3; ++i) t.r[static_cast<size_t>(i)] = col(i);
  return t;
}

M3 M3::operator*(const M3& o) const {
  M3 m;
  for (size_t i = 0; i < 3; ++i)
    m.r[i] = {dot(r[i], o.col(0)), dot(r[i], o.col(1)), dot(r[i], o.col(2))};
  return m;
}

M3 M3::rot_z(double a) {
  const double c = std::cos(a), s = std::sin(a);
  M3 m;
  m.r = {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
  return m;
}

M3 M3::rot_x(double a) {
  const double c = std::cos(a), s = std::sin(a);
  M3 m;
  m.r = {{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
  return m;
}

M3 M3::rot_y(double a) {
  const double c = std::cos(a), s = std::sin(a);
  M3 m;
  m.r = {{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
  return m;
}

double Aabb::gap(const Aabb& b) const {
  V3 g;
  for (int i = 0; i < 3; ++i)
    g[i] = std::fmax(0.0, std::fmax(lo[i], b.lo[i]) - std::fmin(hi[i], b.hi[i]));
  return norm(g);
}

namespace {

// Penetration of a point given in the solid's own frame; normal in that frame. `up` is the
// world's vertical in that frame: a point inside is pushed out through the face of least
// depth, less kVerticalBias times how vertical the face is. Resting contacts are vertical,
// and a probe that sits on a neighbour's edge (stacked plates, aligned boxes) would otherwise
// be pushed out sideways by its near-zero depth there.
constexpr double kVerticalBias = 0.002;  // m

bool local_penetration(const Solid& s, V3 q, V3 up, double reach, double* depth, V3* normal) {
  switch (s.type) {
    case SolidType::Box: {
      V3 d{s.half.x - std::fabs(q.x), s.half.y - std::fabs(q.y), s.half.z - std::fabs(q.z)};
      if (d.x >= 0 && d.y >= 0 && d.z >= 0) {
        int axis = 0;
        double best = 1e300;
        for (int i = 0; i < 3; ++i) {
          const double score = d[i] - kVerticalBias * std::fabs(up[i]);
          if (score < best) {
            best = score;
            axis = i;
          }
        }
        *depth = d[axis];
        V3 n;
        n[axis] = q[axis] >= 0 ? 1 : -1;
        *normal = n;
        return true;
      }
      V3 c{std::clamp(q.x, -s.half.x, s.half.x), std::clamp(q.y, -s.half.y, s.half.y),
           std::clamp(q.z, -s.half.z, s.half.z)};
      V3 off = q - c;
      double dist = norm(off);
      if (dist > reach) return false;
      *depth = -dist;
      *normal = (1.0 / dist) * off;
      return true;
    }
    case SolidType::Cylinder: {
      const double radius = s.half.x, hh = s.half.z;
      const double r = std::hypot(q.x, q.y);
      const double dr = radius - r, dz = hh - std::fabs(q.z);
      V3 radial = r > 1e-12 ? V3{q.x / r, q.y / r, 0} : V3{1, 0, 0};
      V3 axial{0, 0, q.z >= 0 ? 1.0 : -1.0};
      if (dr >= 0 && dz >= 0) {
        const double vertical_side = std::fabs(dot(radial, up));
        const bool side = dr - kVerticalBias * vertical_side < dz - kVerticalBias * std::fabs(up.z);
        *depth = side ? dr : dz;
        *normal = side ? radial : axial;
        return true;
      }
      double er = std::fmax(0.0, -dr), ez = std::fmax(0.0, -dz);
      double dist = std::hypot(er, ez);
      if (dist > reach) return false;
      *depth = -dist;
      *normal = (1.0 / dist) * (er * radial + ez * axial);
      return true;
    }
    case SolidType::Sphere: {
      const double d = norm(q);
      if (s.half.x - d < -reach) return false;
      *depth = s.half.x - d;
      *normal = d > 1e-12 ? (1.0 / d) * q : V3{0, 0, 1};
      return true;
    }
  }
  return false;
}

// Ray/slab intersection along one axis; narrows [t0, t1].
bool clip_slab(double o, double d, double lo, double hi, double* t0, double* t1) {
  if (std::fabs(d) < 1e-15) return o >= lo && o <= hi;
  double a = (lo - o) / d, b = (hi - o) / d;
  if (a > b) std::swap(a, b);
  *t0 = std::fmax(*t0, a);
  *t1 = std::fmin(*t1, b);
  return *t0 <= *t1;
}

}  // namespace

bool point_penetration(const Solid& s, const Frame& body, V3 p, double reach, Penetration* out) {
  const Frame w = body * s.local;
  double depth;
  V3 n;
  if (!local_penetration(s, w.inverse_apply(p), w.inverse_rotate({0, 0, 1}), reach, &depth, &n))
    return false;
  out->depth = depth;
  out->normal = w.rotate(n);
  return true;
}

bool sphere_penetration(const Solid& s, const Frame& body, V3 c, double r, double reach,
                        Penetration* out, V3* surface_point) {
  if (!point_penetration(s, body, c, r + reach, out)) return false;
  // The solid surface point nearest the centre: back along the normal by the centre's depth.
  *surface_point = c - out->depth * out->normal;
  out->depth += r;
  return true;
}

double ray_solid(const Solid& s, const Frame& body, V3 origin, V3 dir, double max_t) {
  const Frame w = body * s.local;
  const V3 o = w.inverse_apply(origin), d = w.inverse_rotate(dir);
  double t0 = 0, t1 = max_t;
  switch (s.type) {
    case SolidType::Box:
      for (int i = 0; i < 3; ++i)
        if (!clip_slab(o[i], d[i], -s.half[i], s.half[i], &t0, &t1)) return -1;
      return t0;
    case SolidType::Cylinder: {
      if (!clip_slab(o.z, d.z, -s.half.z, s.half.z, &t0, &t1)) return -1;
      const double a = d.x * d.x + d.y * d.y, R2 = s.half.x * s.half.x;
      const double b = o.x * d.x + o.y * d.y, c = o.x * o.x + o.y * o.y - R2;
      if (a < 1e-15) return c <= 0 ? t0 : -1;
      const double disc = b * b - a * c;
      if (disc < 0) return -1;
      const double sq = std::sqrt(disc);
      t0 = std::fmax(t0, (-b - sq) / a);
      t1 = std::fmin(t1, (-b + sq) / a);
      return t0 <= t1 ? t0 : -1;
    }
    case SolidType::Sphere: {
      const double b = dot(o, d), c = dot(o, o) - s.half.x * s.half.x;
      const double disc = b * b - c;
      if (disc < 0) return -1;
      const double sq = std::sqrt(disc);
      t0 = std::fmax(t0, -b - sq);
      t1 = std::fmin(t1, -b + sq);
      return t0 <= t1 ? t0 : -1;
    }
  }
  return -1;
}

Aabb solid_aabb(const Solid& s, const Frame& body) {
  const Frame w = body * s.local;
  Aabb box;
  if (s.type == SolidType::Sphere) {
    V3 r{s.half.x, s.half.x, s.half.x};
    box.add(w.p - r);
    box.add(w.p + r);
    return box;
  }
  // Extent of a box (or the cylinder's bounding box) along each world axis.
  V3 ext;
  for (size_t i = 0; i < 3; ++i)
    ext[static_cast<int>(i)] = std::fabs(w.R.r[i].x) * s.half.x + std::fabs(w.R.r[i].y) * s.half.y +
                               std::fabs(w.R.r[i].z) * s.half.z;
  if (s.type == SolidType::Cylinder) {
    // Tighter for an upright cylinder: the disc spans radius * sqrt(1 - axis_i^2) per axis.
    const V3 axis = w.R.col(2);
    for (int i = 0; i < 3; ++i)
      ext[i] = s.half.x * std::sqrt(std::fmax(0.0, 1 - axis[i] * axis[i])) +
               s.half.z * std::fabs(axis[i]);
  }
  box.add(w.p - ext);
  box.add(w.p + ext);
  return box;
}

double solid_volume(const Solid& s) {
  switch (s.type) {
    case SolidType::Box:
      return 8 * s.half.x * s.half.y * s.half.z;
    case SolidType::Cylinder:
      return M_PI * s.half.x * s.half.x * 2 * s.half.z;
    case SolidType::Sphere:
      return 4.0 / 3.0 * M_PI * std::pow(s.half.x, 3);
  }
  return 0;
}

}  // namespace lithe::simbody
