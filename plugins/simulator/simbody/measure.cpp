#include "measure.h"

#include <cmath>
#include <cstdio>

namespace lithe::simbody {

namespace {

constexpr double kVertical = 5.0;    // iGibson _MAX_DISTANCE_VERTICAL
constexpr double kHorizontal = 1.0;  // iGibson _MAX_DISTANCE_HORIZONTAL
constexpr int kPlanes = 5;           // iGibson _HORIZONTAL_AXIS_COUNT

// The two axes of horizontal plane k: first at angle k * (pi/2) / (kPlanes - 1), second
// perpendicular to it in the xy plane.
void plane_axes(int k, V3* first, V3* second) {
  const double a = k * (M_PI / 2) / (kPlanes - 1);
  *first = {std::cos(a), std::sin(a), 0};
  *second = {-std::sin(a), std::cos(a), 0};
}

}  // namespace

Measurer::Measurer(const Bodies& bodies) : bodies_(bodies) {
  colliders_.vector().reserve(bodies.size());
  for (const Body& b : bodies) colliders_.push_back(make_collider(b));
}

V3 Measurer::center(BodyIndex body) const {
  const Body& b = bodies_[body];
  return b.movable ? b.pose.p : box(body).center();
}

bool Measurer::ray_hits(BodyIndex body, V3 origin, V3 dir, double max_t) const {
  const Collider& c = collider(body);
  // Cheap rejection against the bounding box first.
  Solid bound{SolidType::Box, Frame::at(c.box.center()), 0.5 * c.box.size()};
  if (ray_solid(bound, Frame{}, origin, dir, max_t) < 0) return false;
  for (const Solid& s : c.solids)
    if (ray_solid(s, Frame{}, origin, dir, max_t) >= 0) return true;
  return false;
}

bool Measurer::touching(BodyIndex a, BodyIndex b, double tolerance) const {
  return simbody::touching(collider(a), collider(b), tolerance);
}

bool Measurer::vertical(BodyIndex a, BodyIndex b, double dir) const {
  const V3 o = center(a);
  const Aabb& bb = box(b);
  if (o.x < bb.lo.x || o.x > bb.hi.x || o.y < bb.lo.y || o.y > bb.hi.y) return false;
  return ray_hits(b, o, {0, 0, dir}, kVertical) && !ray_hits(b, o, {0, 0, -dir}, kVertical);
}

bool Measurer::above(BodyIndex a, BodyIndex b) const { return vertical(a, b, -1); }

bool Measurer::under(BodyIndex a, BodyIndex b) const { return vertical(a, b, 1); }

bool Measurer::inside(BodyIndex a, BodyIndex b) const {
  const V3 o = center(a);
  if (!box(b).contains(o)) return false;
  auto both = [&](V3 d) {
    return ray_hits(b, o, d, kHorizontal) && ray_hits(b, o, -d, kHorizontal);
  };
  const bool vertical =
      ray_hits(b, o, {0, 0, 1}, kVertical) && ray_hits(b, o, {0, 0, -1}, kVertical);
  for (int k = 0; k < kPlanes; ++k) {
    V3 first, second;
    plane_axes(k, &first, &second);
    const bool f = both(first), s = both(second);
    if ((f || s) && vertical) return true;
    if (f && s) return true;
  }
  return false;
}

bool Measurer::nextto(BodyIndex a, BodyIndex b) const {
  const Aabb &ba = box(a), &bb = box(b);
  const V3 dims = ba.size() + bb.size();
  if (ba.gap(bb) > (dims.x + dims.y + dims.z) / 3 / 6) return false;
  auto sees = [&](BodyIndex from, BodyIndex to) {
    const V3 o = center(from);
    for (int k = 0; k < kPlanes; ++k) {
      V3 first, second;
      plane_axes(k, &first, &second);
      for (V3 d : {first, -first, second, -second})
        if (ray_hits(to, o, d, kHorizontal)) return true;
    }
    return false;
  };
  return sees(a, b) || sees(b, a);
}

double Measurer::gap(BodyIndex a, BodyIndex b, double reach) const {
  std::vector<ContactPoint> contacts;
  collide(collider(a), collider(b), reach, contacts);
  double deepest = -reach;
  for (const ContactPoint& c : contacts) deepest = std::max(deepest, c.depth);
  return -deepest;
}

std::string Measurer::explain(Predicate p, BodyIndex a, BodyIndex b, double tolerance) const {
  const V3 o = center(a);
  char line[256];
  auto yes = [](bool x) { return x ? "hits" : "misses"; };
  const bool down = ray_hits(b, o, {0, 0, -1}, kVertical),
             up = ray_hits(b, o, {0, 0, 1}, kVertical);
  const double g = gap(a, b, 1.0);
  switch (p) {
    case Predicate::Touching:
      std::snprintf(line, sizeof line, "contact gap %.3f m (touching within %.3f)", g, tolerance);
      break;
    case Predicate::OnTop:
    case Predicate::Under:
      std::snprintf(line, sizeof line,
                    "contact gap %.3f m; ray down from the centre %s it, ray up %s it", g,
                    yes(down), yes(up));
      break;
    case Predicate::Inside: {
      int both_horizontal = 0;
      for (int k = 0; k < kPlanes; ++k) {
        V3 f, s;
        plane_axes(k, &f, &s);
        for (V3 d : {f, s})
          both_horizontal += ray_hits(b, o, d, kHorizontal) && ray_hits(b, o, -d, kHorizontal);
      }
      std::snprintf(line, sizeof line,
                    "centre (%.2f, %.2f, %.2f) %s its box; rays down %s and up %s it; %d of 10 "
                    "horizontal axes have it on both sides",
                    o.x, o.y, o.z, box(b).contains(o) ? "in" : "outside", yes(down), yes(up),
                    both_horizontal);
      break;
    }
    case Predicate::NextTo: {
      const V3 dims = box(a).size() + box(b).size();
      std::snprintf(line, sizeof line, "box gap %.3f m against %.3f m allowed", box(a).gap(box(b)),
                    (dims.x + dims.y + dims.z) / 18);
      break;
    }
    default:
      std::snprintf(line, sizeof line, "contact gap %.3f m", g);
      break;
  }
  return line;
}

}  // namespace lithe::simbody
