#include "lithe/activity/bddl.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <unordered_map>
#include <unordered_set>

namespace lithe::activity {

namespace {

constexpr uint32_t kMaxCount = 1000000;  // forn / fornpairs counts beyond any instance count

std::string at(Location l) { return std::to_string(l.line) + ":" + std::to_string(l.column); }

std::optional<Op> operator_from_token(std::string_view t) {
  static constexpr std::pair<std::string_view, Op> kOps[] = {{"and", Op::And},
                                                             {"or", Op::Or},
                                                             {"not", Op::Not},
                                                             {"imply", Op::Imply},
                                                             {"forall", Op::ForAll},
                                                             {"exists", Op::Exists},
                                                             {"forn", Op::ForN},
                                                             {"forpairs", Op::ForPairs},
                                                             {"fornpairs", Op::ForNPairs}};
  for (const auto& [name, op] : kOps)
    if (name == t) return op;
  return std::nullopt;
}

std::string predicate_list() {
  std::string out;
  for (int i = 0; i < kNumPredicates; ++i) {
    auto p = static_cast<Predicate>(i);
    if (is_robot_relation(p)) continue;
    out += (out.empty() ? "" : ", ") + std::string(predicate_name(p));
  }
  return out;
}

// upstream strips '?' from both ends of terms and variable names (str.strip("?")).
std::string_view strip_marks(std::string_view s) {
  while (!s.empty() && s.front() == '?') s.remove_prefix(1);
  while (!s.empty() && s.back() == '?') s.remove_suffix(1);
  return s;
}

// A section's elements after its head, or a formula's operands.
struct Cursor {
  const SExpr& list;
  size_t next = 1;
  bool done() const { return next >= list.items.size(); }
  // Where the next element is, or the closing ')' when there is none.
  Location here() const { return done() ? list.end : list.items[next].where; }
  std::string found() const { return done() ? "')'" : describe(list.items[next]); }
};

class ProblemParser {
 public:
  ProblemParser(const std::string& file, const ParseOptions& options)
      : file_(file), options_(options) {}

  [[noreturn]] void fail(Location where, const std::string& message) const {
    throw BddlError(file_, where, message);
  }

  ProblemAst parse(const SExpr& root) {
    ProblemAst out;
    out.file = file_;
    out.where = root.where;
    if (!root.is_list || root.head() != "define") {
      Cursor c{root, 0};
      fail(root.is_list ? c.here() : root.where, "expected '(define (problem NAME) ...)', found " +
                                                     (root.is_list ? c.found() : describe(root)));
    }
    const SExpr* sections[5] = {};  // problem, :domain, :objects, :init, :goal
    static constexpr std::string_view kNames[5] = {"problem", ":domain", ":objects", ":init",
                                                   ":goal"};
    for (size_t i = 1; i < root.items.size(); ++i) {
      const SExpr& s = root.items[i];
      const std::string_view h = s.head();
      if (h == ":requirements") continue;  // accepted and ignored, as upstream
      if (h == "domain") {
        fail(s.where,
             "expected (problem NAME), found '(domain ...)': this is a domain "
             "definition, not a problem");
      }
      int slot = -1;
      for (int k = 0; k < 5; ++k)
        if (h == kNames[k]) slot = k;
      if (slot < 0) {
        fail(s.where,
             "expected a section (problem NAME), (:domain NAME), (:requirements ...), "
             "(:objects ...), (:init ...) or (:goal ...), found " +
                 describe(s));
      }
      if (sections[slot]) {
        fail(s.where, "expected one (" + std::string(kNames[slot]) +
                          " ...) section, found a second one (the first is at " +
                          at(sections[slot]->where) + ")");
      }
      sections[slot] = &s;
    }
    for (int k = 0; k < 5; ++k) {
      if (!sections[k]) {
        fail(root.where, "expected a (" + std::string(kNames[k]) +
                             " ...) section in the problem definition, found none");
      }
    }
    out.problem_name = single_name(*sections[0], "(problem NAME)");
    out.domain = single_name(*sections[1], "(:domain NAME)");
    if (out.domain != options_.domain) {
      fail(sections[1]->items[1].where,
           "expected domain '" + options_.domain + "', found '" + out.domain + "'");
    }
    out.objects = objects(*sections[2]);
    out.init = init(*sections[3]);
    out.goal = goal(*sections[4]);
    return out;
  }

