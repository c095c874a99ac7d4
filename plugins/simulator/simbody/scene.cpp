#include "scene.h"

#include <algorithm>
#include <cmath>

#include "lithe/sdk/error.h"
#include "measure.h"
#include "shapes.h"

namespace lithe::simbody {

using world::Placement;
using world::PlaceOutcome;
using world::uniform;

namespace {

constexpr double kUpright = 0.985;      // cos(0.17 rad): iGibson's max angle of a support with z
constexpr double kRegionMargin = 0.01;  // a sampled footprint stays this far inside its region
constexpr double kHandHeight = 1.1;     // m above the floor, where the held object hangs
constexpr double kReleaseGap = 0.001;   // m above its support, where a placed object is let go
// Initial poses get more tries than a primitive's placement (iGibson: 100 trials, 10 times).
constexpr int kInitTries = 5;

uint32_t bit_of(Predicate p) { return uint32_t{1} << static_cast<int>(p); }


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

Scene::Scene(const ActivityData& activity, std::vector<ObjectSpec> specs, const SceneConfig& config)
    : config_(config) {
  build(activity, specs);
}

void Scene::build(const ActivityData& activity, const std::vector<ObjectSpec>& specs) {
  agent_ = activity.agent();
  room_names_ = activity.rooms;
  const size_t n = activity.objects.size();
  // Relations are bit rows of world::kMaxObjects bits.
  if (n > static_cast<size_t>(world::kMaxObjects))
    throw InvalidArgument("activity '" + activity.name + "' has more than " +
                          std::to_string(world::kMaxObjects) + " objects");
  objects_.assign(n, Object{});
  names_.assign(n, std::string());
  // One floor body per room, named after the room's first floor object.
  floor_bodies_.assign(room_names_.size(), -1);
  for (size_t r = 0; r < room_names_.size(); ++r) {
    floor_bodies_[r] = static_cast<int>(pristine_.size());
    Body placeholder;
    placeholder.name = "floor of " + room_names_[r];
    pristine_.push_back(placeholder);
    body_objects_.push_back(-1);
  }
  ground_ = static_cast<int>(pristine_.size());
  pristine_.emplace_back().name = "ground";
  body_objects_.push_back(-1);
  for (size_t i = 0; i < n; ++i) {
    const ObjectInfo& info = activity.objects[i];
    names_[i] = info.display_name.empty() ? info.name : info.display_name;
    Object& o = objects_[i];
    o.fixed = info.fixed();
    o.room = info.room;
    if (static_cast<int>(i) == agent_) continue;
    const ObjectSpec& spec = specs[i];
    if (spec.shape == "floor") {
      if (!o.fixed)
        throw InvalidArgument("object '" + names_[i] +
                              "' is a floor but no inroom puts it in a room");
      o.floor = true;
      o.body = floor_bodies_[static_cast<size_t>(o.room)];
      if (body_objects_[static_cast<size_t>(o.body)] < 0) {
        body_objects_[static_cast<size_t>(o.body)] = static_cast<int>(i);
        pristine_[static_cast<size_t>(o.body)].name = names_[i];
      }
      continue;
    }
    if (!o.fixed && placing_of(spec.shape) == Placing::InWall)
      throw InvalidArgument("object '" + names_[i] + "' has shape '" + spec.shape +
                            "', which is set into a wall, but no inroom puts it in a room");
    Body b = build_body(names_[i], spec.shape, spec.size, spec.mass);
    // Furniture shapes can be free objects (a highchair) and small shapes furniture.
    b.movable = !o.fixed;
    b.mass = spec.mass;
    o.body = static_cast<int>(pristine_.size());
    pristine_.push_back(b);
    body_objects_.push_back(static_cast<int>(i));
    if (o.fixed) pieces_.push_back({o.body, o.room});
  }
  for (const Literal& l : activity.init) {
    if (!is_kinematic(l.predicate) || l.negations != 0) continue;
    if (l.a == agent_) {
      if (l.predicate == Predicate::OnFloor) agent_floor_ = l.b;
      continue;
    }
    init_.push_back(l);
  }
  // under(a, f) with onfloor(a, floor of another room): f must reach into that room.
  for (const Literal& u : init_) {
    if (u.predicate != Predicate::Under || !objects_[static_cast<size_t>(u.b)].fixed) continue;
    for (const Literal& f : init_) {
      if (f.predicate != Predicate::OnFloor || f.a != u.a) continue;
      const int room = objects_[static_cast<size_t>(f.b)].room;
      if (room != objects_[static_cast<size_t>(u.b)].room) bridges_.push_back({body_of(u.b), room});
    }
  }
}

int Scene::body_object(int body) const { return body_objects_[static_cast<size_t>(body)]; }

int Scene::room_of(int object) const {
  const Object& o = objects_[static_cast<size_t>(object)];
  if (o.fixed) return o.room;
  if (o.body < 0) return robot_room_;
  if (ignored_[static_cast<size_t>(o.body)]) return robot_room_;
  return layout_.room_at(bodies_[static_cast<size_t>(o.body)].pose.p);
}

std::string Scene::explain(Predicate p, int a, int b) const {
  const Measurer m(bodies_);
  std::string room;
  if (p == Predicate::OnFloor) {
    const int r = layout_.room_at(m.box(body_of(a)).center());
    room =
        "; its centre is in room " + (r >= 0 ? layout_.rooms[static_cast<size_t>(r)].name : "none");
  }
  return names_[static_cast<size_t>(a)] + " / " + names_[static_cast<size_t>(b)] + ": " +
         m.explain(p, body_of(a), body_of(b), config_.touch_tolerance) + room;
}

SettleReport Scene::settle(std::vector<int> awake) {
  SettleReport r = simbody::settle(bodies_, awake, ignored_, config_.physics);
  if (!r.awake.empty()) ++stats_.settles;
  stats_.steps += r.steps;
  stats_.sim_time += r.sim_time;
  if (!r.at_rest) ++stats_.unsettled;
  return r;
}

// ---------------------------------------------------------------------------------------
// Sampling

void Scene::pose_group(const Group& g, const Frame& held_pose) {
  for (size_t k = 0; k < g.bodies.size(); ++k)
    bodies_[static_cast<size_t>(g.bodies[k])].pose = held_pose * g.offsets[k];
}

std::vector<Collider> Scene::colliders_around(const Group& g) const {
  std::vector<Collider> out;
  for (size_t o = 0; o < bodies_.size(); ++o)
    if (!ignored_[o] &&
        std::find(g.bodies.begin(), g.bodies.end(), static_cast<int>(o)) == g.bodies.end())
      out.push_back(make_collider(bodies_[o]));
  return out;
}

bool Scene::collides(const Group& g, const std::vector<Collider>& others) const {
  for (int b : g.bodies) {
    const Collider mine = make_collider(bodies_[static_cast<size_t>(b)]);
    for (const Collider& other : others)
      if (simbody::touching(mine, other, config_.clearance)) return true;
  }
  return false;
}

bool Scene::sample_in(const Group& g, const std::vector<Region>& regions, int owner, Rules rules,
                      Rng& rng, int tries) {
  const bool cavity = rules.cavity;
  if (regions.empty()) return false;
  const Frame base = owner >= 0 ? bodies_[static_cast<size_t>(owner)].pose : Frame{};
  if (base.R.r[2].z < kUpright) return false;  // a toppled support holds nothing
  const Body& held = bodies_[static_cast<size_t>(g.bodies.front())];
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
      const Body& b = bodies_[static_cast<size_t>(g.bodies[k])];
      const Frame f = Frame{turn, {}} * g.offsets[k];
      for (const Part& part : b.parts)
        for (const Solid& s : part.solids) box.add(solid_aabb(s, f));
    }
    return box;
  };
  auto footprint = [&] {
    Aabb foot;
    for (int b : g.bodies) foot.add(bodies_[static_cast<size_t>(b)].world_aabb());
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
      if (cavity && height + config_.drop + config_.clearance > regions[r].height) continue;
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
    const double yaw = cavity && (t % 2 == 1) ? M_PI / 2 * static_cast<double>(rng() % 4) +
                                                    0.05 * (2 * uniform(rng) - 1)
                                              : 2 * M_PI * uniform(rng);
    const M3 turn = M3::rot_z(yaw) * orientations[opt->orientation];
    const Aabb box = group_box(turn);
    const V3 c = box.center(), e = 0.5 * box.size();
    // Footprints larger than the region stay centred on it (their centre of mass over it).
    const double rx = std::max(0.0, reg.hx - e.x - kRegionMargin);
    const double ry = std::max(0.0, reg.hy - e.y - kRegionMargin);
    const double dx = (2 * uniform(rng) - 1) * rx, dy = (2 * uniform(rng) - 1) * ry;
    const V3 local{reg.center.x + dx - c.x, reg.center.y + dy - c.y,
                   reg.center.z - box.lo.z + config_.drop};
    const Frame pose = base * Frame{turn, local};
    pose_group(g, pose);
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
    for (size_t o = 0; o < bodies_.size(); ++o) {
      if (!bodies_[o].movable || ignored_[o] || static_cast<int>(o) == owner ||
          std::find(g.bodies.begin(), g.bodies.end(), static_cast<int>(o)) != g.bodies.end())
        continue;
      const Aabb ob = bodies_[o].world_aabb();
      if (ob.lo.x < foot.hi.x && foot.lo.x < ob.hi.x && ob.lo.y < foot.hi.y &&
          foot.lo.y < ob.hi.y && ob.hi.z > foot.lo.z && ob.lo.z > floor_z - 0.01)
        support = std::max(support, ob.hi.z);
    }
    if (support < -1e299) return false;
    const double lift = support + config_.drop - foot.lo.z;
    if (cavity && foot.hi.z + lift > floor_z + reg.height - config_.clearance) return false;
    pose_group(g, Frame::at({0, 0, lift}) * pose);
    return !collides(g, others);
  };
  // Checked clear at the drop height, it is let go just above its support: a shorter fall
  // settles sooner.
  auto lower = [&] {
    const Frame down = Frame::at({0, 0, -(config_.drop - kReleaseGap)});
    pose_group(g, down * bodies_[static_cast<size_t>(g.bodies.front())].pose);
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

// ---------------------------------------------------------------------------------------
// Reset

std::vector<Region> Scene::beneath_in_room(int object, const Body& furniture,
                                           const std::vector<Region>& regions) const {
  // Only an unturned piece is clipped (bridging pieces stand square to the rooms).
  int room = -1;
  for (const Literal& l : init_)
    if (l.predicate == Predicate::OnFloor && l.a == object)
      room = objects_[static_cast<size_t>(l.b)].room;
  if (room < 0 || furniture.pose.R.r[0].x < 0.999) return regions;
  const Room& r = layout_.rooms[static_cast<size_t>(room)];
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

Region Scene::front_strip(int furniture, const Group& g, const Body& floor) const {
  Aabb held_box;
  for (int b : g.bodies) held_box.add(bodies_[static_cast<size_t>(b)].world_aabb());
  const double depth = std::max(held_box.size().x, held_box.size().y) + 0.05;
  // The piece without its doors, which may stand open in front of it.
  const Body& piece = bodies_[static_cast<size_t>(furniture)];
  Aabb f;
  for (const Solid& s : piece.parts.front().solids) f.add(solid_aabb(s, piece.pose));
  const V3 spot = layout_.spot[static_cast<size_t>(furniture)];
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

bool Scene::sample_initial(Rng& rng, const OpenChoices& choices, std::string& failed) {
  bodies_ = pristine_;
  layout_ = lay_out(bodies_, pieces_, floor_bodies_, ground_, room_names_, bridges_, rng);
  held_ = -1;
  carried_ = Group{};
  // Movable bodies take part in contact once placed.
  ignored_.assign(bodies_.size(), false);
  for (size_t b = 0; b < bodies_.size(); ++b) ignored_[b] = bodies_[b].movable;

  // Each movable object's primary literal: inside, else ontop, under, onfloor.
  const int n = n_objects();
  std::vector<const Literal*> primary(static_cast<size_t>(n), nullptr);
  for (const Literal& l : init_) {
    const int prio = init_priority(l.predicate);
    if (prio < 0)
      throw Error("cannot realise initial literal (" + std::string(predicate_name(l.predicate)) +
                  " " + names_[static_cast<size_t>(l.a)] + " " + names_[static_cast<size_t>(l.b)] +
                  "): the simbody scene samples only inside, ontop, under and onfloor");
    if (objects_[static_cast<size_t>(l.a)].fixed)
      throw Error("cannot realise initial literal (" + std::string(predicate_name(l.predicate)) +
                  " " + names_[static_cast<size_t>(l.a)] + " ...): fixed furniture does not move");
    const Literal*& p = primary[static_cast<size_t>(l.a)];
    if (p == nullptr || prio < init_priority(p->predicate)) p = &l;
  }
  // Supports before what rests on them.
  std::vector<int> order;
  std::vector<char> placed(static_cast<size_t>(n), 0);
  for (int o = 0; o < n; ++o)
    if (o == agent_ || objects_[static_cast<size_t>(o)].fixed) placed[static_cast<size_t>(o)] = 1;
  for (bool progress = true; progress;) {
    progress = false;
    for (int o = 0; o < n; ++o) {
      if (placed[static_cast<size_t>(o)]) continue;
      const Literal* l = primary[static_cast<size_t>(o)];
      if (l != nullptr && !placed[static_cast<size_t>(l->b)]) continue;
      order.push_back(o);
      placed[static_cast<size_t>(o)] = 1;
      progress = true;
    }
  }
  if (std::count(placed.begin(), placed.end(), 0) != 0)
    throw Error("cannot realise the initial state: objects rest on each other in a cycle");

  for (int o : order) {
    const int body = body_of(o);
    const Group g{{body}, {Frame{}}};
    const Literal* l = primary[static_cast<size_t>(o)];
    int target = -1;
    Placement how = Placement::OnFloor;
    auto choice = [](const std::vector<int>& v, int object) {
      return static_cast<size_t>(object) < v.size() ? v[static_cast<size_t>(object)] : -1;
    };
    if (l == nullptr) {
      // Unplaced objects lie on a random floor, as in the symbolic world.
      const int room = choice(choices.room, o);
      target = floor_bodies_[room >= 0 ? static_cast<size_t>(room) : rng() % floor_bodies_.size()];
    } else {
      target = body_of(l->b);
      how = l->predicate == Predicate::Inside           ? Placement::Inside
            : l->predicate == Predicate::Under          ? Placement::Beneath
            : objects_[static_cast<size_t>(l->b)].floor ? Placement::OnFloor
                                                        : Placement::OnTop;
    }
    const Body& t = bodies_[static_cast<size_t>(target)];
    std::vector<Region> regions = how == Placement::Inside    ? t.cavities
                                  : how == Placement::Beneath ? t.beneath
                                                              : t.tops;
    if (how == Placement::Beneath) regions = beneath_in_room(o, t, regions);
    ignored_[static_cast<size_t>(body)] = false;
    const bool floor = how == Placement::OnFloor;
    const Rules rules{how == Placement::Inside || how == Placement::Beneath, floor, !floor};
    // Beside its chosen piece of furniture if it can, else anywhere on the floor.
    const int beside = floor ? choice(choices.beside, o) : -1;
    if (beside >= 0 &&
        objects_[static_cast<size_t>(beside)].room ==
            layout_.room_of_body[static_cast<size_t>(target)] &&
        sample_in(g, {front_strip(body_of(beside), g, t)}, target, Rules{}, rng,
                  config_.place_tries))
      continue;
    if (!sample_in(g, regions, target, rules, rng, kInitTries * config_.place_tries)) {
      failed = "no free pose for " + names_[static_cast<size_t>(o)] +
               (l ? " (" + std::string(predicate_name(l->predicate)) + " " +
                        names_[static_cast<size_t>(l->b)] + ")"
                  : std::string(" on a floor"));
      return false;
    }
  }
  std::vector<int> all;
  for (int o : order) all.push_back(body_of(o));
  settle(all);
  return initial_literals_hold(failed);
}

bool Scene::initial_literals_hold(std::string& failed) const {
  world::Relations rel;
  measure(rel);
  failed.clear();
  for (const Literal& l : init_) {
    if (rel.holds(l.predicate, l.a, l.b)) continue;
    if (!failed.empty()) failed += ", ";
    failed += "(" + std::string(predicate_name(l.predicate)) + " " +
              names_[static_cast<size_t>(l.a)] + " " + names_[static_cast<size_t>(l.b)] + ")";
  }
  return failed.empty();
}

void Scene::reset(Rng& rng, const OpenChoices& choices) {
  std::string failed;
  bool ok = false;
  for (int attempt = 0; attempt < config_.reset_tries && !ok; ++attempt) {
    ++stats_.reset_samples;
    // The robot stands where initial literals can be measured from (reach does not matter
    // for them); its start is chosen below.
    robot_room_ = 0;
    ok = sample_initial(rng, choices, failed);
  }
  if (!ok)
    throw Error("cannot realise the initial state geometrically after " +
                std::to_string(config_.reset_tries) + " samples; last failure: " + failed);
  // The robot starts in the room of its floor, at a random piece of furniture or mid-room.
  const int room = agent_floor_ >= 0 ? objects_[static_cast<size_t>(agent_floor_)].room : 0;
  std::vector<int> places{-1};
  for (const Piece& p : pieces_)
    if (p.room == room) places.push_back(p.body);
  if (choices.robot_at == OpenChoices::kAny) {
    robot_at_ = places[static_cast<size_t>(rng() % places.size())];
  } else {
    const bool here =
        choices.robot_at >= 0 && objects_[static_cast<size_t>(choices.robot_at)].room == room;
    robot_at_ = here ? body_of(choices.robot_at) : -1;
  }
  move_robot(layout_.spot[static_cast<size_t>(
      robot_at_ >= 0 ? robot_at_ : floor_bodies_[static_cast<size_t>(room)])]);
}

// ---------------------------------------------------------------------------------------
// Measuring

void Scene::measure(world::Relations& out) const {
  const int n = n_objects();
  out.clear(n);
  const Measurer m(bodies_);
  for (int a = 0; a < n; ++a) {
    const Object& oa = objects_[static_cast<size_t>(a)];
    if (oa.body < 0) continue;
    if (ignored_[static_cast<size_t>(oa.body)]) out.carried |= world::bit(a);
    if (in_reach(a)) out.in_reach |= world::bit(a);
    if (room_of(a) == robot_room_) out.same_room |= world::bit(a);
    for (int b = 0; b < n; ++b) {
      const uint32_t r = relate(m, a, b);
      for (int p = 0; p < world::kNumKinematic; ++p)
        if ((r >> p) & 1u) out.set(static_cast<Predicate>(p), a, b);
    }
  }
}

bool Scene::in_reach(int o) const {
  const Object& ob = objects_[static_cast<size_t>(o)];
  if (ignored_[static_cast<size_t>(ob.body)]) return true;
  if (ob.floor) return ob.room == robot_room_;
  const V3 eye{robot_.x, robot_.y, config_.robot_height};
  return norm(bodies_[static_cast<size_t>(ob.body)].center() - eye) < config_.reach;
}

uint32_t Scene::relate(const Measurer& m, int a, int b) const {
  const Object& oa = objects_[static_cast<size_t>(a)];
  const Object& ob = objects_[static_cast<size_t>(b)];
  if (b == a || oa.body < 0 || ob.body < 0 || ob.body == oa.body) return 0;
  // Things in the hand relate only to each other. Two pieces of furniture never change their
  // relation within an episode, and the world model has none: not measured.
  if (ignored_[static_cast<size_t>(oa.body)] != ignored_[static_cast<size_t>(ob.body)] ||
      (oa.fixed && ob.fixed))
    return 0;
  const double tol = config_.touch_tolerance;
  if (oa.floor) return m.touching(oa.body, ob.body, tol) ? bit_of(Predicate::Touching) : 0;
  if (!m.box(oa.body).overlaps(m.box(ob.body), 1.0)) return 0;
  const bool touch = m.touching(oa.body, ob.body, tol);
  uint32_t r = touch ? bit_of(Predicate::Touching) : 0;
  if (ob.floor) {
    const int room = layout_.room_at(m.box(oa.body).center());
    if (touch && room == ob.room) r |= bit_of(Predicate::OnFloor);
    return r;
  }
  if (touch && m.above(oa.body, ob.body)) r |= bit_of(Predicate::OnTop);
  if (m.under(oa.body, ob.body)) r |= bit_of(Predicate::Under);
  if (m.inside(oa.body, ob.body)) r |= bit_of(Predicate::Inside);
  if (m.nextto(oa.body, ob.body)) r |= bit_of(Predicate::NextTo);
  return r;
}

// ---------------------------------------------------------------------------------------
// Primitives

void Scene::move_robot(V3 spot) {
  robot_ = {spot.x, spot.y, 0};
  const int room = layout_.room_at(robot_);
  if (room >= 0) robot_room_ = room;
  // What the hand holds travels with the robot.
  if (held_ >= 0) {
    const M3& turn = bodies_[static_cast<size_t>(carried_.bodies.front())].pose.R;
    pose_group(carried_, Frame{turn, {robot_.x, robot_.y, kHandHeight}});
  }
}

int Scene::place_of(int object) const {
  const Object& o = objects_[static_cast<size_t>(object)];
  if (o.floor) return -1;
  if (o.fixed) return o.body;
  const V3 p = bodies_[static_cast<size_t>(o.body)].pose.p;
  // The piece of furniture it is on, in or under: the smallest whose box holds its centre.
  int best = -1;
  double best_volume = 0;
  for (const Piece& piece : pieces_) {
    const Aabb box = bodies_[static_cast<size_t>(piece.body)].world_aabb();
    if (p.x < box.lo.x || p.x > box.hi.x || p.y < box.lo.y || p.y > box.hi.y || p.z < box.lo.z)
      continue;
    const V3 s = box.size();
    const double volume = s.x * s.y * std::max(s.z, 0.01);
    if (best < 0 || volume < best_volume) {
      best = piece.body;
      best_volume = volume;
    }
  }
  return best;
}

V3 Scene::spot_for(int object) const {
  const Object& o = objects_[static_cast<size_t>(object)];
  const int place = place_of(object);
  if (place >= 0 || o.floor) return layout_.spot[static_cast<size_t>(place >= 0 ? place : o.body)];
  // On a floor: stand beside it, clear of furniture, preferring the side towards the middle
  // of its room.
  const V3 p = bodies_[static_cast<size_t>(o.body)].pose.p;
  const int room = layout_.room_at(p);
  if (room < 0) return {p.x, p.y, 0};
  const Room& r = layout_.rooms[static_cast<size_t>(room)];
  const double toward = p.y > 0.5 * (r.y0 + r.y1) ? -1 : 1;
  for (V3 d : {V3{0, toward, 0}, V3{1, 0, 0}, V3{-1, 0, 0}, V3{0, -toward, 0}}) {
    const V3 spot = p + 0.6 * d;
    bool clear = r.contains(spot.x, spot.y);
    for (const Piece& piece : pieces_) {
      const Aabb box = bodies_[static_cast<size_t>(piece.body)].world_aabb();
      if (spot.x > box.lo.x && spot.x < box.hi.x && spot.y > box.lo.y && spot.y < box.hi.y)
        clear = false;
    }
    if (clear) return {spot.x, spot.y, 0};
  }
  return {p.x, p.y, 0};
}

void Scene::navigate(int target) {
  // The robot works at the target's furniture from now on, even if it need not walk there.
  const int place = place_of(target);
  if (place >= 0) robot_at_ = place;
  if (in_reach(target)) return;
  robot_at_ = place;
  move_robot(spot_for(target));
}

Scene::Group Scene::group_of(int object, const Measurer& m) const {
  Group g;
  std::vector<int> members{object};
  for (size_t k = 0; k < members.size(); ++k) {
    for (int o = 0; o < n_objects(); ++o) {
      if (objects_[static_cast<size_t>(o)].fixed || objects_[static_cast<size_t>(o)].body < 0)
        continue;
      if (std::find(members.begin(), members.end(), o) != members.end()) continue;
      // Resting on or in it, and lower down nothing of it: nested containers are both
      // "inside" each other by BEHAVIOR's centre rays, but only the upper one is carried.
      const bool rests =
          relate(m, o, members[k]) & (bit_of(Predicate::OnTop) | bit_of(Predicate::Inside));
      if (rests && bodies_[static_cast<size_t>(body_of(o))].world_aabb().lo.z >
                       bodies_[static_cast<size_t>(body_of(members[k]))].world_aabb().lo.z + 0.005)
        members.push_back(o);
    }
  }
  const Frame inv = bodies_[static_cast<size_t>(body_of(object))].pose.inverse();
  for (int o : members) {
    g.bodies.push_back(body_of(o));
    g.offsets.push_back(inv * bodies_[static_cast<size_t>(body_of(o))].pose);
  }
  return g;
}

bool Scene::grasp(int object, Rng& rng) {
  const int body = body_of(object);
  const Body& b = bodies_[static_cast<size_t>(body)];
  // Everything below is measured on the poses before the grasp.
  const Measurer m(bodies_);
  // Blocked: no headroom to reach in from above, and something between it and the robot.
  const Aabb box = b.world_aabb();
  auto hits_other = [&](V3 origin, V3 dir, double length) {
    for (size_t o = 0; o < bodies_.size(); ++o) {
      if (static_cast<int>(o) == body || ignored_[o]) continue;
      if (m.ray_hits(static_cast<int>(o), origin, dir, length)) return true;
    }
    return false;
  };
  const V3 top{b.pose.p.x, b.pose.p.y, box.hi.z + 1e-3};
  V3 towards{robot_.x - b.pose.p.x, robot_.y - b.pose.p.y, 0};
  const double dist = norm(towards);
  const bool from_above = !hits_other(top, {0, 0, 1}, config_.grasp_headroom);
  const bool from_side =
      dist < 1e-9 || !hits_other(b.pose.p, (1.0 / dist) * towards, std::min(dist, 1.0));
  if (!from_above && !from_side) return false;
  if (uniform(rng) >= config_.grasp_success) return false;

  const Group g = group_of(object, m);
  // What leaned on the group but does not travel with it is left to settle.
  std::vector<int> neighbours;
  for (size_t o = 0; o < bodies_.size(); ++o) {
    if (!bodies_[o].movable || ignored_[o]) continue;
    if (std::find(g.bodies.begin(), g.bodies.end(), static_cast<int>(o)) != g.bodies.end())
      continue;
    for (int member : g.bodies)
      if (m.touching(static_cast<int>(o), member, config_.touch_tolerance)) {
        neighbours.push_back(static_cast<int>(o));
        break;
      }
  }
  for (int member : g.bodies) ignored_[static_cast<size_t>(member)] = true;
  held_ = object;
  carried_ = g;
  move_robot(robot_);
  if (!neighbours.empty()) settle(neighbours);
  return true;
}

PlaceOutcome Scene::place(int held, int target, Placement how, Rng& rng) {
  const int tb = body_of(target);
  const Body& t = bodies_[static_cast<size_t>(tb)];
  const std::vector<Region>& regions = how == Placement::Inside    ? t.cavities
                                       : how == Placement::Beneath ? t.beneath
                                                                   : t.tops;
  const Group g = carried_;
  const std::vector<Frame> hand_poses = [&] {
    std::vector<Frame> v;
    for (int b : g.bodies) v.push_back(bodies_[static_cast<size_t>(b)].pose);
    return v;
  }();
  const bool inside = how == Placement::Inside || how == Placement::Beneath;
  bool found = false;
  if (how == Placement::OnFloor) {
    // Down in front of the furniture the robot works at (the world model puts it beside the
    // robot's place), then anywhere near the robot, then anywhere in the room.
    const int room_index = objects_[static_cast<size_t>(target)].room;
    const Room& room = layout_.rooms[static_cast<size_t>(room_index)];
    const V3 origin = t.pose.p;
    auto area = [&](double x0, double y0, double x1, double y1) {
      return Region{{0.5 * (x0 + x1) - origin.x, 0.5 * (y0 + y1) - origin.y, 0},
                    0.5 * (x1 - x0),
                    0.5 * (y1 - y0),
                    0};
    };
    const int tries = std::max(1, config_.place_tries / 3);
    if (robot_at_ >= 0 && layout_.room_of_body[static_cast<size_t>(robot_at_)] == room_index)
      found = sample_in(g, {front_strip(robot_at_, g, t)}, tb, Rules{}, rng, tries);
    const double x0 = std::max(room.x0, robot_.x - 1.0), x1 = std::min(room.x1, robot_.x + 1.0);
    const double y0 = std::max(room.y0, robot_.y - 1.0), y1 = std::min(room.y1, robot_.y + 1.0);
    const Rules floor_rules{false, true, false};
    if (!found && x1 > x0 && y1 > y0)
      found = sample_in(g, {area(x0, y0, x1, y1)}, tb, floor_rules, rng, tries);
    if (!found) found = sample_in(g, regions, tb, floor_rules, rng, tries);
  } else {
    found = sample_in(g, regions, tb, Rules{inside, false, true}, rng, config_.place_tries);
  }
  if (!found) {
    for (size_t k = 0; k < g.bodies.size(); ++k)
      bodies_[static_cast<size_t>(g.bodies[k])].pose = hand_poses[k];
    return PlaceOutcome::Kept;
  }
  for (int b : g.bodies) ignored_[static_cast<size_t>(b)] = false;
  held_ = -1;
  carried_ = Group{};
  settle(g.bodies);
  // The outcome is the one relation aimed for (the episode measures the rest next).
  const Predicate aim = how == Placement::OnTop     ? Predicate::OnTop
                        : how == Placement::OnFloor ? Predicate::OnFloor
                        : how == Placement::Inside  ? Predicate::Inside
                                                    : Predicate::Under;
  return relate(Measurer(bodies_), held, target) & bit_of(aim) ? PlaceOutcome::Placed
                                                               : PlaceOutcome::Dropped;
}

void Scene::set_open(int object, bool open) {
  const int body = body_of(object);
  Body& b = bodies_[static_cast<size_t>(body)];
  if (b.joints.empty()) return;
  for (Joint& j : b.joints) j.q = open ? j.open : j.closed;
  // Whatever the moving parts now overlap is pushed out by the contact forces.
  Body moving = b;
  moving.parts.erase(moving.parts.begin());
  const Collider parts = make_collider(moving);
  std::vector<int> pushed;
  for (size_t o = 0; o < bodies_.size(); ++o)
    if (bodies_[o].movable && !ignored_[o] &&
        simbody::touching(make_collider(bodies_[o]), parts, 0.0))
      pushed.push_back(static_cast<int>(o));
  if (!pushed.empty()) settle(pushed);
}

}  // namespace lithe::simbody
