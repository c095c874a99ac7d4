#include "sampler.h"

#include <algorithm>
#include <cmath>

#include "lithe/sdk/error.h"
#include "lithe/world/kinematics.h"

namespace lithe::simbody {

using world::uniform;

namespace {

constexpr double kUpright = 0.985;      // cos(0.17 rad): iGibson's max angle of a support with z
constexpr double kRegionMargin = 0.01;  // a sampled footprint stays this far inside its region
constexpr double kReleaseGap = 0.001;   // m above its support, where a placed object is let go

bool in_group(const Group& g, BodyIndex b) {
  return std::find(g.bodies.begin(), g.bodies.end(), b) != g.bodies.end();
}

// Aimed predicates of the initial literals, in the order an object's primary one is chosen.
int init_priority(Predicate p) {
  switch (p) {
    case Predicate::Inside:
      return 0;
    case Predicate::OnTop:
      return 1;
    case Predicate::Under:
      return 2;
    case Predicate::OnFloor:
      return 3;
    default:
      return -1;
  }
}

}  // namespace

void pose_group(Bodies& bodies, const Group& g, const Frame& held_pose) {
  for (size_t k = 0; k < g.bodies.size(); ++k) bodies[g.bodies[k]].pose = held_pose * g.offsets[k];
}

PoseSampler::PoseSampler(Bodies& bodies, const IndexedVector<BodyIndex, bool>& ignored,
                         const Layout& layout, double drop, double clearance)
    : bodies_(bodies), ignored_(ignored), layout_(layout), drop_(drop), clearance_(clearance) {}

std::vector<Collider> PoseSampler::colliders_around(const Group& g) const {
  std::vector<Collider> out;
  for (BodyIndex o : indices<BodyIndex>(bodies_))
    if (!ignored_[o] && !in_group(g, o)) out.push_back(make_collider(bodies_[o]));
  return out;
}

bool PoseSampler::collides(const Group& g, const std::vector<Collider>& others) const {
  for (BodyIndex b : g.bodies) {
    const Collider mine = make_collider(bodies_[b]);
    for (const Collider& other : others)
      if (simbody::touching(mine, other, clearance_)) return true;
  }
  return false;
}

// Over the size limit, not split yet (issue 24 left the simbody plugin alone; docs/development.md).
// NOLINTNEXTLINE(readability-function-size)
bool PoseSampler::sample_in(const Group& g, const std::vector<Region>& regions, BodyIndex owner,
                            SampleRules rules, Rng& rng, int tries) {
  const bool cavity = rules.cavity;
  if (regions.empty()) return false;
  const Frame base = owner.valid() ? bodies_[owner].pose : Frame{};
  if (base.R.r[2].z < kUpright) return false;  // a toppled support holds nothing
  const Body& held = bodies_[g.bodies.front()];
  // Orientations to try: upright, then on either side (a stack travels upright only).
  std::vector<M3> orientations{M3{}};
  if (held.sphere_radius == 0 && g.bodies.size() == 1) {
    orientations.push_back(M3::rot_y(M_PI / 2));
    orientations.push_back(M3::rot_x(M_PI / 2));
  }
  // Bounding box of the group in a frame turned by `turn`, relative to the held body.
  auto group_box = [&](const M3& turn) {
    Aabb box;
    for (size_t k = 0; k < g.bodies.size(); ++k) {
      const Body& b = bodies_[g.bodies[k]];
      const Frame f = Frame{turn, {}} * g.offsets[k];
      for (const Part& part : b.parts)
        for (const Solid& s : part.solids) box.add(solid_aabb(s, f));
    }
    return box;
  };
  auto footprint = [&] {
    Aabb foot;
    for (BodyIndex b : g.bodies) foot.add(bodies_[b].world_aabb());
    return foot;
  };
  // (region, orientation) pairs where the group fits in height.
  struct Option {
    size_t region;
    size_t orientation;
    double weight;
  };
  std::vector<Option> options;
  double total = 0;
  for (size_t r = 0; r < regions.size(); ++r) {
    for (size_t k = 0; k < orientations.size(); ++k) {
      const double height = group_box(orientations[k]).size().z;
      if (cavity && height + drop_ + clearance_ > regions[r].height) continue;
      const double w = regions[r].hx * regions[r].hy;
      options.push_back({r, k, w});
      total += w;
      break;  // the first orientation that fits is the one used there
    }
  }
  if (options.empty() || total <= 0) return false;
  const std::vector<Collider> others = colliders_around(g);

  // One sampled pose; `stack` lets it rest on movable things already there.
  auto attempt = [&](int t, bool stack) {
    double pick = uniform(rng) * total;
    const Option* opt = &options.back();
    for (const Option& o : options) {
      if (pick < o.weight) {
        opt = &o;
        break;
      }
      pick -= o.weight;
    }
    const Region& reg = regions[opt->region];
    // Into a cavity every other try goes square to its walls, so long things fit.
    // The two draws of a square yaw in a stated order: as operands of one `+` their order
    // would be the compiler's choice, and two compilers could sample different poses.
    double yaw = 0;
    if (cavity && t % 2 == 1) {
      const double quarter = static_cast<double>(rng() % 4);
      yaw = M_PI / 2 * quarter + 0.05 * (2 * uniform(rng) - 1);
    } else {
      yaw = 2 * M_PI * uniform(rng);
    }
    const M3 turn = M3::rot_z(yaw) * orientations[opt->orientation];
    const Aabb box = group_box(turn);
    const V3 c = box.center(), e = 0.5 * box.size();
    // Footprints larger than the region stay centred on it (their centre of mass over it).
    const double rx = std::max(0.0, reg.hx - e.x - kRegionMargin);
    const double ry = std::max(0.0, reg.hy - e.y - kRegionMargin);
    const double dx = (2 * uniform(rng) - 1) * rx, dy = (2 * uniform(rng) - 1) * ry;
    const V3 local{reg.center.x + dx - c.x, reg.center.y + dy - c.y,
                   reg.center.z - box.lo.z + drop_};
    const Frame pose = base * Frame{turn, local};
    pose_group(bodies_, g, pose);
    if (rules.keep_clear) {
      const Aabb foot = footprint();
      for (const Aabb& k : layout_.keep_clear)
        if (foot.lo.x < k.hi.x && k.lo.x < foot.hi.x && foot.lo.y < k.hi.y && k.lo.y < foot.hi.y)
          return false;
    }
    if (!stack) return !collides(g, others);
    // Rest it on the movable things already there (iGibson finds the support by casting rays
    // down from above), below the cavity's ceiling.
    const Aabb foot = footprint();
    const double floor_z = base.apply(reg.center).z;
    double support = -1e300;
    for (BodyIndex o : indices<BodyIndex>(bodies_)) {
      if (!bodies_[o].movable || ignored_[o] || o == owner || in_group(g, o)) continue;
      const Aabb ob = bodies_[o].world_aabb();
      if (ob.lo.x < foot.hi.x && foot.lo.x < ob.hi.x && ob.lo.y < foot.hi.y &&
          foot.lo.y < ob.hi.y && ob.hi.z > foot.lo.z && ob.lo.z > floor_z - 0.01)
        support = std::max(support, ob.hi.z);
    }
    if (support < -1e299) return false;
    const double lift = support + drop_ - foot.lo.z;
    if (cavity && foot.hi.z + lift > floor_z + reg.height - clearance_) return false;
    pose_group(bodies_, g, Frame::at({0, 0, lift}) * pose);
    return !collides(g, others);
  };
  // Checked clear at the drop height, it is let go just above its support: a shorter fall
  // settles sooner.
  auto lower = [&] {
    const Frame down = Frame::at({0, 0, -(drop_ - kReleaseGap)});
    pose_group(bodies_, g, down * bodies_[g.bodies.front()].pose);
    return true;
  };
  // Free spots first; only then on top of what is already there.
  for (int t = 0; t < tries; ++t)
    if (attempt(t, false)) return lower();
  if (!rules.stack) return false;
  for (int t = 0; t < tries; ++t)
    if (attempt(t, true)) return lower();
  return false;
}

Region PoseSampler::front_strip(BodyIndex furniture, const Group& g, const Body& floor) const {
  Aabb held_box;
  for (BodyIndex b : g.bodies) held_box.add(bodies_[b].world_aabb());
  const double depth = std::max(held_box.size().x, held_box.size().y) + 0.05;
  // The piece without its doors, which may stand open in front of it.
  const Body& piece = bodies_[furniture];
  Aabb f;
  for (const Solid& s : piece.parts.front().solids) f.add(solid_aabb(s, piece.pose));
  const V3 spot = layout_.spot[furniture];
  // Within reach of the piece's centre rays (nextto), a little wider than the object, and on
  // the floor.
  const Region& room = floor.tops.front();
  const V3 room_lo = floor.pose.apply(room.center) - V3{room.hx, room.hy, 0};
  const V3 room_hi = floor.pose.apply(room.center) + V3{room.hx, room.hy, 0};
  const double x0 = std::max({f.lo.x, spot.x - 0.35 - depth / 2, room_lo.x});
  const double x1 = std::max(x0, std::min({f.hi.x, spot.x + 0.35 + depth / 2, room_hi.x}));
  const double gap = 0.02;
  double y0 = spot.y < f.center().y ? f.lo.y - gap - depth : f.hi.y + gap;
  double y1 = y0 + depth;
  y0 = std::max(y0, room_lo.y);
  y1 = std::max(y0, std::min(y1, room_hi.y));
  return {{0.5 * (x0 + x1) - floor.pose.p.x, 0.5 * (y0 + y1) - floor.pose.p.y, 0},
          0.5 * (x1 - x0),
          0.5 * (y1 - y0),
          0};
}

std::vector<Region> clip_to_room(const Body& furniture, const std::vector<Region>& regions,
                                 const Room& r) {
  if (furniture.pose.R.r[0].x < 0.999) return regions;
  std::vector<Region> out;
  for (const Region& g : regions) {
    const V3 c = furniture.pose.apply(g.center);
    const double x0 = std::max(c.x - g.hx, r.x0), x1 = std::min(c.x + g.hx, r.x1);
    const double y0 = std::max(c.y - g.hy, r.y0), y1 = std::min(c.y + g.hy, r.y1);
    if (x1 <= x0 || y1 <= y0) continue;
    const V3 mid = furniture.pose.inverse_apply({0.5 * (x0 + x1), 0.5 * (y0 + y1), c.z});
    out.push_back({mid, 0.5 * (x1 - x0), 0.5 * (y1 - y0), g.height});
  }
  return out;
}

InitialPlan plan_initial(const std::vector<Literal>& init,
                         const IndexedVector<ObjectIndex, bool>& fixed, ObjectIndex agent,
                         const IndexedVector<ObjectIndex, std::string>& names) {
  InitialPlan plan;
  plan.primary.assign(fixed.size(), nullptr);
  // Each movable object's primary literal: inside, else ontop, under, onfloor.
  for (const Literal& l : init) {
    const ObjectIndex a{l.a}, b{l.b};
    const int prio = init_priority(l.predicate);
    if (prio < 0)
      throw Error("cannot realise initial literal (" + std::string(predicate_name(l.predicate)) +
                  " " + names[a] + " " + names[b] +
                  "): the simbody scene samples only inside, ontop, under and onfloor");
    if (fixed[a])
      throw Error("cannot realise initial literal (" + std::string(predicate_name(l.predicate)) +
                  " " + names[a] + " ...): fixed furniture does not move");
    const Literal*& p = plan.primary[a];
    if (p == nullptr || prio < init_priority(p->predicate)) p = &l;
  }
  // Supports before what rests on them.
  IndexedVector<ObjectIndex, char> placed(fixed.size(), 0);
  for (ObjectIndex o : indices<ObjectIndex>(fixed))
    if (o == agent || fixed[o]) placed[o] = 1;
  for (bool progress = true; progress;) {
    progress = false;
    for (ObjectIndex o : indices<ObjectIndex>(fixed)) {
      if (placed[o]) continue;
      const Literal* l = plan.primary[o];
      if (l != nullptr && !placed[ObjectIndex{l->b}]) continue;
      plan.order.push_back(o);
      placed[o] = 1;
      progress = true;
    }
  }
  if (std::count(placed.begin(), placed.end(), 0) != 0)
    throw Error("cannot realise the initial state: objects rest on each other in a cycle");
  return plan;
}

}  // namespace lithe::simbody