 private:
  // The element that breaks "(head X)": the missing X, a list in its place, or a third element.
  static Cursor unexpected_in_pair(const SExpr& s) {
    return Cursor{s, s.items.size() >= 2 && s.items[1].is_list ? size_t{1} : size_t{2}};
  }

  std::string single_name(const SExpr& s, const std::string& form) const {
    if (s.items.size() != 2 || s.items[1].is_list) {
      const Cursor c = unexpected_in_pair(s);
      fail(c.here(), "expected " + form + ", found " + c.found());
    }
    return s.items[1].token;
  }

  std::vector<ObjectAst> objects(const SExpr& s) const {
    std::vector<std::pair<std::string, std::vector<ObjectAst>>> groups;
    std::map<std::string, Location, std::less<>> seen, categories;
    std::vector<ObjectAst> pending;
    for (Cursor c{s}; !c.done(); ++c.next) {
      const SExpr& e = s.items[c.next];
      if (e.is_list) fail(e.where, "expected an object name or '-', found " + describe(e));
      if (e.token != "-") {
        if (e.token[0] == '?') {
          fail(e.where, "expected an object name, found " + describe(e) +
                            " (a name starting with '?' is a variable)");
        }
        if (auto it = seen.find(e.token); it != seen.end()) {
          fail(e.where, "expected each object once in (:objects ...), found " + describe(e) +
                            " again (first at " + at(it->second) + ")");
        }
        seen.emplace(e.token, e.where);
        pending.push_back({e.token, "", e.where});
        continue;
      }
      if (pending.empty()) fail(e.where, "expected an object name before '-', found '-'");
      ++c.next;
      if (c.done() || s.items[c.next].is_list || s.items[c.next].token == "-" ||
          s.items[c.next].token[0] == '?') {
        fail(c.here(), "expected a category such as bowl.n.01 after '-', found " + c.found());
      }
      const SExpr& cat = s.items[c.next];
      if (auto it = categories.find(cat.token); it != categories.end()) {
        fail(cat.where, "expected each category once in (:objects ...), found " + describe(cat) +
                            " again (first at " + at(it->second) +
                            "); list all its instances before one '- " + cat.token + "'");
      }
      categories.emplace(cat.token, cat.where);
      for (auto& o : pending) o.category = cat.token;
      groups.emplace_back(cat.token, std::move(pending));
      pending.clear();
    }
    if (!pending.empty()) {
      // Untyped names belong to "object", appended to an explicit "object" list if there is one.
      for (auto& o : pending) o.category = "object";
      auto it = std::find_if(groups.begin(), groups.end(),
                             [](const auto& g) { return g.first == "object"; });
      if (it == groups.end()) it = groups.insert(groups.end(), {"object", {}});
      it->second.insert(it->second.end(), pending.begin(), pending.end());
    }
    if (groups.empty()) fail(s.end, "expected at least one object in (:objects ...), found ')'");
    std::vector<ObjectAst> out;
    for (auto& g : groups)
      for (auto& o : g.second) out.push_back(std::move(o));
    return out;
  }

