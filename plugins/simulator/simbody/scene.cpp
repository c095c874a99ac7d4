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

constexpr double kHandHeight = 1.1;  // m above the floor, where the held object hangs
// Initial poses get more tries than a primitive's placement (iGibson: 100 trials, 10 times).
constexpr int kInitTries = 5;

uint32_t bit_of(Predicate p) { return uint32_t{1} << static_cast<int>(p); }

// An open choice per object (OpenChoices), -1 when none is given.
int choice(const std::vector<int>& v, ObjectIndex o) {
  return o.position() < v.size() ? v[o.position()] : -1;
}

}  // namespace

Scene::Scene(const ActivityData& activity, const std::vector<ObjectSpec>& specs,
             const SceneConfig& config)
    : config_(config) {
  build(activity, specs);
}

void Scene::build(const ActivityData& activity, const std::vector<ObjectSpec>& specs) {
  agent_ = ObjectIndex{activity.agent()};
  room_names_.vector() = activity.rooms;
  const size_t n = activity.objects.size();
  // Relations are bit rows of world::kMaxObjects bits.
  if (n > static_cast<size_t>(world::kMaxObjects))
    throw InvalidArgument("activity '" + activity.name + "' has more than " +
                          std::to_string(world::kMaxObjects) + " objects");
  objects_.assign(n, Object{});
  names_.assign(n, std::string());
  // One floor body per room, named after the room's first floor object.
  floor_bodies_.assign(room_names_.size(), BodyIndex{});
  for (RoomIndex r : indices<RoomIndex>(room_names_)) {
    Body placeholder;
    placeholder.name = "floor of " + room_names_[r];
    floor_bodies_[r] = pristine_.push_back(placeholder);
    body_objects_.push_back(ObjectIndex{});
  }
  Body ground;
  ground.name = "ground";
  ground_ = pristine_.push_back(ground);
  body_objects_.push_back(ObjectIndex{});
  for (ObjectIndex i : indices<ObjectIndex>(objects_)) {
    const ObjectInfo& info = activity.objects[i.position()];
    names_[i] = info.display_name.empty() ? info.name : info.display_name;
    Object& o = objects_[i];
    o.fixed = info.fixed();
    o.room = RoomIndex{info.room};
    if (i == agent_) continue;
    const ObjectSpec& spec = specs[i.position()];
    if (spec.shape == "floor") {
      if (!o.fixed)
        throw InvalidArgument("object '" + names_[i] +
                              "' is a floor but no inroom puts it in a room");
      o.floor = true;
      o.body = floor_bodies_[o.room];
      if (!body_objects_[o.body].valid()) {
        body_objects_[o.body] = i;
        pristine_[o.body].name = names_[i];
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
    o.body = pristine_.push_back(b);
    body_objects_.push_back(i);
    if (o.fixed) pieces_.push_back({o.body, o.room});
  }
  for (const Literal& l : activity.init) {
    if (!is_kinematic(l.predicate) || l.negations != 0) continue;
    if (ObjectIndex{l.a} == agent_) {
      if (l.predicate == Predicate::OnFloor) agent_floor_ = ObjectIndex{l.b};
      continue;
    }
    init_.push_back(l);
  }
  // under(a, f) with onfloor(a, floor of another room): f must reach into that room.
  for (const Literal& u : init_) {
    if (u.predicate != Predicate::Under) continue;
    const Object& furniture = objects_[ObjectIndex{u.b}];
    if (!furniture.fixed) continue;
    for (const Literal& f : init_) {
      if (f.predicate != Predicate::OnFloor || f.a != u.a) continue;
      const RoomIndex room = objects_[ObjectIndex{f.b}].room;
      if (room != furniture.room) bridges_.push_back({furniture.body, room});
    }
  }
}

RoomIndex Scene::room_of(ObjectIndex object) const {
  const Object& o = objects_[object];
  if (o.fixed) return o.room;
  if (!o.body.valid()) return robot_room_;
  if (ignored_[o.body]) return robot_room_;
  return layout_.room_at(bodies_[o.body].pose.p);
}

std::string Scene::explain(Predicate p, int a, int b) const {
  const Measurer m(bodies_);
  std::string room;
  if (p == Predicate::OnFloor) {
    const RoomIndex r = layout_.room_at(m.box(body_of(a)).center());
    room = "; its centre is in room " + (r.valid() ? layout_.rooms[r].name : "none");
  }
  return names_[ObjectIndex{a}] + " / " + names_[ObjectIndex{b}] + ": " +
         m.explain(p, body_of(a), body_of(b), config_.touch_tolerance) + room;
}

SettleReport Scene::settle(const std::vector<BodyIndex>& awake) {
  // The physics works on the plain body vector.
  std::vector<int> ids;
  ids.reserve(awake.size());
  for (BodyIndex b : awake) ids.push_back(b.value());
  SettleReport r = simbody::settle(bodies_.vector(), ids, ignored_.vector(), config_.physics);
  if (!r.awake.empty()) ++stats_.settles;
  stats_.steps += r.steps;
  stats_.sim_time += r.sim_time;
  if (!r.at_rest) ++stats_.unsettled;
  return r;
}

// ---------------------------------------------------------------------------------------
// Reset

std::vector<Region> Scene::beneath_in_room(ObjectIndex object, const Body& furniture,
                                           const std::vector<Region>& regions) const {
  RoomIndex room;
  for (const Literal& l : init_)
    if (l.predicate == Predicate::OnFloor && ObjectIndex{l.a} == object)
      room = objects_[ObjectIndex{l.b}].room;
  if (!room.valid()) return regions;
  return clip_to_room(furniture, regions, layout_.rooms[room]);
}

bool Scene::sample_initial(Rng& rng, const OpenChoices& choices, std::string& failed) {
  bodies_ = pristine_;
  layout_ = lay_out(bodies_, pieces_, floor_bodies_, ground_, room_names_, bridges_, rng);
  held_ = ObjectIndex{};
  carried_ = Group{};
  // Movable bodies take part in contact once placed.
  ignored_.assign(bodies_.size(), false);
  for (BodyIndex b : indices<BodyIndex>(bodies_)) ignored_[b] = bodies_[b].movable;

  IndexedVector<ObjectIndex, bool> fixed(objects_.size(), false);
  for (ObjectIndex o : indices<ObjectIndex>(objects_)) fixed[o] = objects_[o].fixed;
  const InitialPlan plan = plan_initial(init_, fixed, agent_, names_);

  PoseSampler poses = sampler();
  for (ObjectIndex o : plan.order) {
    const BodyIndex body = body_of(o);
    const Group g{{body}, {Frame{}}};
    const Literal* l = plan.primary[o];
    BodyIndex target;
    Placement how = Placement::OnFloor;
    if (l == nullptr) {
      // Unplaced objects lie on a random floor, as in the symbolic world.
      const int room = choice(choices.room, o);
      target =
          floor_bodies_[room >= 0 ? RoomIndex{room} : RoomIndex::at(rng() % floor_bodies_.size())];
    } else {
      const ObjectIndex support{l->b};
      target = body_of(support);
      how = l->predicate == Predicate::Inside  ? Placement::Inside
            : l->predicate == Predicate::Under ? Placement::Beneath
            : objects_[support].floor          ? Placement::OnFloor
                                               : Placement::OnTop;
    }
    const Body& t = bodies_[target];
    std::vector<Region> regions = how == Placement::Inside    ? t.cavities
                                  : how == Placement::Beneath ? t.beneath
                                                              : t.tops;
    if (how == Placement::Beneath) regions = beneath_in_room(o, t, regions);
    ignored_[body] = false;
    const bool floor = how == Placement::OnFloor;
    const SampleRules rules{how == Placement::Inside || how == Placement::Beneath, floor, !floor};
    // Beside its chosen piece of furniture if it can, else anywhere on the floor.
    const ObjectIndex beside{floor ? choice(choices.beside, o) : -1};
    if (beside.valid() && objects_[beside].room == layout_.room_of_body[target] &&
        poses.sample_in(g, {poses.front_strip(body_of(beside), g, t)}, target, SampleRules{}, rng,
                        config_.place_tries))
      continue;
    if (!poses.sample_in(g, regions, target, rules, rng, kInitTries * config_.place_tries)) {
      failed = "no free pose for " + names_[o] +
               (l ? " (" + std::string(predicate_name(l->predicate)) + " " +
                        names_[ObjectIndex{l->b}] + ")"
                  : std::string(" on a floor"));
      return false;
    }
  }
  std::vector<BodyIndex> all;
  for (ObjectIndex o : plan.order) all.push_back(body_of(o));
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
    failed += "(" + std::string(predicate_name(l.predicate)) + " " + names_[ObjectIndex{l.a}] +
              " " + names_[ObjectIndex{l.b}] + ")";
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
    robot_room_ = RoomIndex{0};
    ok = sample_initial(rng, choices, failed);
  }
  if (!ok)
    throw Error("cannot realise the initial state geometrically after " +
                std::to_string(config_.reset_tries) + " samples; last failure: " + failed);
  // The robot starts in the room of its floor, at a random piece of furniture or mid-room.
  const RoomIndex room = agent_floor_.valid() ? objects_[agent_floor_].room : RoomIndex{0};
  std::vector<BodyIndex> places{BodyIndex{}};
  for (const Piece& p : pieces_)
    if (p.room == room) places.push_back(p.body);
  if (choices.robot_at == OpenChoices::kAny) {
    robot_at_ = places[rng() % places.size()];
  } else {
    const ObjectIndex at{choices.robot_at};
    const bool here = at.valid() && objects_[at].room == room;
    robot_at_ = here ? body_of(at) : BodyIndex{};
  }
  move_robot(layout_.spot[robot_at_.valid() ? robot_at_ : floor_bodies_[room]]);
}

// ---------------------------------------------------------------------------------------
// Measuring

void Scene::measure(world::Relations& out) const {
  out.clear(n_objects());
  const Measurer m(bodies_);
  for (ObjectIndex a : indices<ObjectIndex>(objects_)) {
    const Object& oa = objects_[a];
    if (!oa.body.valid()) continue;
    if (ignored_[oa.body]) out.carried |= world::bit(a.value());
    if (in_reach(a)) out.in_reach |= world::bit(a.value());
    if (room_of(a) == robot_room_) out.same_room |= world::bit(a.value());
    for (ObjectIndex b : indices<ObjectIndex>(objects_)) {
      const uint32_t r = relate(m, a, b);
      for (int p = 0; p < world::kNumKinematic; ++p)
        if ((r >> p) & 1u) out.set(static_cast<Predicate>(p), a.value(), b.value());
    }
  }
}

bool Scene::in_reach(ObjectIndex o) const {
  const Object& ob = objects_[o];
  if (ignored_[ob.body]) return true;
  if (ob.floor) return ob.room == robot_room_;
  const V3 eye{robot_.x, robot_.y, config_.robot_height};
  return norm(bodies_[ob.body].center() - eye) < config_.reach;
}

uint32_t Scene::relate(const Measurer& m, ObjectIndex a, ObjectIndex b) const {
  const Object& oa = objects_[a];
  const Object& ob = objects_[b];
  if (b == a || !oa.body.valid() || !ob.body.valid() || ob.body == oa.body) return 0;
  // Things in the hand relate only to each other. Two pieces of furniture never change their
  // relation within an episode, and the world model has none: not measured.
  if (ignored_[oa.body] != ignored_[ob.body] || (oa.fixed && ob.fixed)) return 0;
  const double tol = config_.touch_tolerance;
  if (oa.floor) return m.touching(oa.body, ob.body, tol) ? bit_of(Predicate::Touching) : 0;
  if (!m.box(oa.body).overlaps(m.box(ob.body), 1.0)) return 0;
  const bool touch = m.touching(oa.body, ob.body, tol);
  uint32_t r = touch ? bit_of(Predicate::Touching) : 0;
  if (ob.floor) {
    const RoomIndex room = layout_.room_at(m.box(oa.body).center());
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
  const RoomIndex room = layout_.room_at(robot_);
  if (room.valid()) robot_room_ = room;
  // What the hand holds travels with the robot.
  if (held_.valid()) {
    const M3& turn = bodies_[carried_.bodies.front()].pose.R;
    pose_group(bodies_, carried_, Frame{turn, {robot_.x, robot_.y, kHandHeight}});
  }
}

BodyIndex Scene::place_of(ObjectIndex object) const {
  const Object& o = objects_[object];
  if (o.floor) return BodyIndex{};
  if (o.fixed) return o.body;
  const V3 p = bodies_[o.body].pose.p;
  // The piece of furniture it is on, in or under: the smallest whose box holds its centre.
  BodyIndex best;
  double best_volume = 0;
  for (const Piece& piece : pieces_) {
    const Aabb box = bodies_[piece.body].world_aabb();
    if (p.x < box.lo.x || p.x > box.hi.x || p.y < box.lo.y || p.y > box.hi.y || p.z < box.lo.z)
      continue;
    const V3 s = box.size();
    const double volume = s.x * s.y * std::max(s.z, 0.01);
    if (!best.valid() || volume < best_volume) {
      best = piece.body;
      best_volume = volume;
    }
  }
  return best;
}

V3 Scene::spot_for(ObjectIndex object) const {
  const Object& o = objects_[object];
  const BodyIndex place = place_of(object);
  if (place.valid() || o.floor) return layout_.spot[place.valid() ? place : o.body];
  // On a floor: stand beside it, clear of furniture, preferring the side towards the middle
  // of its room.
  const V3 p = bodies_[o.body].pose.p;
  const RoomIndex room = layout_.room_at(p);
  if (!room.valid()) return {p.x, p.y, 0};
  const Room& r = layout_.rooms[room];
  const double toward = p.y > 0.5 * (r.y0 + r.y1) ? -1 : 1;
  for (V3 d : {V3{0, toward, 0}, V3{1, 0, 0}, V3{-1, 0, 0}, V3{0, -toward, 0}}) {
    const V3 spot = p + 0.6 * d;
    bool clear = r.contains(spot.x, spot.y);
    for (const Piece& piece : pieces_) {
      const Aabb box = bodies_[piece.body].world_aabb();
      if (spot.x > box.lo.x && spot.x < box.hi.x && spot.y > box.lo.y && spot.y < box.hi.y)
        clear = false;
    }
    if (clear) return {spot.x, spot.y, 0};
  }
  return {p.x, p.y, 0};
}

void Scene::navigate(int target_object) {
  const ObjectIndex target{target_object};
  // The robot works at the target's furniture from now on, even if it need not walk there.
  const BodyIndex place = place_of(target);
  if (place.valid()) robot_at_ = place;
  if (in_reach(target)) return;
  robot_at_ = place;
  move_robot(spot_for(target));
}

Group Scene::group_of(ObjectIndex object, const Measurer& m) const {
  Group g;
  std::vector<ObjectIndex> members{object};
  for (size_t k = 0; k < members.size(); ++k) {
    for (ObjectIndex o : indices<ObjectIndex>(objects_)) {
      if (objects_[o].fixed || !objects_[o].body.valid()) continue;
      if (std::find(members.begin(), members.end(), o) != members.end()) continue;
      // Resting on or in it, and lower down nothing of it: nested containers are both
      // "inside" each other by BEHAVIOR's centre rays, but only the upper one is carried.
      const bool rests =
          relate(m, o, members[k]) & (bit_of(Predicate::OnTop) | bit_of(Predicate::Inside));
      if (rests && bodies_[body_of(o)].world_aabb().lo.z >
                       bodies_[body_of(members[k])].world_aabb().lo.z + 0.005)
        members.push_back(o);
    }
  }
  const Frame inv = bodies_[body_of(object)].pose.inverse();
  for (ObjectIndex o : members) {
    g.bodies.push_back(body_of(o));
    g.offsets.push_back(inv * bodies_[body_of(o)].pose);
  }
  return g;
}

world::GraspOutcome Scene::grasp(int held_object, Rng& rng) {
  const ObjectIndex object{held_object};
  const BodyIndex body = body_of(object);
  const Body& b = bodies_[body];
  // Everything below is measured on the poses before the grasp.
  const Measurer m(bodies_);
  // Blocked: no headroom to reach in from above, and something between it and the robot.
  const Aabb box = b.world_aabb();
  auto hits_other = [&](V3 origin, V3 dir, double length) {
    for (BodyIndex o : indices<BodyIndex>(bodies_)) {
      if (o == body || ignored_[o]) continue;
      if (m.ray_hits(o, origin, dir, length)) return true;
    }
    return false;
  };
  const V3 top{b.pose.p.x, b.pose.p.y, box.hi.z + 1e-3};
  V3 towards{robot_.x - b.pose.p.x, robot_.y - b.pose.p.y, 0};
  const double dist = norm(towards);
  const bool from_above = !hits_other(top, {0, 0, 1}, config_.grasp_headroom);
  const bool from_side =
      dist < 1e-9 || !hits_other(b.pose.p, (1.0 / dist) * towards, std::min(dist, 1.0));
  if (!from_above && !from_side) return world::GraspOutcome::Blocked;
  if (uniform(rng) >= config_.grasp_success) return world::GraspOutcome::Slipped;

  const Group g = group_of(object, m);
  // What leaned on the group but does not travel with it is left to settle.
  std::vector<BodyIndex> neighbours;
  for (BodyIndex o : indices<BodyIndex>(bodies_)) {
    if (!bodies_[o].movable || ignored_[o]) continue;
    if (std::find(g.bodies.begin(), g.bodies.end(), o) != g.bodies.end()) continue;
    for (BodyIndex member : g.bodies)
      if (m.touching(o, member, config_.touch_tolerance)) {
        neighbours.push_back(o);
        break;
      }
  }
  for (BodyIndex member : g.bodies) ignored_[member] = true;
  held_ = object;
  carried_ = g;
  move_robot(robot_);
  if (!neighbours.empty()) settle(neighbours);
  return world::GraspOutcome::Held;
}

PlaceOutcome Scene::place(int held_object, int target_object, Placement how, Rng& rng) {
  const ObjectIndex held{held_object}, target{target_object};
  const BodyIndex tb = body_of(target);
  const Body& t = bodies_[tb];
  const std::vector<Region>& regions = how == Placement::Inside    ? t.cavities
                                       : how == Placement::Beneath ? t.beneath
                                                                   : t.tops;
  const Group g = carried_;
  const std::vector<Frame> hand_poses = [&] {
    std::vector<Frame> v;
    for (BodyIndex b : g.bodies) v.push_back(bodies_[b].pose);
    return v;
  }();
  const bool inside = how == Placement::Inside || how == Placement::Beneath;
  bool found = false;
  PoseSampler poses = sampler();
  if (how == Placement::OnFloor) {
    // Down in front of the furniture the robot works at (the world model puts it beside the
    // robot's place), then anywhere near the robot, then anywhere in the room.
    const RoomIndex room_index = objects_[target].room;
    const Room& room = layout_.rooms[room_index];
    const V3 origin = t.pose.p;
    auto area = [&](double x0, double y0, double x1, double y1) {
      return Region{{0.5 * (x0 + x1) - origin.x, 0.5 * (y0 + y1) - origin.y, 0},
                    0.5 * (x1 - x0),
                    0.5 * (y1 - y0),
                    0};
    };
    const int tries = std::max(1, config_.place_tries / 3);
    if (robot_at_.valid() && layout_.room_of_body[robot_at_] == room_index)
      found =
          poses.sample_in(g, {poses.front_strip(robot_at_, g, t)}, tb, SampleRules{}, rng, tries);
    const double x0 = std::max(room.x0, robot_.x - 1.0), x1 = std::min(room.x1, robot_.x + 1.0);
    const double y0 = std::max(room.y0, robot_.y - 1.0), y1 = std::min(room.y1, robot_.y + 1.0);
    const SampleRules floor_rules{false, true, false};
    if (!found && x1 > x0 && y1 > y0)
      found = poses.sample_in(g, {area(x0, y0, x1, y1)}, tb, floor_rules, rng, tries);
    if (!found) found = poses.sample_in(g, regions, tb, floor_rules, rng, tries);
  } else {
    found =
        poses.sample_in(g, regions, tb, SampleRules{inside, false, true}, rng, config_.place_tries);
  }
  if (!found) {
    for (size_t k = 0; k < g.bodies.size(); ++k) bodies_[g.bodies[k]].pose = hand_poses[k];
    return PlaceOutcome::Kept;
  }
  for (BodyIndex b : g.bodies) ignored_[b] = false;
  held_ = ObjectIndex{};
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
  Body& b = bodies_[body_of(object)];
  if (b.joints.empty()) return;
  for (Joint& j : b.joints) j.q = open ? j.open : j.closed;
  // Whatever the moving parts now overlap is pushed out by the contact forces.
  Body moving = b;
  moving.parts.erase(moving.parts.begin());
  const Collider parts = make_collider(moving);
  std::vector<BodyIndex> pushed;
  for (BodyIndex o : indices<BodyIndex>(bodies_))
    if (bodies_[o].movable && !ignored_[o] &&
        simbody::touching(make_collider(bodies_[o]), parts, 0.0))
      pushed.push_back(o);
  if (!pushed.empty()) settle(pushed);
}

}  // namespace lithe::simbody
