// BDDL problem and domain files: a typed tree with source locations, and its conversion into
// the SDK's ActivityData, with the semantics of upstream bddl 1.0.1 (docs/bddl.md):
//  - everything is lower-cased; the activity name (the folder name) keeps its capitals;
//  - (:objects a b - cat ...) groups instances by category; trailing untyped names get the
//    category "object"; objects are ordered as upstream's scope iterates them (categories in
//    first-appearance order, each with its instances), which is file order in practice;
//  - (:init ...) holds ground literals, (not (p ...)) included; inroom's second argument is a
//    room type, collected in ActivityData::rooms;
//  - (:goal F): a top-level (and ...) lists the goal's conjuncts; atom terms are "?name" (or
//    "name": upstream strips the '?' either way) and name the innermost bound variable of that
//    name, else a declared instance.
// Where upstream silently accepts broken input (an unknown section, a second :goal formula,
// a category listed twice, which would drop objects), lithe refuses it with a BddlError.
#ifndef LITHE_ACTIVITY_BDDL_H_
#define LITHE_ACTIVITY_BDDL_H_

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "lithe/activity/sexpr.h"
#include "lithe/sdk/activity.h"

namespace lithe::activity {

struct ParseOptions {
  std::string domain = "igibson";  // the (:domain NAME) a problem must name
  ReadLimits limits;
};

// The typed tree of a problem file. Names are as written, lower-cased, '?' kept.
struct TermAst {
  std::string name;
  Location where;
};

struct AtomAst {
  Predicate predicate = Predicate::Inside;
  std::vector<TermAst> args;
  Location where;
};

struct InitAst {
  AtomAst atom;
  bool negated = false;
  Location where;
};

struct BindingAst {  // (?cabinet.n.01 - cabinet.n.01)
  std::string variable;
  std::string category;
  Location where;           // the '('
  Location category_where;  // the category token
};

struct GoalAst {
  Op op = Op::And;
  AtomAst atom;                      // Atom
  std::vector<BindingAst> bindings;  // quantifiers: one, or two for the pair forms
  int32_t count = 0;                 // ForN, ForNPairs
  std::vector<GoalAst> children;
  Location where;
};

struct ObjectAst {
  std::string name;
  std::string category;
  Location where;
};

struct ProblemAst {
  std::string file;
  std::string problem_name;
  std::string domain;
  std::vector<ObjectAst> objects;  // upstream scope order
  std::vector<InitAst> init;       // file order
  GoalAst goal;
  Location where;
};

struct PredicateDeclAst {
  std::string name;
  std::vector<std::string> parameters;  // "?obj1", ...
  Location where;
};

struct DomainAst {
  std::string file;
  std::string name;
  std::vector<std::string> requirements;
  std::vector<PredicateDeclAst> predicates;  // all of them (upstream keeps only the first)
};

// Syntax of a problem (sections, literals, formulas, predicates and arities). Throws BddlError.
ProblemAst parse_problem_ast(const SExpr& root, const std::string& file,
                             const ParseOptions& options = {});
// Names resolved against the declarations: objects, categories, variables. Throws BddlError.
ActivityData to_activity(const ProblemAst& problem, const std::string& activity_name);

// read_sexpr + parse_problem_ast + to_activity.
ActivityData parse_problem(std::string_view text, const std::string& file,
                           const std::string& activity_name, const ParseOptions& options = {});
// Reads and parses a problem file. The activity name defaults to the file's folder name.
ActivityData load_problem(const std::filesystem::path& file, std::string activity_name = "",
                          const ParseOptions& options = {});

DomainAst parse_domain(std::string_view text, const std::string& file,
                       const ReadLimits& limits = {});
DomainAst load_domain(const std::filesystem::path& file, const ReadLimits& limits = {});

// The whole file as bytes; BddlError("<file>: cannot read ...") if it cannot be read or is
// larger than `max_bytes` (checked before reading).
std::string read_text_file(const std::filesystem::path& file, size_t max_bytes);

}  // namespace lithe::activity

#endif  // LITHE_ACTIVITY_BDDL_H_