  AtomAst atom(const SExpr& e, bool ground) const {
    AtomAst a;
    a.where = e.where;
    const std::string_view h = e.head();
    auto p = predicate_from_name(h);
    if (!p) {
      if (ground && operator_from_token(h)) {
        fail(e.where, "expected a ground literal, found " + describe(e) +
                          ": (:init ...) lists literals without connectives");
      }
      fail(e.items.empty() ? e.where : e.items[0].where,
           std::string(ground ? "expected a predicate"
                              : "expected an operator (and, or, not, "
                                "imply, forall, exists, forn, forpairs, "
                                "fornpairs) or a predicate") +
               " (" + predicate_list() + "), found " +
               (e.items.empty() ? std::string("'()'") : describe(e.items[0])));
    }
    if (!ground && *p == Predicate::InRoom) {
      fail(e.where, "expected a goal predicate, found 'inroom' (inroom is only allowed in :init)");
    }
    a.predicate = *p;
    const int arity = predicate_arity(*p);
    const size_t given = e.items.size() - 1;
    if (given != static_cast<size_t>(arity)) {
      Cursor c{e, given < static_cast<size_t>(arity) ? e.items.size() : size_t(arity) + 1};
      fail(c.here(), "expected " + std::to_string(arity) + " argument" + (arity == 1 ? "" : "s") +
                         " for '" + std::string(h) + "', found " + std::to_string(given));
    }
    for (size_t i = 1; i < e.items.size(); ++i) {
      const SExpr& t = e.items[i];
      if (t.is_list || t.token == "-") {
        fail(t.where, std::string(ground ? "expected an object name"
                                         : "expected a term such as "
                                           "?bowl.n.01_1") +
                          ", found " + describe(t));
      }
      const bool room = *p == Predicate::InRoom && i == 2;
      if (ground && t.token[0] == '?') {
        fail(t.where, std::string("expected ") + (room ? "a room type" : "an object name") +
                          ", found " + describe(t) + " (:init literals are ground)");
      }
      a.args.push_back({t.token, t.where});
    }
    return a;
  }

  std::vector<InitAst> init(const SExpr& s) const {
    std::vector<InitAst> out;
    for (size_t i = 1; i < s.items.size(); ++i) {
      const SExpr& e = s.items[i];
      if (!e.is_list || e.head().empty()) {
        fail(e.where,
             "expected a literal such as (ontop a b) or (not (dusty a)), found " + describe(e));
      }
      InitAst lit;
      lit.where = e.where;
      if (e.head() == "not") {
        if (e.items.size() != 2 || !e.items[1].is_list) {
          const Cursor c = e.items.size() == 2 ? Cursor{e, 1} : unexpected_in_pair(e);
          fail(c.here(), "expected one atom inside (not ...), found " + c.found());
        }
        const SExpr& inner = e.items[1];
        if (inner.head() == "not") {
          fail(inner.where,
               "expected an atom inside (not ...), found '(not ...)': :init "
               "literals take at most one 'not'");
        }
        lit.atom = atom(inner, true);
        if (lit.atom.predicate == Predicate::InRoom) {
          fail(inner.where,
               "expected a state inside (not ...), found 'inroom' (a room anchor "
               "cannot be negated)");
        }
        lit.negated = true;
      } else {
        lit.atom = atom(e, true);
      }
      out.push_back(std::move(lit));
    }
    return out;
  }

  int32_t count(const SExpr& e) const {
    const bool ok = e.is_list && e.items.size() == 1 && e.items[0].is_token() &&
                    e.items[0].token.size() <= 7 &&
                    e.items[0].token.find_first_not_of("0123456789") == std::string::npos &&
                    std::stoul(e.items[0].token) <= kMaxCount;
    if (!ok) {
      fail(e.where, "expected a count such as (2) (at most " + std::to_string(kMaxCount) +
                        "), found " + describe(e));
    }
    return static_cast<int32_t>(std::stoul(e.items[0].token));
  }

  BindingAst binding(const SExpr& e) const {
    const bool ok = e.is_list && e.items.size() == 3 && e.items[0].is_token() &&
                    e.items[0].token.size() > 1 && e.items[0].token[0] == '?' &&
                    e.items[1].is_token("-") && e.items[2].is_token() &&
                    e.items[2].token[0] != '?' && e.items[2].token != "-";
    if (!ok) {
      fail(e.where, "expected a variable binding such as (?cabinet.n.01 - cabinet.n.01), found " +
                        describe(e));
    }
    return {e.items[0].token, e.items[2].token, e.where, e.items[2].where};
  }

