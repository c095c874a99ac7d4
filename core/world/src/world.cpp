#include "lithe/world/world.h"

#include <algorithm>
#include <map>
#include <set>

#include "lithe/sdk/error.h"

namespace lithe::world {

const ParamTable<Config>& Config::table() {
  static const ParamTable<Config> declared = [] {
    const Config d;
    ParamTable<Config> t;
    t.add(param_float("reward_scale", d.reward_scale,
                      "the paper's c: reward for satisfying every subgoal", 0.0),
          &Config::reward_scale);
    t.add(param_int("max_steps", d.max_steps, "steps after which an episode is truncated", 1),
          &Config::max_steps);
    t.add(param_string("reward_option", "first",
                       "grounded subgoals the reward counts: upstream's option 0 (first) or the "
                       "option with most satisfied literals (best)",
                       {"first", "best"}),
          &Config::reward_option, {RewardOption::First, RewardOption::Best});
    t.add(param_float("grasp_max_mass", d.grasp_max_mass, "heaviest graspable object, kg", 0.0),
          &Config::grasp_max_mass);
    t.add(param_float("grasp_max_size", d.grasp_max_size, "longest side of a graspable object, m",
                      0.0),
          &Config::grasp_max_size);
    t.add(param_string("categories", "",
                       "category table (YAML, as share/lithe/categories.yaml) whose entries are "
                       "added over the built-in table (and the activity's own categories over "
                       "both); empty = none"),
          &Config::categories);
    t.add(param_bool("feedback_in_state", d.feedback_in_state,
                     "append why the last action failed to the state text (\"The last action "
                     "failed: cannot open cabinet_1: it is already open.\"); off in the paper"),
          &Config::feedback_in_state);
    t.add(param_string("goal_semantics", "upstream",
                       "how forpairs / fornpairs decide success: upstream bddl's row/column cover "
                       "(upstream) or a one-to-one pairing (matching), which agrees with the "
                       "reward's ground options (docs/bddl.md)",
                       {"upstream", "matching"}),
          [](Config& c, const ParamValue& v) {
            c.pairs = activity::pairs_semantics_from_name(std::get<std::string>(v));
          });
    return t;
  }();
  return declared;
}

namespace {

std::array<double, 3> sorted_size(const Category& c) {
  auto s = c.size;
  std::sort(s.begin(), s.end());
  return s;
}

// A held object fits into a container when its volume leaves room and its thinnest side
// passes the opening, whose narrow side is the container's middle dimension (soft things
// fold, and food may stand above the rim of a dish).
bool fits_into(const Category& held, const Category& box) {
  return held.volume() <= 0.8 * box.volume() && sorted_size(held)[0] <= 0.9 * sorted_size(box)[1];
}

// The space beneath furniture on legs is about half its height.
bool fits_beneath(const Category& held, const Category& furniture) {
  return held.size[2] <= 0.5 * furniture.size[2];
}

}  // namespace

std::string unhostable_reason(const ActivityData& activity, const CategoryTable& categories) {
  const size_t n = activity.objects.size();
  if (n > static_cast<size_t>(kMaxObjects))
    return "it has " + std::to_string(n) + " objects; the household world supports at most " +
           std::to_string(kMaxObjects);
  return missing_categories_reason(activity, categories);
}

std::string support_problem(const ActivityData& activity, const CategoryTable& categories,
                            const Config& config) {
  if (std::string why = unhostable_reason(activity, categories); !why.empty())
    return "unsupported: " + why;
  const std::string why = World(activity, categories, config).unsolvable_reason();
  return why.empty() ? "" : kUnsolvable + why;
}

namespace {

// Object i (not the agent) into the object sets its category and abilities put it in.
void add_to_sets(World& w, int i) {
  const ObjectModel& m = w.object(i);
  const Category& c = *m.category;
  const Abilities a = m.abilities;
  const Bits b = bit(i);
  (m.fixed ? w.fixed : w.movable) |= b;
  if (m.graspable) w.graspable |= b;
  if (c.floor) w.floors |= b;
  if (c.surface) w.surfaces |= b;
  if (c.container) w.containers |= b;
  if (c.under_space && !c.container) w.under_spaces |= b;
  if (!m.fixed && c.size[2] <= World::kThinHeight) w.thin |= b;
  if (has_ability(a, LITHE_ABILITY_OPENABLE)) w.openable |= b;
  if (has_ability(a, LITHE_ABILITY_TOGGLEABLE)) w.toggleable |= b;
  if (has_ability(a, LITHE_ABILITY_HEAT_SOURCE)) w.heat_sources |= b;
  if (has_ability(a, LITHE_ABILITY_COLD_SOURCE)) w.cold_sources |= b;
  if (has_ability(a, LITHE_ABILITY_WATER_SOURCE)) w.water_sources |= b;
  if (has_ability(a, LITHE_ABILITY_CLEANING_TOOL)) w.cleaning_tools |= b;
  if (has_ability(a, LITHE_ABILITY_SOAKABLE)) w.soakable |= b;
  if (has_ability(a, LITHE_ABILITY_SLICER)) w.slicers |= b;
  if (has_ability(a, LITHE_ABILITY_SLICEABLE)) w.sliceable |= b;
  if (has_ability(a, LITHE_ABILITY_COOKABLE)) w.cookable |= b;
  if (has_ability(a, LITHE_ABILITY_FREEZABLE)) w.freezable |= b;
  if (has_ability(a, LITHE_ABILITY_DUSTYABLE)) w.dustyable |= b;
  if (has_ability(a, LITHE_ABILITY_STAINABLE)) w.stainable |= b;
  // A source without a zone in the table acts on what is inside it if it has a cavity.
  if (c.source == SourceZone::Inside || (c.source == SourceZone::None && c.container))
    w.source_inside |= b;
}

// The placement targets of graspable object h (once every object is in its sets).
void add_targets(World& w, int h) {
  const Category& held = *w.object(h).category;
  Bits tools_act_on = 0;
  if (test(w.cleaning_tools, h)) tools_act_on |= w.dustyable | w.stainable;
  if (test(w.slicers, h)) tools_act_on |= w.sliceable;
  w.on_top_targets[static_cast<size_t>(h)] =
      (w.surfaces | w.floors | tools_act_on) & w.all & ~bit(h);
  for (int t = 0; t < w.n(); ++t) {
    if (t == h || !test(w.all, t)) continue;
    const Category& target = *w.object(t).category;
    if (test(w.containers, t) && fits_into(held, target))
      w.fits_inside[static_cast<size_t>(h)] |= bit(t);
    if (test(w.under_spaces, t) && fits_beneath(held, target))
      w.fits_under[static_cast<size_t>(h)] |= bit(t);
  }
}

}  // namespace

World::World(const ActivityData& activity, const CategoryTable& categories, const Config& config)
    : activity_(activity), config_(config) {
  const int n = static_cast<int>(activity.objects.size());
  if (const std::string why = unhostable_reason(activity, categories); !why.empty())
    throw Unhostable(activity.name, why);
  room_floor_.assign(activity.rooms.size(), -1);
  for (int i = 0; i < n; ++i) {
    const ObjectInfo& info = activity.objects[static_cast<size_t>(i)];
    ObjectModel m;
    m.name = info.name;
    m.display = info.display_name;
    if (m.display.empty())
      throw InvalidArgument("activity '" + activity.name + "': object '" + info.name +
                            "' has no display name (complete the activity first)");
    m.category = &categories.at(info.category);
    m.abilities = info.abilities;
    m.room = info.room;
    m.fixed = info.fixed();
    const Category& c = *m.category;
    const bool is_agent = c.agent || static_cast<int32_t>(i) == activity.agent();
    m.graspable = !m.fixed && !c.floor && !is_agent && c.mass <= config.grasp_max_mass &&
                  c.longest_side() <= config.grasp_max_size;
    action_index_[static_cast<size_t>(i)] = -1;
    if (is_agent) {
      agent_ = i;
    } else {
      action_index_[static_cast<size_t>(i)] = static_cast<int32_t>(action_objects_.size());
      m.action = static_cast<int>(action_objects_.size());
      action_objects_.push_back(i);
      all |= bit(i);
    }
    if (c.floor && m.room >= 0 && room_floor_[static_cast<size_t>(m.room)] < 0)
      room_floor_[static_cast<size_t>(m.room)] = i;
    objects_.push_back(std::move(m));
  }

  for (int i = 0; i < n; ++i)
    if (i != agent_) add_to_sets(*this, i);
  for (int h = 0; h < n; ++h)
    if (test(graspable, h)) add_targets(*this, h);
}

std::string World::literal_text(const Literal& l) const {
  std::string s = "(" + std::string(predicate_name(l.predicate)) + " " + object(l.a).display;
  if (l.b >= 0)
    s += " " + (l.predicate == Predicate::InRoom ? activity_.rooms[static_cast<size_t>(l.b)]
                                                 : object(l.b).display);
  s += ")";
  for (int i = 0; i < l.negations; ++i) s = "(not " + s + ")";
  return s;
}

namespace {

// What the activity offers for the cleaning processes, the same for every literal.
struct CleaningMeans {
  bool any_water = false;
  bool soaked_tool_possible = false;  // a graspable soakable cleaning tool and running water
  bool soaked_tool_at_init = false;
};

bool is_placement(Predicate p) {
  return p == Predicate::OnTop || p == Predicate::Inside || p == Predicate::OnFloor ||
         p == Predicate::Under || p == Predicate::NextTo || p == Predicate::Touching;
}

// Why no placement reaches a kinematic literal; "" when one can.
std::string placement_reason(const World& w, const Literal& l) {
  const bool positive = (l.negations & 1) == 0;
  const int x = l.a, y = l.b;
  const bool gx = test(w.graspable, x), gy = y >= 0 && test(w.graspable, y);
  std::string why;
  switch (l.predicate) {
    case Predicate::OnTop:
    case Predicate::Inside: {
      const bool on = l.predicate == Predicate::OnTop;
      const Bits targets = (on ? w.on_top_targets : w.fits_inside)[static_cast<size_t>(x)];
      if (!gx) {
        why = "the object cannot be grasped";
      } else if (positive && !test(targets, y)) {
        why = on ? "nothing can be put on top of it" : "it does not fit inside";
      }
      break;
    }
    case Predicate::OnFloor:
      if (!gx) why = "the object cannot be grasped";
      if (positive && !test(w.floors, y)) why = "the second object is not a floor";
      break;
    case Predicate::Under:
      if (positive && !((gx && test(w.fits_under[static_cast<size_t>(x)], y)) ||
                        (gy && test(w.on_top_targets[static_cast<size_t>(y)], x))))
        why = "nothing puts one beneath the other";
      if (!positive && !gx && !gy) why = "neither object can be grasped";
      break;
    default:  // NextTo, Touching
      if (!gx && !gy) why = "neither object can be grasped";
      if (positive && w.floors == 0 && l.predicate == Predicate::NextTo)
        why = "there is no floor to put things down beside others";
      break;
  }
  return why;
}

// Why no primitive or process reaches a unary literal; "" when one can.
std::string state_reason(const World& w, const Literal& l, bool true_at_init,
                         const CleaningMeans& means) {
  const bool positive = (l.negations & 1) == 0;
  const int x = l.a;
  const bool gx = test(w.graspable, x);
  std::string why;
  switch (l.predicate) {
    case Predicate::Open:
      if (!test(w.openable, x)) why = "it is not openable";
      break;
    case Predicate::ToggledOn:
      if (!test(w.toggleable, x)) why = "it has no switch";
      break;
    case Predicate::Dusty:
      if (positive) why = "nothing makes objects dusty";
      if (!positive && (w.cleaning_tools & w.graspable) == 0) why = "no graspable cleaning tool";
      break;
    case Predicate::Stained:
      if (positive) why = "nothing stains objects";
      if (!positive && !means.soaked_tool_at_init && !means.soaked_tool_possible)
        why = "no cleaning tool that can be soaked under running water";
      break;
    case Predicate::Soaked:
      if (positive && !(test(w.soakable, x) && means.any_water && gx))
        why = "it cannot be brought under running water";
      if (!positive && true_at_init) why = "nothing dries";
      break;
    case Predicate::Cooked:
      if (positive && !(test(w.cookable, x) && w.heat_sources != 0 && gx))
        why = "no heat source can cook it";
      if (!positive && true_at_init) why = "cooking cannot be undone";
      break;
    case Predicate::Frozen:
      if (positive && !(test(w.freezable, x) && w.cold_sources != 0 && gx))
        why = "no cold source can freeze it";
      if (!positive && true_at_init && !(w.heat_sources != 0 && gx))
        why = "no heat source can thaw it";
      break;
    case Predicate::Sliced:
      if (positive && !(test(w.sliceable, x) && (w.slicers & w.graspable) != 0))
        why = "no slicer to cut it";
      if (!positive && true_at_init) why = "slicing cannot be undone";
      break;
    default:
      if (positive != true_at_init) why = "the world model has no process for it";
      break;
  }
  return why;
}

}  // namespace

std::vector<std::string> World::unreachable_literals(const std::vector<Literal>& option) const {
  std::vector<std::string> out;
  std::set<Literal> init(activity_.init.begin(), activity_.init.end());
  CleaningMeans means;
  means.any_water = water_sources != 0;
  means.soaked_tool_possible = means.any_water && (cleaning_tools & graspable & soakable) != 0;
  for (const auto& l : activity_.init)
    if (l.predicate == Predicate::Soaked && l.negations == 0 && test(cleaning_tools, l.a))
      means.soaked_tool_at_init = true;
  for (const Literal& l : option) {
    const bool true_at_init = init.count(l.atom()) > 0;
    const std::string why = is_placement(l.predicate) ? placement_reason(*this, l)
                                                      : state_reason(*this, l, true_at_init, means);
    if (!why.empty()) out.push_back(literal_text(l) + ": " + why);
  }
  for (auto& line : crowded_rows(option)) out.push_back(std::move(line));
  for (auto& line : rowless_neighbours(option)) out.push_back(std::move(line));
  return out;
}

// Inside a container there are no rows (docs/world.md): two objects the option puts inside
// containers are next to each other only if one can lie inside the other, or both can stand on
// a surface object that fits in their containers (a tray in the cabinet).
std::vector<std::string> World::rowless_neighbours(const std::vector<Literal>& option) const {
  std::map<int, int> container_of;  // object -> the container the option puts it in
  for (const Literal& l : option)
    if ((l.negations & 1) == 0 && l.predicate == Predicate::Inside) container_of.emplace(l.a, l.b);
  auto inside = [&](int h, int c) { return test(fits_inside[static_cast<size_t>(h)], c); };
  std::vector<std::string> out;
  for (const Literal& l : option) {
    if ((l.negations & 1) != 0 || l.predicate != Predicate::NextTo) continue;
    const auto ca = container_of.find(l.a), cb = container_of.find(l.b);
    if (ca == container_of.end() || cb == container_of.end()) continue;
    if (inside(l.a, l.b) || inside(l.b, l.a)) continue;
    bool shared_surface = false;
    for (int s = 0; s < n() && !shared_surface; ++s)
      shared_surface = s != l.a && s != l.b && test(on_top_targets[static_cast<size_t>(l.a)], s) &&
                       test(on_top_targets[static_cast<size_t>(l.b)], s) && inside(s, ca->second) &&
                       inside(s, cb->second);
    if (!shared_surface)
      out.push_back(literal_text(l) +
                    ": both must lie inside containers, where nothing stands in "
                    "a row, and no surface that fits there holds both");
  }
  return out;
}

// An object the option puts on top of a support or beneath furniture stands in that row, where
// nextto gives it at most two neighbours (docs/world.md, Kinematic relations); only what lies
// inside it adds more. More required partners than that is unreachable however it is placed.
std::vector<std::string> World::crowded_rows(const std::vector<Literal>& option) const {
  std::vector<std::string> out;
  std::map<int, const Literal*> in_row;  // object -> the literal that puts it in a row
  std::map<int, std::set<int>> partners;
  for (const Literal& l : option) {
    if ((l.negations & 1) != 0) continue;
    if (l.predicate == Predicate::OnTop || l.predicate == Predicate::Under) in_row.emplace(l.a, &l);
    if (l.predicate == Predicate::NextTo) {
      partners[l.a].insert(l.b);
      partners[l.b].insert(l.a);
    }
  }
  for (const auto& [x, rests] : in_row) {
    std::vector<int> beside;  // partners that cannot lie inside x
    for (int y : partners[x])
      if (!test(fits_inside[static_cast<size_t>(y)], x)) beside.push_back(y);
    if (beside.size() <= 2) continue;
    std::string names;
    for (int y : beside) names += (names.empty() ? "" : ", ") + object(y).display;
    out.push_back(literal_text(*rests) + ": " + object(x).display + " then stands in a row, " +
                  "which gives it two neighbours, but must be next to " +
                  std::to_string(beside.size()) + " (" + names + ")");
  }
  return out;
}

std::string World::unsolvable_reason() const {
  std::vector<std::string> first;
  for (size_t k = 0; k < activity_.options.size(); ++k) {
    auto why = unreachable_literals(activity_.options[k]);
    if (why.empty()) return "";
    if (k == 0) first = why;
  }
  std::string s;
  for (const auto& w : first) s += (s.empty() ? "" : "; ") + w;
  return s;
}

ConfiguredWorld::ConfiguredWorld(const ActivityData& activity, const Config& config)
    : table_(CategoryTable::for_activity(activity, config.categories)),
      world_(activity, table_, config) {}

}  // namespace lithe::world
