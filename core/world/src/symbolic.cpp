#include "lithe/world/symbolic.h"

#include <algorithm>
#include <numeric>

#include "lithe/sdk/error.h"

namespace lithe::world {

const ParamTable<SymbolicConfig>& SymbolicConfig::table() {
  static const ParamTable<SymbolicConfig> declared = [] {
    const SymbolicConfig d;
    ParamTable<SymbolicConfig> t;
    t.add(param_float("grasp_success", d.grasp_success,
                      "probability that an executable GRASP ends with the object in the hand", 0.0,
                      1.0),
          &SymbolicConfig::grasp_success);
    t.add(param_float("place_success", d.place_success,
                      "probability that an executable placement lands where aimed; otherwise "
                      "the object falls to the floor beside the robot",
                      0.0, 1.0),
          &SymbolicConfig::place_success);
    return t;
  }();
  return declared;
}

namespace {

int pick(Rng& rng, size_t n) { return static_cast<int>(rng() % n); }

bool rests_on_floor(Rest r) { return r == Rest::OnFloor || r == Rest::Beneath; }
bool in_row(Rest r) { return r == Rest::OnTop || rests_on_floor(r); }

}  // namespace

SymbolicKinematics::SymbolicKinematics(const World& world, const SymbolicConfig& config)
    : world_(world), config_(config) {}

KinematicsFactory symbolic_kinematics(const SymbolicConfig& config) {
  return [config](const World& w) -> std::unique_ptr<Kinematics> {
    return std::make_unique<SymbolicKinematics>(w, config);
  };
}

int SymbolicKinematics::room_of(int o) const {
  for (int x = o, guard = 0; x >= 0 && guard <= kMaxObjects; ++guard) {
    const Resting& r = s_.rest[static_cast<size_t>(x)];
    switch (r.rel) {
      case Rest::Fixed:
        return world_.object(x).room;
      case Rest::Held:
        return s_.robot_room;
      case Rest::OnFloor:
      case Rest::Beneath:
        return r.room;
      case Rest::OnTop:
      case Rest::Inside:
        x = r.parent;
        break;
      case Rest::None:
        return -1;
    }
  }
  return -1;
}

int SymbolicKinematics::place_of(int o) const {
  for (int x = o, guard = 0; x >= 0 && guard <= 2 * kMaxObjects; ++guard) {
    const Resting& r = s_.rest[static_cast<size_t>(x)];
    switch (r.rel) {
      case Rest::Fixed:
        return x;
      case Rest::Held:
        return kHand;
      case Rest::OnTop:
      case Rest::Inside:
        x = r.parent;
        break;
      case Rest::OnFloor:
      case Rest::Beneath:
        if (r.anchor < 0) return x;
        x = r.anchor;
        break;
      case Rest::None:
        return -1;
    }
  }
  return -1;
}

bool SymbolicKinematics::in_reach(int o) const {
  if (test(world_.floors, o)) return world_.object(o).room == s_.robot_room;
  const int p = place_of(o);
  return p == kHand || (p >= 0 && p == s_.robot_at);
}

int16_t SymbolicKinematics::next_slot(Rest rel, int parent, int anchor) const {
  int16_t next = 0;
  for (int o = 0; o < world_.n(); ++o) {
    const Resting& r = s_.rest[static_cast<size_t>(o)];
    if (r.rel == rel && r.parent == parent && r.anchor == anchor)
      next = std::max<int16_t>(next, static_cast<int16_t>(r.slot + 1));
  }
  return next;
}

void SymbolicKinematics::put(int o, Resting r) {
  r.slot = in_row(r.rel) ? next_slot(r.rel, r.parent, r.anchor) : 0;
  s_.rest[static_cast<size_t>(o)] = r;
}

void SymbolicKinematics::reset(Rng& rng) {
  const int n = world_.n();
  const ActivityData& act = world_.activity();
  s_ = SymbolicState{};
  for (int o = 0; o < n; ++o)
    if (world_.object(o).fixed) s_.rest[static_cast<size_t>(o)].rel = Rest::Fixed;

  // The order in which literals are realised decides the rows on each support.
  std::vector<size_t> order(act.init.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::shuffle(order.begin(), order.end(), rng);
  int agent_floor = -1;
  std::vector<bool> anchored(static_cast<size_t>(n), false);
  for (size_t k : order) {
    const Literal& l = act.init[k];
    if (!is_kinematic(l.predicate) || l.negations != 0) continue;
    if (l.a == world_.agent()) {
      if (l.predicate == Predicate::OnFloor) agent_floor = l.b;
      continue;
    }
    realise(l, anchored);
  }
  place_the_rest(rng, anchored);
  place_robot(rng, agent_floor);
}

Error SymbolicKinematics::unrealisable(const Literal& l, const std::string& why) const {
  return Error("activity '" + world_.activity().name + "': cannot realise initial literal " +
               world_.literal_text(l) + ": " + why);
}

void SymbolicKinematics::realise(const Literal& l, std::vector<bool>& anchored) {
  if (world_.object(l.a).fixed) throw unrealisable(l, "fixed furniture does not move");
  Resting& r = s_.rest[static_cast<size_t>(l.a)];
  const Resting before = r;
  switch (l.predicate) {
    case Predicate::OnTop:
    case Predicate::Inside:
      // An onfloor literal realised first is implied by resting on a thin thing on the floor
      // (checked with every other literal after reset).
      if (r.rel == Rest::OnFloor && !anchored[static_cast<size_t>(l.a)] &&
          l.predicate == Predicate::OnTop && test(world_.thin, l.b)) {
        r.rel = Rest::None;
      }
      if (r.rel != Rest::None) throw unrealisable(l, "the object already rests elsewhere");
      put(l.a, Resting{l.predicate == Predicate::OnTop ? Rest::OnTop : Rest::Inside,
                       static_cast<int8_t>(l.b), -1, -1, 0});
      break;
    case Predicate::OnFloor:
      if (r.rel == Rest::Beneath) {
        // Which floor it lies on is the onfloor literal's to say (BEHAVIOR has shoes under a
        // living-room table on the dining-room floor).
        r.parent = static_cast<int8_t>(l.b);
        r.room = static_cast<int8_t>(world_.object(l.b).room);
      } else if (r.rel == Rest::OnTop && test(world_.thin, r.parent)) {
        break;  // implied by the thin support, if that lies on this floor
      } else if (r.rel != Rest::None) {
        throw unrealisable(l, "the object already rests elsewhere");
      } else {
        put(l.a, Resting{Rest::OnFloor, static_cast<int8_t>(l.b), -1,
                         static_cast<int8_t>(world_.object(l.b).room), 0});
      }
      break;
    case Predicate::Under:
    case Predicate::NextTo: {
      const bool beneath = l.predicate == Predicate::Under;
      int room = room_of(l.b) >= 0 ? room_of(l.b) : 0;
      int floor = world_.floor_of(room);
      if (before.rel == Rest::OnFloor && before.anchor < 0) {
        floor = before.parent;
        room = before.room;
      } else if (before.rel != Rest::None) {
        throw unrealisable(l, "the object already rests elsewhere");
      }
      put(l.a, Resting{beneath ? Rest::Beneath : Rest::OnFloor, static_cast<int8_t>(floor),
                       static_cast<int8_t>(l.b), static_cast<int8_t>(room), 0});
      anchored[static_cast<size_t>(l.a)] = true;
      break;
    }
    case Predicate::Touching:
      throw unrealisable(l, "an initial touching literal has no place in the household world");
    default:
      break;
  }
}

// What the definition leaves open: objects lying on a floor lie beside a random piece of
// furniture of their room half of the time; unplaced objects lie on a random floor.
void SymbolicKinematics::place_the_rest(Rng& rng, const std::vector<bool>& anchored) {
  const int n = world_.n();
  std::vector<int> furniture;
  for (int o = 0; o < n; ++o) {
    if (o == world_.agent()) continue;
    Resting& r = s_.rest[static_cast<size_t>(o)];
    if (r.rel == Rest::None) {
      const int room = world_.n_rooms() > 0 ? pick(rng, static_cast<size_t>(world_.n_rooms())) : 0;
      put(o,
          Resting{Rest::OnFloor, static_cast<int8_t>(world_.n_rooms() ? world_.floor_of(room) : -1),
                  -1, static_cast<int8_t>(room), 0});
    }
    if (r.rel == Rest::OnFloor && !anchored[static_cast<size_t>(o)] && (rng() & 1u)) {
      furniture.clear();
      for (int f = 0; f < n; ++f)
        if (world_.object(f).fixed && !test(world_.floors, f) && world_.object(f).room == r.room)
          furniture.push_back(f);
      if (!furniture.empty()) {
        r.anchor = static_cast<int8_t>(furniture[static_cast<size_t>(pick(rng, furniture.size()))]);
        r.slot = next_slot(Rest::OnFloor, r.parent, r.anchor);
      }
    }
  }
}

// The robot starts in the room of its floor, at a random piece of furniture or mid-room.
void SymbolicKinematics::place_robot(Rng& rng, int agent_floor) {
  const int n = world_.n();
  s_.robot_room = static_cast<int8_t>(agent_floor >= 0 && world_.object(agent_floor).room >= 0
                                          ? world_.object(agent_floor).room
                                          : 0);
  std::vector<int> furniture{-1};
  for (int f = 0; f < n; ++f)
    if (world_.object(f).fixed && !test(world_.floors, f) && world_.object(f).room == s_.robot_room)
      furniture.push_back(f);
  s_.robot_at = static_cast<int8_t>(furniture[static_cast<size_t>(pick(rng, furniture.size()))]);
}

void SymbolicKinematics::measure(Relations& out) const {
  const int n = world_.n();
  out.clear(n);
  auto both = [&](Predicate p, int a, int b) {
    out.set(p, a, b);
    out.set(p, b, a);
  };
  for (int o = 0; o < n; ++o) {
    const Resting& r = s_.rest[static_cast<size_t>(o)];
    switch (r.rel) {
      case Rest::OnTop: {
        out.set(Predicate::OnTop, o, r.parent);
        out.set(Predicate::Under, r.parent, o);
        both(Predicate::Touching, o, r.parent);
        const Resting& below = s_.rest[static_cast<size_t>(r.parent)];
        if (test(world_.thin, r.parent) && below.rel == Rest::OnFloor && below.parent >= 0) {
          out.set(Predicate::OnFloor, o, below.parent);
          both(Predicate::Touching, o, below.parent);
        }
        break;
      }
      case Rest::Inside:
        both(Predicate::Touching, o, r.parent);
        both(Predicate::NextTo, o, r.parent);
        break;
      case Rest::OnFloor:
      case Rest::Beneath:
        if (r.parent >= 0) {
          out.set(Predicate::OnFloor, o, r.parent);
          both(Predicate::Touching, o, r.parent);
        }
        if (r.rel == Rest::Beneath) {
          out.set(Predicate::Under, o, r.anchor);
        } else if (r.anchor >= 0) {
          both(Predicate::NextTo, o, r.anchor);
        }
        break;
      default:
        break;
    }
    // Inside through the chain of supports; carried with the hand at its end.
    for (int x = o, guard = 0; guard <= kMaxObjects; ++guard) {
      const Resting& rx = s_.rest[static_cast<size_t>(x)];
      if (rx.rel == Rest::Held) {
        out.carried |= bit(o);
        break;
      }
      if (rx.rel != Rest::OnTop && rx.rel != Rest::Inside) break;
      if (rx.rel == Rest::Inside) out.set(Predicate::Inside, o, rx.parent);
      x = rx.parent;
    }
  }
  // Neighbours in a row.
  for (int a = 0; a < n; ++a) {
    const Resting& ra = s_.rest[static_cast<size_t>(a)];
    if (!in_row(ra.rel)) continue;
    for (int b = a + 1; b < n; ++b) {
      const Resting& rb = s_.rest[static_cast<size_t>(b)];
      if (rb.rel == ra.rel && rb.parent == ra.parent && rb.anchor == ra.anchor &&
          (rb.slot == ra.slot + 1 || ra.slot == rb.slot + 1))
        both(Predicate::NextTo, a, b);
    }
  }
  for (int o = 0; o < n; ++o) {
    if (o == world_.agent()) continue;
    if (in_reach(o)) out.in_reach |= bit(o);
    if (room_of(o) == s_.robot_room) out.same_room |= bit(o);
  }
}

void SymbolicKinematics::navigate(int target) {
  if (in_reach(target)) return;
  s_.robot_at = static_cast<int8_t>(test(world_.floors, target) ? -1 : place_of(target));
  s_.robot_room = static_cast<int8_t>(room_of(s_.robot_at >= 0 ? s_.robot_at : target));
}

GraspOutcome SymbolicKinematics::grasp(int object, Rng& rng) {
  if (uniform(rng) >= config_.grasp_success) return GraspOutcome::Slipped;
  const Resting old = s_.rest[static_cast<size_t>(object)];
  // What lay beside or beneath the object now lies where the object lay.
  const int8_t inherited = rests_on_floor(old.rel) ? old.anchor : int8_t{-1};
  for (int o = 0; o < world_.n(); ++o) {
    Resting& r = s_.rest[static_cast<size_t>(o)];
    if (!rests_on_floor(r.rel) || r.anchor != object) continue;
    r.rel = Rest::OnFloor;
    r.anchor = inherited;
    r.slot = next_slot(Rest::OnFloor, r.parent, r.anchor);
  }
  if (s_.robot_at == object)
    s_.robot_at = inherited >= 0 ? static_cast<int8_t>(place_of(inherited)) : -1;
  s_.rest[static_cast<size_t>(object)] = Resting{Rest::Held, -1, -1, -1, 0};
  return GraspOutcome::Held;
}

PlaceOutcome SymbolicKinematics::place(int held, int target, Placement how, Rng& rng) {
  const int8_t t = static_cast<int8_t>(target);
  const int8_t at = s_.robot_at;
  if (uniform(rng) >= config_.place_success) {
    put(held, Resting{Rest::OnFloor, static_cast<int8_t>(world_.floor_of(s_.robot_room)), at,
                      s_.robot_room, 0});
    return PlaceOutcome::Dropped;
  }
  switch (how) {
    case Placement::OnTop:
      put(held, Resting{Rest::OnTop, t, -1, -1, 0});
      break;
    case Placement::Inside:
      put(held, Resting{Rest::Inside, t, -1, -1, 0});
      break;
    case Placement::OnFloor: {
      const int8_t room = static_cast<int8_t>(world_.object(target).room);
      put(held, Resting{Rest::OnFloor, t, room == s_.robot_room ? at : int8_t{-1}, room, 0});
      break;
    }
    case Placement::Beneath: {
      const int room = room_of(target);
      put(held, Resting{Rest::Beneath, static_cast<int8_t>(world_.floor_of(room)), t,
                        static_cast<int8_t>(room), 0});
      break;
    }
  }
  return PlaceOutcome::Placed;
}

}  // namespace lithe::world
