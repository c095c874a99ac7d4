#include "contact.h"

namespace lithe::simbody {

namespace {

// Probes of `a` inside solids of `b`; normals separate a from b. flip: report for (b, a).
template <class Sink>
bool probe_pass(const Collider& a, const Collider& b, double tol, bool flip, Sink&& sink) {
  Aabb reach = b.box;
  reach.lo -= V3{tol, tol, tol};
  reach.hi += V3{tol, tol, tol};
  for (const V3& p : a.probes) {
    if (!reach.contains(p)) continue;
    for (size_t i = 0; i < b.solids.size(); ++i) {
      const Aabb& sb = b.solid_boxes[i];
      if (p.x < sb.lo.x - tol || p.x > sb.hi.x + tol || p.y < sb.lo.y - tol ||
          p.y > sb.hi.y + tol || p.z < sb.lo.z - tol || p.z > sb.hi.z + tol)
        continue;
      Penetration pen;
      if (!point_penetration(b.solids[i], Frame{}, p, tol, &pen) || pen.depth <= -tol) continue;
      if (sink(ContactPoint{p, flip ? -pen.normal : pen.normal, pen.depth})) return true;
    }
  }
  return false;
}

template <class Sink>
bool sphere_pass(const Collider& a, const Collider& b, double tol, bool flip, Sink&& sink) {
  const double r = a.sphere_radius;
  Aabb me;
  me.add(a.center - V3{r, r, r});
  me.add(a.center + V3{r, r, r});
  for (size_t i = 0; i < b.solids.size(); ++i) {
    if (!me.overlaps(b.solid_boxes[i], tol)) continue;
    Penetration pen;
    V3 at;
    if (!sphere_penetration(b.solids[i], Frame{}, a.center, r, tol, &pen, &at) || pen.depth <= -tol)
      continue;
    if (sink(ContactPoint{at, flip ? -pen.normal : pen.normal, pen.depth})) return true;
  }
  return false;
}

// Runs each contact of (a, b) through sink until it returns true; returns whether it did.
template <class Sink>
bool for_each_contact(const Collider& a, const Collider& b, double tol, Sink&& sink) {
  if (!a.box.overlaps(b.box, tol)) return false;
  // Against a sphere only the sphere's analytic test runs, so no contact counts twice.
  if (a.sphere_radius > 0) return sphere_pass(a, b, tol, false, sink);
  if (b.sphere_radius > 0) return sphere_pass(b, a, tol, true, sink);
  return probe_pass(a, b, tol, false, sink) || probe_pass(b, a, tol, true, sink);
}

}  // namespace

Collider make_collider(const Body& body) {
  Collider c;
  place_collider(body, body.pose, c);
  return c;
}

void place_collider(const Body& body, const Frame& pose, Collider& out) {
  out.solids.clear();
  out.solid_boxes.clear();
  out.probes.clear();
  out.box = Aabb{};
  for (size_t k = 0; k < body.parts.size(); ++k) {
    const Part& part = body.parts[k];
    const Frame f = body.part_frame(k, pose);
    for (const Solid& s : part.solids) {
      Solid w = s;
      w.local = f * s.local;
      out.solid_boxes.push_back(solid_aabb(w, Frame{}));
      out.box.add(out.solid_boxes.back());
      out.solids.push_back(w);
    }
    for (const V3& p : part.probes) out.probes.push_back(f.apply(p));
  }
  out.sphere_radius = body.sphere_radius;
  out.center = pose.p;
}

void collide(const Collider& a, const Collider& b, double tolerance,
             std::vector<ContactPoint>& out) {
  for_each_contact(a, b, tolerance, [&](const ContactPoint& c) {
    out.push_back(c);
    return false;
  });
}

bool touching(const Collider& a, const Collider& b, double tolerance) {
  return for_each_contact(a, b, tolerance, [](const ContactPoint&) { return true; });
}

}  // namespace lithe::simbody
