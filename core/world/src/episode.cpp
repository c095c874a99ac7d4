#include "lithe/world/episode.h"

#include <initializer_list>
#include <string_view>

#include "lithe/sdk/error.h"

namespace lithe::world {

void Relations::clear(int n) {
  for (auto& rows_p : rows) std::fill(rows_p.begin(), rows_p.begin() + n, Bits{0});
  in_reach = same_room = carried = 0;
}

namespace {

// Iterates the set bits of b.
template <class F>
void for_bits(Bits b, F&& f) {
  while (b) {
    f(__builtin_ctzll(b));
    b &= b - 1;
  }
}

size_t pid(Predicate p) { return static_cast<size_t>(p); }

// Unary states an episode tracks, in state-text order.
constexpr Predicate kUnary[] = {Predicate::Open,    Predicate::ToggledOn, Predicate::Dusty,
                                Predicate::Stained, Predicate::Soaked,    Predicate::Cooked,
                                Predicate::Frozen,  Predicate::Sliced,    Predicate::Burnt};
// Relations in state-text order.
constexpr Predicate kRelations[] = {Predicate::Inside, Predicate::OnTop,   Predicate::NextTo,
                                    Predicate::Under,  Predicate::OnFloor, Predicate::Touching};

// What a refusal says a primitive cannot do ("cannot <this><object>: <why>"), by primitive id.
constexpr const char* kRefused[] = {"grasp ",
                                    "toggle on ",
                                    "toggle off ",
                                    "open ",
                                    "close ",
                                    "place anything inside ",
                                    "place anything on top of "};
static_assert(std::size(kRefused) == kNumPrimitives && LITHE_PRIM_GRASP == 0 &&
              LITHE_PRIM_TOGGLE_ON == 1 && LITHE_PRIM_TOGGLE_OFF == 2 && LITHE_PRIM_OPEN == 3 &&
              LITHE_PRIM_CLOSE == 4 && LITHE_PRIM_PLACE_INSIDE == 5 &&
              LITHE_PRIM_PLACE_ON_TOP == 6);

}  // namespace

Episode::Episode(const World& world, Kinematics& kinematics) : world_(world), kin_(kinematics) {}

void Episode::reset(uint64_t seed) {
  rng_.seed(seed);
  state_ = SharedState{};
  for (const Literal& l : world_.activity().init) {
    if (is_kinematic(l.predicate) || l.predicate == Predicate::InRoom) continue;
    Bits& b = state_.unary[pid(l.predicate)];
    if (l.negations & 1) {
      b &= ~bit(l.a);
    } else {
      b |= bit(l.a);
    }
  }
  kin_.reset(rng_);
  for_bits(state_.unary[pid(Predicate::Open)], [&](int o) { kin_.set_open(o, true); });
  measure();
  std::string failed;
  if (!initial_literals_hold(failed))
    throw Error("activity '" + world_.activity().name + "': initial literal " + failed +
                " does not hold after reset");
}

void Episode::restore(const SharedState& s) {
  state_ = s;
  measure();
}

bool Episode::initial_literals_hold(std::string& failed) const {
  for (const Literal& l : world_.activity().init) {
    if (l.predicate == Predicate::InRoom || l.a == world_.agent()) continue;
    if (!literal(l)) {
      failed = world_.literal_text(l);
      return false;
    }
  }
  return true;
}

void Episode::measure() {
  kin_.measure(rel_);
  // InSameRoomAsRobot holds for furniture and floors only (docs/world.md "The robot").
  rel_.same_room &= world_.fixed;
  const Bits closed = world_.openable & ~state_.unary[pid(Predicate::Open)];
  hidden_ = 0;
  const auto& inside = rel_.rows[pid(Predicate::Inside)];
  for_bits(world_.all, [&](int o) {
    if (inside[static_cast<size_t>(o)] & closed) hidden_ |= bit(o);
  });
}

bool Episode::atom(Predicate p, int a, int b) const {
  if (is_kinematic(p)) return b >= 0 && rel_.holds(p, a, b);
  switch (p) {
    case Predicate::InReachOfRobot:
      return test(rel_.in_reach, a);
    case Predicate::InSameRoomAsRobot:
      return test(rel_.same_room, a);
    case Predicate::InFovOfRobot:
      return test(in_fov(), a);
    case Predicate::InHandOfRobot:
      return state_.holding == a;
    case Predicate::InRoom:
      return world_.object(a).room == b;
    default:
      return test(state_.unary[pid(p)], a);
  }
}

ActionSets Episode::executable() const {
  ActionSets s{};
  const Bits ok = world_.all & ~hidden_;
  const Bits open = state_.unary[pid(Predicate::Open)];
  const Bits on = state_.unary[pid(Predicate::ToggledOn)];
  const int h = state_.holding;
  if (h < 0) {
    s[LITHE_PRIM_GRASP] = world_.graspable & ok;
  } else {
    const Bits targets = ok & ~(bit(h) | rel_.carried);
    const auto hs = static_cast<size_t>(h);
    s[LITHE_PRIM_PLACE_ON_TOP] = world_.on_top_targets[hs] & targets;
    s[LITHE_PRIM_PLACE_INSIDE] =
        ((world_.fits_inside[hs] & (~world_.openable | open)) | world_.fits_under[hs]) & targets;
  }
  s[LITHE_PRIM_OPEN] = world_.openable & ~open & ok;
  s[LITHE_PRIM_CLOSE] = world_.openable & open & ok;
  s[LITHE_PRIM_TOGGLE_ON] = world_.toggleable & ~on & ok;
  s[LITHE_PRIM_TOGGLE_OFF] = world_.toggleable & on & ok;
  return s;
}

// Over the cognitive-complexity limit: one guard clause per failure reason, in the order they
// are checked (the first that fails is the one reported; docs/development.md).
// NOLINTNEXTLINE(readability-function-cognitive-complexity)
Failure Episode::why_not(Primitive p, int o, std::string& out) const {
  const ObjectModel& m = world_.object(o);
  const Category& c = *m.category;
  // Appends the sentence's end and returns its code.
  auto say = [&out](Failure f, std::initializer_list<std::string_view> words) {
    for (std::string_view w : words) out.append(w);
    return f;
  };
  auto enclosure = [&]() -> const std::string& {
    const Bits closed = world_.openable & ~state_.unary[pid(Predicate::Open)];
    const Bits around = rel_.rows[pid(Predicate::Inside)][static_cast<size_t>(o)] & closed;
    return world_.object(__builtin_ctzll(around)).display;
  };
  const bool is_hidden = test(hidden_, o);
  const int h = state_.holding;
  const auto hs = static_cast<size_t>(h);
  switch (p) {
    case Primitive::Grasp:
      if (h == o) return say(Failure::AlreadyInHand, {"it is already in the hand"});
      if (h >= 0)
        return say(Failure::HandFull, {"the hand already holds ", world_.object(h).display});
      if (test(world_.floors, o)) return say(Failure::Floor, {"it is a floor"});
      if (m.fixed) return say(Failure::FixedFurniture, {"it is fixed furniture"});
      if (c.mass > world_.config().grasp_max_mass)
        return say(Failure::TooHeavy, {"it is too heavy to carry"});
      if (!m.graspable) return say(Failure::TooLarge, {"it is too large to carry"});
      if (is_hidden) return say(Failure::Enclosed, {"it is inside closed ", enclosure()});
      return Failure::None;
    case Primitive::PlaceOnTop:
    case Primitive::PlaceInside: {
      const bool inside = p == Primitive::PlaceInside;
      if (h < 0) return say(Failure::HandEmpty, {"the hand is empty"});
      if (h == o) return say(Failure::TargetInHand, {"it is the object in the hand"});
      if (test(rel_.carried, o))
        return say(Failure::TargetCarried,
                   {"it rests on or in ", world_.object(h).display, ", which is in the hand"});
      if (is_hidden) return say(Failure::Enclosed, {"it is inside closed ", enclosure()});
      if (!inside && !test(world_.on_top_targets[hs], o))
        return say(Failure::NotASurface, {"it is not a surface"});
      if (!inside) return Failure::None;
      if (!test(world_.containers | world_.under_spaces, o))
        return say(Failure::NotAContainer, {"it is not a container"});
      if (test(world_.containers, o) && !test(world_.fits_inside[hs], o))
        return say(Failure::TooBigToFit, {world_.object(h).display, " does not fit inside it"});
      if (test(world_.under_spaces, o) && !test(world_.fits_under[hs], o))
        return say(Failure::TooBigToFit, {world_.object(h).display, " does not fit beneath it"});
      if (test(world_.openable & ~state_.unary[pid(Predicate::Open)], o))
        return say(Failure::ContainerClosed, {"it is closed"});
      return Failure::None;
    }
    case Primitive::Open:
    case Primitive::Close:
    case Primitive::ToggleOn:
    case Primitive::ToggleOff: {
      // Two switches with the same rules: doors and lids (open), and power (toggled_on).
      const bool door = p == Primitive::Open || p == Primitive::Close;
      const bool wanted = p == Primitive::Open || p == Primitive::ToggleOn;
      const bool now = test(state_.unary[pid(door ? Predicate::Open : Predicate::ToggledOn)], o);
      if (!test(door ? world_.openable : world_.toggleable, o))
        return door ? say(Failure::NotOpenable, {"it cannot be opened or closed"})
                    : say(Failure::NoSwitch, {"it has no switch"});
      if (is_hidden) return say(Failure::Enclosed, {"it is inside closed ", enclosure()});
      if (now != wanted) return Failure::None;
      if (door)
        return now ? say(Failure::AlreadyOpen, {"it is already open"})
                   : say(Failure::AlreadyClosed, {"it is already closed"});
      return now ? say(Failure::AlreadyOn, {"it is already on"})
                 : say(Failure::AlreadyOff, {"it is already off"});
    }
  }
  return Failure::None;
}

Episode::Outcome Episode::apply(Primitive p, int o, std::string& feedback) {
  const ActionSets can = executable();
  const std::string& name = world_.object(o).display;
  if (!test(can[static_cast<size_t>(p)], o)) {
    feedback.assign("cannot ").append(kRefused[static_cast<size_t>(p)]);
    feedback.append(name).append(": ");
    const Failure why = why_not(p, o, feedback);
    return {false, false, why};
  }
  kin_.navigate(o);
  Outcome out{true, true, Failure::None};
  switch (p) {
    case Primitive::Grasp:
      out.failure = grasp(o, name, feedback);
      break;
    case Primitive::PlaceOnTop:
    case Primitive::PlaceInside:
      out.failure = place(p == Primitive::PlaceInside, o, name, feedback);
      break;
    case Primitive::Open:
    case Primitive::Close: {
      const bool opening = p == Primitive::Open;
      Bits& open = state_.unary[pid(Predicate::Open)];
      kin_.set_open(o, opening);
      open = opening ? (open | bit(o)) : (open & ~bit(o));
      feedback.assign(opening ? "opened " : "closed ").append(name);
      break;
    }
    case Primitive::ToggleOn:
    case Primitive::ToggleOff: {
      const bool turning_on = p == Primitive::ToggleOn;
      Bits& on = state_.unary[pid(Predicate::ToggledOn)];
      on = turning_on ? (on | bit(o)) : (on & ~bit(o));
      feedback.assign("toggled ").append(name).append(turning_on ? " on" : " off");
      // The hand works the tap with what it holds, in the running water (docs/world.md, 1.).
      if (test(world_.water_sources, o))
        state_.unary[pid(Predicate::Soaked)] |= rel_.carried & world_.soakable;
      break;
    }
  }
  if (p != Primitive::PlaceOnTop && p != Primitive::PlaceInside) measure();
  out.succeeded = out.failure == Failure::None;
  run_processes();
  return out;
}

Failure Episode::grasp(int o, const std::string& name, std::string& feedback) {
  switch (kin_.grasp(o, rng_)) {
    case GraspOutcome::Held:
      state_.holding = o;
      feedback.assign("grasped ").append(name);
      return Failure::None;
    case GraspOutcome::Slipped:
      feedback.assign("tried to grasp ").append(name).append(" but it slipped");
      return Failure::Slipped;
    case GraspOutcome::Blocked:
      break;
  }
  feedback.assign("tried to grasp ").append(name).append(" but something was in the way");
  return Failure::Blocked;
}

// Places the held object; measures the result (whether a dropped object reached the floor).
Failure Episode::place(bool inside, int o, const std::string& name, std::string& feedback) {
  const int h = state_.holding;
  const Placement how = inside
                            ? (test(world_.containers, o) ? Placement::Inside : Placement::Beneath)
                            : (test(world_.floors, o) ? Placement::OnFloor : Placement::OnTop);
  const PlaceOutcome r = kin_.place(h, o, how, rng_);
  const std::string& held = world_.object(h).display;
  const char* where = how == Placement::Inside    ? " inside "
                      : how == Placement::Beneath ? " under "
                      : how == Placement::OnFloor ? " on "
                                                  : " on top of ";
  if (r != PlaceOutcome::Kept) state_.holding = -1;
  measure();
  if (r == PlaceOutcome::Placed) {
    feedback.assign("placed ").append(held).append(where).append(name);
    return Failure::None;
  }
  if (r == PlaceOutcome::Kept) {
    feedback.assign("found no room to place ").append(held).append(where).append(name);
    return Failure::NoFreeSpot;
  }
  feedback.assign("tried to place ").append(held).append(where).append(name);
  if (rel_.rows[pid(Predicate::OnFloor)][static_cast<size_t>(h)] & world_.floors) {
    feedback.append(" but it fell to the floor");
    return Failure::Fell;
  }
  feedback.append(" but it slid off");
  return Failure::SlidOff;
}

// Discrete versions of iGibson's object-state updates (docs/world.md "Household processes"),
// applied after every executed action in this order: water, cleaning, heat and cold, slicing.
void Episode::run_processes() {
  auto& u = state_.unary;
  const auto& inside = rel_.rows[pid(Predicate::Inside)];
  const auto& ontop = rel_.rows[pid(Predicate::OnTop)];
  const auto& touching = rel_.rows[pid(Predicate::Touching)];
  const Bits on = u[pid(Predicate::ToggledOn)] | ~world_.toggleable;
  const Bits closed = ~u[pid(Predicate::Open)] | ~world_.openable;

  // Under running water: in or on a water source that is on (or has no switch).
  const Bits water = world_.water_sources & on;
  if (water) {
    for_bits(world_.soakable, [&](int o) {
      const auto i = static_cast<size_t>(o);
      if ((inside[i] | ontop[i]) & water) u[pid(Predicate::Soaked)] |= bit(o);
    });
  }
  // A cleaning tool removes the dust of what it touches; stains need it soaked.
  for_bits(world_.cleaning_tools, [&](int t) {
    const Bits touched = touching[static_cast<size_t>(t)];
    u[pid(Predicate::Dusty)] &= ~touched;
    if (test(u[pid(Predicate::Soaked)], t)) u[pid(Predicate::Stained)] &= ~touched;
  });
  // Heat sources that are on (and closed, for ovens) cook what is in them or on them; a pan on
  // a hob passes the heat on. Cold sources that are on and closed freeze what is inside.
  const Bits sources = world_.heat_sources | world_.cold_sources;
  if (sources) {
    const Bits active_inside = world_.source_inside & on & closed;
    const Bits active_ontop = ~world_.source_inside & on;
    const Bits heat_in = world_.heat_sources & active_inside;
    const Bits heat_on = world_.heat_sources & active_ontop;
    const Bits cold_in = world_.cold_sources & active_inside;
    Bits pans = 0;
    for_bits(world_.movable, [&](int x) {
      if (ontop[static_cast<size_t>(x)] & heat_on) pans |= bit(x);
    });
    for_bits(world_.cookable | world_.freezable, [&](int o) {
      const auto i = static_cast<size_t>(o);
      const bool heated =
          (inside[i] & heat_in) || (ontop[i] & heat_on) || ((inside[i] | ontop[i]) & pans);
      if (heated) {
        if (test(world_.cookable, o)) u[pid(Predicate::Cooked)] |= bit(o);
        u[pid(Predicate::Frozen)] &= ~bit(o);
      } else if ((inside[i] & cold_in) && test(world_.freezable, o)) {
        u[pid(Predicate::Frozen)] |= bit(o);
      }
    });
  }
  // A slicer cuts the sliceable things it touches.
  for_bits(world_.slicers, [&](int s) {
    u[pid(Predicate::Sliced)] |= touching[static_cast<size_t>(s)] & world_.sliceable;
  });
}

void Episode::facts(std::vector<Fact>& out, std::vector<Fact>* text) const {
  // This runs every step: the vectors keep their capacity, so once they have grown nothing is
  // allocated.
  out.clear();
  const Bits fov = in_fov();
  const auto& action = world_.action_index();
  for (int o : world_.action_objects()) {
    const auto i = static_cast<size_t>(o);
    const int32_t a = action[i];
    for (Predicate p : kUnary)
      if (test(state_.unary[pid(p)], o)) out.push_back(Fact{p, a, -1});
    for (Predicate p : kRelations)
      for_bits(rel_.rows[pid(p)][i] & world_.all, [&](int b) {
        out.push_back(Fact{p, a, action[static_cast<size_t>(b)]});
      });
    if (state_.holding == o) out.push_back(Fact{Predicate::InHandOfRobot, a, -1});
    if (test(rel_.in_reach, o)) out.push_back(Fact{Predicate::InReachOfRobot, a, -1});
    if (test(rel_.same_room, o)) out.push_back(Fact{Predicate::InSameRoomAsRobot, a, -1});
    if (test(fov, o)) out.push_back(Fact{Predicate::InFovOfRobot, a, -1});
  }
  if (text) {
    text->clear();
    for (const Fact& x : out)
      if (x.predicate != Predicate::Touching) text->push_back(x);
  }
}

}  // namespace lithe::world
