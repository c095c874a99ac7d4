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

// Bounding box of the group in a frame turned by `turn`, relative to the held body.
Aabb group_box(const Bodies& bodies, const Group& g, const M3& turn) {
  Aabb box;
  for (size_t k = 0; k < g.bodies.size(); ++k) {
    const Body& b = bodies[g.bodies[k]];
    const Frame f = Frame{turn, {}} * g.offsets[k];
    for (const Part& part : b.parts)
      for (const Solid& s : part.solids) box.add(solid_aabb(s, f));
  }
  return box;
}

Aabb footprint(const Bodies& bodies, const Group& g) {
  Aabb foot;
  for (BodyIndex b : g.bodies) foot.add(bodies[b].world_aabb());
  return foot;
}

// Into a cavity every other try goes square to its walls, so long things fit.
// The two draws of a square yaw in a stated order: as operands of one `+` their order
// would be the compiler's choice, and two compilers could sample different poses.
double sample_yaw(bool square, Rng& rng) {
  if (square) {
    const double quarter = static_cast<double>(rng() % 4);
    return M_PI / 2 * quarter + 0.05 * (2 * uniform(rng) - 1);
  }
  return 2 * M_PI * uniform(rng);
}

}  // namespace

// One group's sampling: where it may go (a region with the orientation that fits there,
// weighted by the region's area) and what it must not hit.
struct PoseSampler::Sampling {
  struct Option {
    size_t region;
    size_t orientation;
    double weight;
  };
  const Group& g;
  const std::vector<Region>& regions;
  BodyIndex owner;
  SampleRules rules;
  Frame base;  // the owner's pose
  std::vector<M3> orientations;
  std::vector<Option> options;
  double total = 0;  // of the options' weights
  std::vector<Collider> others;

  const Option& pick(Rng& rng) const {
    double pick = uniform(rng) * total;
    const Option* opt = &options.back();
    for (const Option& o : options) {
      if (pick < o.weight) {
        opt = &o;
        break;
      }
      pick -= o.weight;
    }
    return *opt;
  }
};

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

bool PoseSampler::sample_in(const Group& g, const std::vector<Region>& regions, BodyIndex owner,
                            SampleRules rules, Rng& rng, int tries) {
  if (regions.empty()) return false;
  Sampling sm{g, regions, owner, rules, owner.valid() ? bodies_[owner].pose : Frame{}};
  if (sm.base.R.r[2].z < kUpright) return false;  // a toppled support holds nothing
  const Body& held = bodies_[g.bodies.front()];
  // Orientations to try: upright, then on either side (a stack travels upright only).
  sm.orientations.push_back(M3{});
  if (held.sphere_radius == 0 && g.bodies.size() == 1) {
    sm.orientations.push_back(M3::rot_y(M_PI / 2));
    sm.orientations.push_back(M3::rot_x(M_PI / 2));
  }
  // (region, orientation) pairs where the group fits in height.
  for (size_t r = 0; r < regions.size(); ++r) {
    for (size_t k = 0; k < sm.orientations.size(); ++k) {
      const double height = group_box(bodies_, g, sm.orientations[k]).size().z;
      if (rules.cavity && height + drop_ + clearance_ > regions[r].height) continue;
      const double w = regions[r].hx * regions[r].hy;
      sm.options.push_back({r, k, w});
      sm.total += w;
      break;  // the first orientation that fits is the one used there
    }
  }
  if (sm.options.empty() || sm.total <= 0) return false;
  sm.others = colliders_around(g);
  // Free spots first; only then on top of what is already there.
  for (int t = 0; t < tries; ++t)
    if (attempt(sm, t, false, rng)) return lower(g);
  if (!rules.stack) return false;
  for (int t = 0; t < tries; ++t)
    if (attempt(sm, t, true, rng)) return lower(g);
  return false;
}

// One sampled pose; `stack` lets it rest on movable things already there.
bool PoseSampler::attempt(const Sampling& sm, int t, bool stack, Rng& rng) {
  const Group& g = sm.g;
  const Sampling::Option& opt = sm.pick(rng);
  const Region& reg = sm.regions[opt.region];
  const double yaw = sample_yaw(sm.rules.cavity && t % 2 == 1, rng);
  const M3 turn = M3::rot_z(yaw) * sm.orientations[opt.orientation];
  const Aabb box = group_box(bodies_, g, turn);
  const V3 c = box.center(), e = 0.5 * box.size();
  // Footprints larger than the region stay centred on it (their centre of mass over it).
  const double rx = std::max(0.0, reg.hx - e.x - kRegionMargin);
  const double ry = std::max(0.0, reg.hy - e.y - kRegionMargin);
  const double dx = (2 * uniform(rng) - 1) * rx, dy = (2 * uniform(rng) - 1) * ry;
  const V3 local{reg.center.x + dx - c.x, reg.center.y + dy - c.y, reg.center.z - box.lo.z + drop_};
  const Frame pose = sm.base * Frame{turn, local};
  pose_group(bodies_, g, pose);
  if (sm.rules.keep_clear) {
    const Aabb foot = footprint(bodies_, g);
    for (const Aabb& k : layout_.keep_clear)
      if (foot.lo.x < k.hi.x && k.lo.x < foot.hi.x && foot.lo.y < k.hi.y && k.lo.y < foot.hi.y)
        return false;
  }
  if (!stack) return !collides(g, sm.others);
  return rest_on_movables(sm, reg, pose);
}

// Rests the group posed at `pose` on the movable things already there (iGibson finds the
// support by casting rays down from above), below the cavity's ceiling.
bool PoseSampler::rest_on_movables(const Sampling& sm, const Region& reg, const Frame& pose) {
  const Group& g = sm.g;
  const Aabb foot = footprint(bodies_, g);
  const double floor_z = sm.base.apply(reg.center).z;
  double support = -1e300;
  for (BodyIndex o : indices<BodyIndex>(bodies_)) {
    if (!bodies_[o].movable || ignored_[o] || o == sm.owner || in_group(g, o)) continue;
    const Aabb ob = bodies_[o].world_aabb();
    if (ob.lo.x < foot.hi.x && foot.lo.x < ob.hi.x && ob.lo.y < foot.hi.y && foot.lo.y < ob.hi.y &&
        ob.hi.z > foot.lo.z && ob.lo.z > floor_z - 0.01)
      support = std::max(support, ob.hi.z);
  }
  if (support < -1e299) return false;
  const double lift = support + drop_ - foot.lo.z;
  if (sm.rules.cavity && foot.hi.z + lift > floor_z + reg.height - clearance_) return false;
  pose_group(bodies_, g, Frame::at({0, 0, lift}) * pose);
  return !collides(g, sm.others);
}

// Checked clear at the drop height, the group is let go just above its support: a shorter fall
// settles sooner.
bool PoseSampler::lower(const Group& g) {
  const Frame down = Frame::at({0, 0, -(drop_ - kReleaseGap)});
  pose_group(bodies_, g, down * bodies_[g.bodies.front()].pose);
  return true;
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
