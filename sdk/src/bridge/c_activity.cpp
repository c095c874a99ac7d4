// Activities across the boundary: the description, its goal flattened to a preorder node list
// and back, and the categories the activity introduces.
#include <cstddef>
#include <string>
#include <type_traits>

#include "lithe/sdk/bridge.h"
#include "lithe/sdk/detail/c_views.h"
#include "sizes.h"

namespace lithe::bridge {

// Literals cross as arrays of the C struct: the C++ struct must keep its layout.
static_assert(sizeof(Literal) == sizeof(lithe_literal) && std::is_standard_layout_v<Literal>);
static_assert(offsetof(Literal, negations) == offsetof(lithe_literal, negations));

namespace {

void flatten(const Formula& f, std::vector<lithe_formula_node>& out) {
  lithe_formula_node n{};
  n.op = static_cast<int32_t>(f.op);
  n.n_children = static_cast<int32_t>(f.children.size());
  n.predicate = static_cast<int32_t>(f.predicate);
  n.arity = f.arity;
  n.arg[0] = f.args[0];
  n.arg[1] = f.args[1];
  n.var[0] = f.vars[0];
  n.var[1] = f.vars[1];
  n.category[0] = f.categories[0].empty() ? nullptr : f.categories[0].c_str();
  n.category[1] = f.categories[1].empty() ? nullptr : f.categories[1].c_str();
  n.count = f.count;
  n.line = f.line;
  n.column = f.column;
  out.push_back(n);
  for (const auto& c : f.children) flatten(c, out);
}

Formula unflatten(const lithe_formula_node* nodes, uint64_t n, uint64_t& pos) {
  if (pos >= n) throw InvalidArgument("goal formula: node list ends inside a subtree");
  const lithe_formula_node& c = nodes[pos++];
  if (c.op < LITHE_OP_ATOM || c.op > LITHE_OP_FORNPAIRS)
    throw InvalidArgument("goal formula: unknown operator id " + std::to_string(c.op));
  if (c.n_children < 0) throw InvalidArgument("goal formula: negative child count");
  Formula f;
  f.op = static_cast<Op>(c.op);
  f.predicate = static_cast<Predicate>(c.predicate);
  f.arity = c.arity;
  f.args = {c.arg[0], c.arg[1]};
  f.vars = {c.var[0], c.var[1]};
  f.categories = {c.category[0] ? c.category[0] : "", c.category[1] ? c.category[1] : ""};
  f.count = c.count;
  f.line = c.line;
  f.column = c.column;
  f.children.reserve(static_cast<size_t>(c.n_children));
  for (int32_t i = 0; i < c.n_children; ++i) f.children.push_back(unflatten(nodes, n, pos));
  return f;
}

const char* c_str_or_null(const std::string& s) { return s.c_str(); }

}  // namespace

CActivity::CActivity(const ActivityData& d) {
  for (const auto& o : d.objects) {
    lithe_object_desc c{};
    c.name = c_str_or_null(o.name);
    c.category = c_str_or_null(o.category);
    c.display_name = c_str_or_null(o.display_name);
    c.room = o.room;
    c.abilities = o.abilities;
    objects_.push_back(c);
  }
  for (const auto& r : d.rooms) rooms_.push_back(to_c(r));
  for (const auto& v : d.variables) variables_.push_back(to_c(v));
  flatten(d.goal, nodes_);
  for (const auto& opt : d.options)
    options_.push_back(
        lithe_option{reinterpret_cast<const lithe_literal*>(opt.data()), opt.size()});
  c_.struct_size = sizeof(lithe_activity_desc);
  c_.name = d.name.c_str();
  c_.problem_name = d.problem_name.c_str();
  c_.source = d.source.c_str();
  c_.version = d.version.c_str();
  c_.objects = objects_.data();
  c_.n_objects = objects_.size();
  c_.rooms = rooms_.data();
  c_.n_rooms = rooms_.size();
  c_.init = reinterpret_cast<const lithe_literal*>(d.init.data());
  c_.n_init = d.init.size();
  c_.goal = nodes_.data();
  c_.n_goal_nodes = nodes_.size();
  c_.variables = variables_.data();
  c_.n_variables = variables_.size();
  c_.options = options_.data();
  c_.n_options = options_.size();
  c_.goal_text = to_c(d.goal_text);
  c_.init_text = to_c(d.init_text);
  c_.description_text = to_c(d.description_text);
  for (const auto& k : d.introduced_categories) {
    lithe_category_desc c{};
    c.name = k.name.c_str();
    for (size_t i = 0; i < 3; ++i) c.size[i] = k.size[i];
    c.mass = k.mass;
    c.roles = (k.surface ? LITHE_ROLE_SURFACE : 0u) | (k.container ? LITHE_ROLE_CONTAINER : 0u) |
              (k.under_space ? LITHE_ROLE_UNDER_SPACE : 0u) | (k.floor ? LITHE_ROLE_FLOOR : 0u) |
              (k.agent ? LITHE_ROLE_AGENT : 0u);
    c.source = static_cast<int32_t>(k.source);
    c.shape = k.shape.c_str();
    categories_.push_back(c);
  }
  c_.categories = categories_.data();
  c_.n_categories = categories_.size();
}

ActivityData from_c(const lithe_activity_desc& c) {
  // Sizes are checked exactly: the ABI version decides compatibility, so a struct of another
  // size means headers other than the version says (docs/abi.md, "Struct sizes").
  check_struct_size("activity description", c.struct_size, sizeof(lithe_activity_desc));
  auto str = [](const char* s) { return std::string(s ? s : ""); };
  ActivityData d;
  d.name = str(c.name);
  d.problem_name = str(c.problem_name);
  d.source = str(c.source);
  d.version = str(c.version);
  for (uint64_t i = 0; i < c.n_objects; ++i) {
    const auto& o = c.objects[i];
    d.objects.push_back(
        ObjectInfo{str(o.name), str(o.category), str(o.display_name), o.room, o.abilities});
  }
  for (uint64_t i = 0; i < c.n_rooms; ++i) d.rooms.emplace_back(from_c(c.rooms[i]));
  auto lits = [](const lithe_literal* p, uint64_t n) {
    const auto* b = reinterpret_cast<const Literal*>(p);
    return std::vector<Literal>(b, b + (p ? n : 0));
  };
  d.init = lits(c.init, c.n_init);
  if (c.n_goal_nodes > 0) {
    uint64_t pos = 0;
    d.goal = unflatten(c.goal, c.n_goal_nodes, pos);
    if (pos != c.n_goal_nodes)
      throw InvalidArgument("goal formula: " + std::to_string(c.n_goal_nodes - pos) +
                            " nodes after the root's subtree");
  }
  for (uint64_t i = 0; i < c.n_variables; ++i) d.variables.emplace_back(from_c(c.variables[i]));
  for (uint64_t i = 0; i < c.n_options; ++i)
    d.options.push_back(lits(c.options[i].literals, c.options[i].count));
  d.goal_text = std::string(from_c(c.goal_text));
  d.init_text = std::string(from_c(c.init_text));
  d.description_text = std::string(from_c(c.description_text));
  for (uint64_t i = 0; c.categories && i < c.n_categories; ++i) {
    const lithe_category_desc& k = c.categories[i];
    if (k.source < LITHE_SOURCE_NONE || k.source > LITHE_SOURCE_ONTOP)
      throw InvalidArgument("category '" + str(k.name) + "': unknown source zone id " +
                            std::to_string(k.source));
    CategoryInfo info;
    info.name = str(k.name);
    for (size_t j = 0; j < 3; ++j) info.size[j] = k.size[j];
    info.mass = k.mass;
    info.surface = (k.roles & LITHE_ROLE_SURFACE) != 0;
    info.container = (k.roles & LITHE_ROLE_CONTAINER) != 0;
    info.under_space = (k.roles & LITHE_ROLE_UNDER_SPACE) != 0;
    info.floor = (k.roles & LITHE_ROLE_FLOOR) != 0;
    info.agent = (k.roles & LITHE_ROLE_AGENT) != 0;
    info.source = static_cast<SourceZone>(k.source);
    info.shape = str(k.shape);
    d.introduced_categories.push_back(std::move(info));
  }
  return d;
}

}  // namespace lithe::bridge
