#include "lithe/sdk/activity.h"

#include <algorithm>

#include <array>
#include <tuple>

namespace lithe {

bool Literal::operator<(const Literal& o) const {
  return std::make_tuple(static_cast<int32_t>(predicate), a, b, negations) <
         std::make_tuple(static_cast<int32_t>(o.predicate), o.a, o.b, o.negations);
}

std::string_view op_name(Op op) {
  static constexpr std::array<std::string_view, 10> kNames = {
      "atom", "and", "or", "not", "imply", "forall", "exists", "forn", "forpairs", "fornpairs"};
  auto i = static_cast<size_t>(op);
  return i < kNames.size() ? kNames[i] : std::string_view("unknown");
}

Formula Formula::atom(Predicate p, int32_t a, int32_t b) {
  Formula f;
  f.op = Op::Atom;
  f.predicate = p;
  f.arity = b == -1 && predicate_arity(p) == 1 ? 1 : 2;
  f.args = {a, b};
  return f;
}

Formula Formula::make(Op op, std::vector<Formula> children) {
  Formula f;
  f.op = op;
  f.children = std::move(children);
  return f;
}

Formula Formula::negate(Formula child) {
  std::vector<Formula> c;
  c.push_back(std::move(child));
  return make(Op::Not, std::move(c));
}

Formula Formula::quantifier(Op op, int32_t var, std::string category, Formula body, int32_t count) {
  Formula f;
  f.op = op;
  f.vars = {var, -1};
  f.categories[0] = std::move(category);
  f.count = count;
  f.children.push_back(std::move(body));
  return f;
}

Formula Formula::pair_quantifier(Op op, int32_t var0, std::string category0, int32_t var1,
                                 std::string category1, Formula body, int32_t count) {
  Formula f;
  f.op = op;
  f.vars = {var0, var1};
  f.categories = {std::move(category0), std::move(category1)};
  f.count = count;
  f.children.push_back(std::move(body));
  return f;
}

double CategoryInfo::longest_side() const { return std::max({size[0], size[1], size[2]}); }

std::string CategoryInfo::problem() const {
  if (name.empty()) return "a category needs a name";
  for (double d : size)
    if (!(d >= 0)) return "size entries must be >= 0";
  if (!floor && !agent && (!(volume() > 0) || !(mass > 0)))
    return "needs a positive size and mass (size: [x, y, z] in m, mass in kg)";
  return "";
}

bool Formula::operator==(const Formula& o) const {
  // Source locations are not part of a formula's meaning.
  return op == o.op && predicate == o.predicate && arity == o.arity && args == o.args &&
         vars == o.vars && categories == o.categories && count == o.count && children == o.children;
}

int32_t ActivityData::find_object(std::string_view instance_name) const {
  for (size_t i = 0; i < objects.size(); ++i)
    if (objects[i].name == instance_name) return static_cast<int32_t>(i);
  return -1;
}

std::vector<int32_t> ActivityData::objects_of(std::string_view category) const {
  std::vector<int32_t> out;
  for (size_t i = 0; i < objects.size(); ++i)
    if (objects[i].category == category) out.push_back(static_cast<int32_t>(i));
  return out;
}

std::vector<std::string> ActivityData::categories() const {
  std::vector<std::string> out;
  for (const auto& o : objects) {
    bool seen = false;
    for (const auto& c : out) seen = seen || c == o.category;
    if (!seen) out.push_back(o.category);
  }
  return out;
}

std::vector<const Formula*> ActivityData::conjuncts() const {
  std::vector<const Formula*> out;
  if (goal.op == Op::And) {
    for (const auto& c : goal.children) out.push_back(&c);
  } else {
    out.push_back(&goal);
  }
  return out;
}

int32_t ActivityData::agent() const {
  for (size_t i = 0; i < objects.size(); ++i)
    if (objects[i].category == "agent.n.01") return static_cast<int32_t>(i);
  return -1;
}

}  // namespace lithe