  GoalAst formula(const SExpr& e) const {
    if (!e.is_list || e.items.empty() || e.items[0].is_list) {
      fail(e.where, "expected a formula such as (inside ?a ?b) or (and ...), found " + describe(e));
    }
    GoalAst g;
    g.where = e.where;
    const auto op = operator_from_token(e.head());
    if (!op) {
      g.op = Op::Atom;
      g.atom = atom(e, false);
      return g;
    }
    g.op = *op;
    // Operands: (count) and bindings first, then formulas.
    size_t n_count = 0, n_bindings = 0, n_formulas = 0;  // 0 formulas = any number
    std::string form;
    switch (*op) {
      case Op::And:
        form = "(and formula...)";
        break;
      case Op::Or:
        form = "(or formula...)";
        break;
      case Op::Not:
        n_formulas = 1;
        form = "(not formula)";
        break;
      case Op::Imply:
        n_formulas = 2;
        form = "(imply antecedent consequent)";
        break;
      case Op::ForAll:
      case Op::Exists:
        n_bindings = 1;
        n_formulas = 1;
        form = "(" + std::string(e.head()) + " (?x - category) formula)";
        break;
      case Op::ForN:
        n_count = n_bindings = n_formulas = 1;
        form = "(forn (N) (?x - category) formula)";
        break;
      case Op::ForPairs:
        n_bindings = 2;
        n_formulas = 1;
        form = "(forpairs (?x - category1) (?y - category2) formula)";
        break;
      case Op::ForNPairs:
        n_count = n_formulas = 1;
        n_bindings = 2;
        form = "(fornpairs (N) (?x - category1) (?y - category2) formula)";
        break;
      case Op::Atom:
        break;
    }
    const size_t operands = e.items.size() - 1;
    const size_t fixed = n_count + n_bindings + n_formulas;
    if (n_formulas > 0 && operands != fixed) {
      Cursor c{e, operands < fixed ? e.items.size() : fixed + 1};
      fail(c.here(), "expected " + form + " with " + std::to_string(fixed) + " operand" +
                         (fixed == 1 ? "" : "s") + ", found " + std::to_string(operands));
    }
    size_t i = 1;
    if (n_count) g.count = count(e.items[i++]);
    for (size_t b = 0; b < n_bindings; ++b) g.bindings.push_back(binding(e.items[i++]));
    for (; i < e.items.size(); ++i) g.children.push_back(formula(e.items[i]));
    return g;
  }

  GoalAst goal(const SExpr& s) const {
    if (s.items.size() != 2) {
      Cursor c{s, s.items.size() < 2 ? size_t{1} : size_t{2}};
      fail(c.here(), s.items.size() < 2
                         ? "expected a goal formula in (:goal ...), found ')'"
                         : "expected one goal formula in (:goal ...) (wrap several in (and ...)), "
                           "found a second one: " +
                               c.found());
    }
    GoalAst g = formula(s.items[1]);
    if (g.op == Op::And && g.children.empty()) {
      fail(s.items[1].where,
           "expected at least one goal condition in the top-level (and ...), "
           "found none");
    }
    return g;
  }

  const std::string& file_;
  const ParseOptions& options_;
};

// Resolves the names of a ProblemAst into indices.
class Resolver {
 public:
  Resolver(const ProblemAst& p, ActivityData& out) : p_(p), out_(out) {}

  [[noreturn]] void fail(Location where, const std::string& message) const {
    throw BddlError(p_.file, where, message);
  }

