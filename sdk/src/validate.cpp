// Activity validation: the structural checks every activity passes before a simulator sees it.
#include "lithe/sdk/validate.h"

#include <algorithm>
#include <functional>
#include <set>
#include <sstream>
#include <utility>

#include "lithe/sdk/error.h"

namespace lithe {

bool CheckReport::expect(bool ok, const std::string& what) {
  ++checks_;
  if (!ok) failures_.push_back(what);
  return ok;
}

void CheckReport::merge(const CheckReport& other) {
  checks_ += other.checks_;
  for (const auto& f : other.failures_) failures_.push_back(other.subject_ + ": " + f);
}

std::string CheckReport::text() const {
  std::ostringstream os;
  os << subject_ << ": " << checks_ << " checks, " << failures_.size() << " failures";
  for (const auto& f : failures_) os << "\n  - " << f;
  return os.str();
}

namespace {

constexpr size_t kMaxGoalDepth = 512;

// What the checks below cannot survive: ids outside the enums (they index name tables) and
// goals nested deep enough to overflow their recursion. Iterative, and run first.
bool check_shape(CheckReport& r, const ActivityData& a) {
  auto known = [](Predicate p) {
    return static_cast<int32_t>(p) >= 0 && static_cast<int32_t>(p) < kNumPredicates;
  };
  bool ok = true;
  for (const auto& l : a.init)
    ok &= r.expect(known(l.predicate), "an init literal with an unknown predicate");
  for (const auto& option : a.options)
    for (const auto& l : option)
      ok &= r.expect(known(l.predicate), "a ground option literal with an unknown predicate");
  std::vector<std::pair<const Formula*, size_t>> todo{{&a.goal, 1}};
  while (!todo.empty()) {
    auto [f, depth] = todo.back();
    todo.pop_back();
    if (!r.expect(depth <= kMaxGoalDepth,
                  "the goal is nested deeper than " + std::to_string(kMaxGoalDepth) + " levels"))
      return false;
    const auto op = static_cast<int32_t>(f->op);
    ok &=
        r.expect(op >= static_cast<int32_t>(Op::Atom) && op <= static_cast<int32_t>(Op::ForNPairs),
                 "a goal node with an unknown operator");
    if (f->op == Op::Atom)
      ok &= r.expect(known(f->predicate) && f->predicate != Predicate::InRoom,
                     "a goal atom whose predicate is not a goal predicate");
    for (const auto& c : f->children) todo.emplace_back(&c, depth + 1);
  }
  return ok;
}

}  // namespace

CheckReport check_activity_data(const ActivityData& a, const ActivityRules& options) {
  const bool expect_completed = options.expect_completed;
  CheckReport r("activity '" + a.name + "'");
  if (!check_shape(r, a)) return r;
  r.expect(!a.name.empty(), "no name");
  r.expect(!a.objects.empty(), "no objects");
  const auto n = static_cast<int32_t>(a.objects.size());
  std::set<std::string> names, shown;
  for (const auto& o : a.objects) {
    r.expect(names.insert(o.name).second, "object name '" + o.name + "' is not unique");
    r.expect(!o.category.empty(), "object '" + o.name + "' has no category");
    r.expect(o.room >= -1 && o.room < static_cast<int32_t>(a.rooms.size()),
             "object '" + o.name + "' has a room index out of range");
    if (expect_completed) {
      r.expect(!o.display_name.empty(), "object '" + o.name + "' has no display name");
      r.expect(shown.insert(o.display_name).second,
               "display name '" + o.display_name + "' is not unique");
    }
  }
  auto check_literal = [&](const Literal& l, const std::string& where) {
    const bool inroom = l.predicate == Predicate::InRoom;
    const int arity = predicate_arity(l.predicate);
    bool ok = l.a >= 0 && l.a < n && l.negations >= 0;
    if (inroom) {
      ok = ok && l.b >= 0 && l.b < static_cast<int32_t>(a.rooms.size());
    } else if (arity == 2) {
      ok = ok && l.b >= 0 && l.b < n;
    } else {
      ok = ok && l.b == -1;
    }
    r.expect(ok, where + ": literal " + std::string(predicate_name(l.predicate)) +
                     " has arguments out of range or of the wrong arity");
  };
  for (size_t i = 0; i < a.init.size(); ++i) check_literal(a.init[i], "init " + std::to_string(i));

  const std::vector<std::string> cats = a.categories();
  std::function<void(const Formula&, std::set<int32_t>&)> walk = [&](const Formula& f,
                                                                     std::set<int32_t>& bound) {
    switch (f.op) {
      case Op::Atom:
        r.expect(f.children.empty(), "atom with children");
        r.expect(f.arity == predicate_arity(f.predicate),
                 "atom " + std::string(predicate_name(f.predicate)) + " has arity " +
                     std::to_string(f.arity));
        for (int i = 0; i < f.arity && i < 2; ++i) {
          int32_t t = f.args[static_cast<size_t>(i)];
          if (is_variable_term(t)) {
            r.expect(bound.count(term_variable(t)) > 0, "atom uses an unbound variable");
          } else {
            r.expect(t >= 0 && t < n, "atom names an object out of range");
          }
        }
        return;
      case Op::Not:
        r.expect(f.children.size() == 1, "not needs one child");
        break;
      case Op::Imply:
        r.expect(f.children.size() == 2, "imply needs two children");
        break;
      case Op::And:
      case Op::Or:
        break;
      case Op::ForAll:
      case Op::Exists:
      case Op::ForN:
      case Op::ForPairs:
      case Op::ForNPairs: {
        r.expect(f.children.size() == 1, std::string(op_name(f.op)) + " needs one body");
        const int nv = (f.op == Op::ForPairs || f.op == Op::ForNPairs) ? 2 : 1;
        std::set<int32_t> inner = bound;
        for (int i = 0; i < nv; ++i) {
          const auto& cat = f.categories[static_cast<size_t>(i)];
          r.expect(std::find(cats.begin(), cats.end(), cat) != cats.end(),
                   std::string(op_name(f.op)) + " over category '" + cat + "' that no object has");
          const int32_t v = f.vars[static_cast<size_t>(i)];
          r.expect(v >= 0 && v < static_cast<int32_t>(a.variables.size()),
                   "quantifier variable id out of range");
          inner.insert(v);
        }
        for (const auto& c : f.children) walk(c, inner);
        return;
      }
    }
    for (const auto& c : f.children) walk(c, bound);
  };
  std::set<int32_t> none;
  walk(a.goal, none);

  std::set<std::string> introduced;
  for (const auto& c : a.introduced_categories) {
    r.expect(introduced.insert(c.name).second,
             "introduced category '" + c.name + "' is listed twice");
    const std::string problem = c.problem();
    r.expect(problem.empty(), "introduced category '" + c.name + "': " + problem);
  }
  if (!options.known_categories.empty()) {
    const std::set<std::string> known(options.known_categories.begin(),
                                      options.known_categories.end());
    for (const auto& cat : cats)
      r.expect(known.count(cat) > 0 || introduced.count(cat) > 0,
               "category '" + cat +
                   "' is neither in lithe's category table nor introduced by the activity "
                   "(it needs size: [x, y, z] (m), mass (kg) and its roles; docs/world.md)");
  }

  if (expect_completed) {
    r.expect(!a.options.empty(), "no ground goal options");
    r.expect(!a.goal_text.empty(), "no goal text");
    r.expect(!a.init_text.empty(), "no initial-state text");
    r.expect(!a.description_text.empty(), "no description text");
  }
  for (size_t i = 0; i < a.options.size(); ++i) {
    r.expect(!a.options[i].empty(), "option " + std::to_string(i) + " is empty");
    for (const auto& l : a.options[i]) check_literal(l, "option " + std::to_string(i));
  }
  return r;
}

void validate_activity(const ActivityData& activity, const ActivityRules& rules) {
  const CheckReport report = check_activity_data(activity, rules);
  if (!report.ok()) throw InvalidArgument(report.text());
}

}  // namespace lithe