  void run() {
    for (const auto& o : p_.objects) {
      index_.emplace(o.name, static_cast<int32_t>(out_.objects.size()));
      categories_.insert(o.category);
      ObjectInfo info;
      info.name = o.name;
      info.category = o.category;
      out_.objects.push_back(std::move(info));
    }
    for (const auto& lit : p_.init) {
      Literal l;
      l.predicate = lit.atom.predicate;
      l.negations = lit.negated ? 1 : 0;
      l.a = object(lit.atom.args[0], "expected a declared object");
      if (lit.atom.args.size() == 2) {
        if (l.predicate == Predicate::InRoom) {
          l.b = room(lit.atom.args[1].name);
          auto& obj = out_.objects[static_cast<size_t>(l.a)];
          if (obj.room < 0) obj.room = l.b;
        } else {
          l.b = object(lit.atom.args[1], "expected a declared object");
        }
      }
      out_.init.push_back(l);
    }
    out_.goal = formula(p_.goal);
  }

 private:
  int32_t object(const TermAst& t, const char* expected) const {
    auto it = index_.find(t.name);
    if (it == index_.end()) fail(t.where, std::string(expected) + ", found '" + t.name + "'");
    return it->second;
  }

  int32_t room(const std::string& name) {
    for (size_t i = 0; i < out_.rooms.size(); ++i)
      if (out_.rooms[i] == name) return static_cast<int32_t>(i);
    out_.rooms.push_back(name);
    return static_cast<int32_t>(out_.rooms.size() - 1);
  }

  int32_t term(const TermAst& t) const {
    const std::string_view label = strip_marks(t.name);
    for (auto it = scope_.rbegin(); it != scope_.rend(); ++it)
      if (it->first == label) return variable_term(it->second);
    auto obj = index_.find(std::string(label));
    if (obj == index_.end()) {
      fail(t.where, "expected a declared object or a bound variable, found '" + t.name + "'");
    }
    return obj->second;
  }

  int32_t bind(const BindingAst& b) {
    if (categories_.find(b.category) == categories_.end()) {
      fail(b.category_where, "expected a declared category, found '" + b.category +
                                 "' (quantifiers range over the objects declared with exactly "
                                 "that category)");
    }
    const auto id = static_cast<int32_t>(out_.variables.size());
    out_.variables.push_back(b.variable);
    scope_.emplace_back(std::string(strip_marks(b.variable)), id);
    return id;
  }

  Formula formula(const GoalAst& g) {
    Formula f;
    if (g.op == Op::Atom) {
      const int32_t a = term(g.atom.args[0]);
      const int32_t b = g.atom.args.size() == 2 ? term(g.atom.args[1]) : -1;
      f = Formula::atom(g.atom.predicate, a, b);
    } else if (g.bindings.empty()) {
      std::vector<Formula> children;
      for (const auto& c : g.children) children.push_back(formula(c));
      f = Formula::make(g.op, std::move(children));
    } else {
      const size_t depth = scope_.size();
      const int32_t v0 = bind(g.bindings[0]);
      const int32_t v1 = g.bindings.size() == 2 ? bind(g.bindings[1]) : -1;
      Formula body = formula(g.children[0]);
      scope_.resize(depth);
      if (v1 >= 0) {
        f = Formula::pair_quantifier(g.op, v0, g.bindings[0].category, v1, g.bindings[1].category,
                                     std::move(body), g.count);
      } else {
        f = Formula::quantifier(g.op, v0, g.bindings[0].category, std::move(body), g.count);
      }
    }
    f.line = g.where.line;
    f.column = g.where.column;
    return f;
  }

  const ProblemAst& p_;
  ActivityData& out_;
  std::unordered_map<std::string, int32_t> index_;
  std::unordered_set<std::string> categories_;
  std::vector<std::pair<std::string, int32_t>> scope_;  // label -> variable id, innermost last
};

}  // namespace

ProblemAst parse_problem_ast(const SExpr& root, const std::string& file,
                             const ParseOptions& options) {
  return ProblemParser(file, options).parse(root);
}

ActivityData to_activity(const ProblemAst& problem, const std::string& activity_name) {
  ActivityData out;
  out.name = activity_name;
  out.problem_name = problem.problem_name;
  out.source = problem.file;
  Resolver(problem, out).run();
  return out;
}

ActivityData parse_problem(std::string_view text, const std::string& file,
                           const std::string& activity_name, const ParseOptions& options) {
  return to_activity(parse_problem_ast(read_sexpr(text, file, options.limits), file, options),
                     activity_name);
}

std::string read_text_file(const std::filesystem::path& file, size_t max_bytes) {
  std::error_code ec;
  const std::string name = file.string();
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw BddlError(name, {},
                    std::filesystem::exists(file, ec) ? "cannot read: not a regular file"
                                                      : "cannot read: no such file");
  }
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) throw BddlError(name, {}, "cannot read: " + ec.message());
  if (size > max_bytes) {
    throw BddlError(name, {1, 1},
                    "expected a BDDL file of at most " + std::to_string(max_bytes) +
                        " bytes, found " + std::to_string(size) + " bytes");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw BddlError(name, {}, "cannot read: the file could not be opened");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

ActivityData load_problem(const std::filesystem::path& file, std::string activity_name,
                          const ParseOptions& options) {
  if (activity_name.empty()) activity_name = file.parent_path().filename().string();
  return parse_problem(read_text_file(file, options.limits.max_bytes), file.string(), activity_name,
                       options);
}

DomainAst parse_domain(std::string_view text, const std::string& file, const ReadLimits& limits) {
  const SExpr root = read_sexpr(text, file, limits);
  auto fail = [&](Location where, const std::string& message) {
    throw BddlError(file, where, message);
  };
  if (root.head() != "define") {
    Cursor c{root, 0};
    fail(c.here(), "expected '(define (domain NAME) ...)', found " + c.found());
  }
  DomainAst out;
  out.file = file;
  bool named = false;
  for (size_t i = 1; i < root.items.size(); ++i) {
    const SExpr& s = root.items[i];
    const std::string_view h = s.head();
    if (h == "domain") {
      if (s.items.size() != 2 || s.items[1].is_list) {
        fail(s.where, "expected (domain NAME), found " + describe(s));
      }
      out.name = s.items[1].token;
      named = true;
    } else if (h == ":requirements") {
      for (size_t k = 1; k < s.items.size(); ++k) {
        if (s.items[k].is_list) fail(s.items[k].where, "expected a requirement such as :adl");
        out.requirements.push_back(s.items[k].token);
      }
    } else if (h == ":predicates") {
      for (size_t k = 1; k < s.items.size(); ++k) {
        const SExpr& p = s.items[k];
        if (p.head().empty()) {
          fail(p.where, "expected a predicate declaration such as (inside ?obj1 ?obj2), found " +
                            describe(p));
        }
        PredicateDeclAst decl{std::string(p.head()), {}, p.where};
        for (size_t j = 1; j < p.items.size(); ++j) {
          if (p.items[j].is_list || p.items[j].token[0] != '?') {
            fail(p.items[j].where,
                 "expected a parameter such as ?obj1, found " + describe(p.items[j]));
          }
          decl.parameters.push_back(p.items[j].token);
        }
        out.predicates.push_back(std::move(decl));
      }
    } else if (h == "problem") {
      fail(s.where,
           "expected (domain NAME), found '(problem ...)': this is a problem "
           "definition, not a domain");
    } else {
      fail(s.where,
           "expected a section (domain NAME), (:requirements ...) or (:predicates ...), "
           "found " +
               describe(s));
    }
  }
  if (!named) fail(root.where, "expected a (domain NAME) section, found none");
  return out;
}

DomainAst load_domain(const std::filesystem::path& file, const ReadLimits& limits) {
  return parse_domain(read_text_file(file, limits.max_bytes), file.string(), limits);
}

}  // namespace lithe::activity
