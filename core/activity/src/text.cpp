#include "lithe/activity/text.h"

#include <array>
#include <cctype>
#include <map>
#include <set>

#include "lithe/sdk/error.h"

namespace lithe::activity {

namespace {

// Indexed by lithe_predicate. Every phrase starts with "is " so negation can insert "not".
constexpr std::array<std::string_view, kNumPredicates> kPhrases = {"is inside",
                                                                   "is next to",
                                                                   "is on top of",
                                                                   "is under",
                                                                   "is on",
                                                                   "is touching",
                                                                   "is in",
                                                                   "is open",
                                                                   "is toggled on",
                                                                   "is dusty",
                                                                   "is stained",
                                                                   "is soaked",
                                                                   "is cooked",
                                                                   "is frozen",
                                                                   "is sliced",
                                                                   "is burnt",
                                                                   "is broken",
                                                                   "is perished",
                                                                   "is screwed",
                                                                   "is time set",
                                                                   "is in reach of",
                                                                   "is in same room as",
                                                                   "is in field of view of",
                                                                   "is in hand of"};

std::string_view lemma(std::string_view name) {
  while (!name.empty() && name.front() == '?') name.remove_prefix(1);
  return name.substr(0, name.find('.'));
}

std::string underscores(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c == '.') c = '_';
  return out;
}

std::string room_words(std::string_view room) {
  std::string out(room);
  for (char& c : out)
    if (c == '_') c = ' ';
  return out;
}

bool binary(const Literal& l) { return predicate_arity(l.predicate) == 2; }

const std::string& object_text(const ActivityData& a, int32_t i) {
  const ObjectInfo& o = a.objects.at(static_cast<size_t>(i));
  return o.display_name.empty() ? o.name : o.display_name;
}

// "<a> is [not ]<rest>[ <b>]" without the final period.
std::string clause(const ActivityData& a, const Literal& l, bool negated) {
  const std::string_view phrase = predicate_phrase(l.predicate);
  std::string out =
      object_text(a, l.a) + " is " + (negated ? "not " : "") + std::string(phrase.substr(3));
  if (l.predicate == Predicate::InRoom) {
    out += " the " + room_words(a.rooms.at(static_cast<size_t>(l.b)));
  } else if (binary(l)) {
    out += " " + object_text(a, l.b);
  }
  return out;
}

class GoalWriter {
 public:
  explicit GoalWriter(const ActivityData& a) : a_(a) {}

  std::string write(const Formula& f) const {
    switch (f.op) {
      case Op::Atom: {
        std::string out = term(f.args[0]) + " " + std::string(predicate_phrase(f.predicate));
        if (f.arity == 2) out += " " + term(f.args[1]);
        return out;
      }
      case Op::Not:
        return "the following is NOT true: " + write(f.children[0]);
      case Op::And:
        return f.children.empty() ? "true" : join(f.children, ", and ");
      case Op::Or:
        return f.children.empty() ? "false"
                                  : join(f.children, ", or ") + ", or any combination of these";
      case Op::Imply:
        return "if " + write(f.children[0]) + ", then " + write(f.children[1]) +
               ", but if not it doesn't matter";
      case Op::ForAll:
        return "for every " + noun(f.vars[0]) + ", " + write(f.children[0]);
      case Op::Exists:
        return "for at least one " + noun(f.vars[0]) + ", " + write(f.children[0]);
      case Op::ForN:
        return "for exactly " + std::to_string(f.count) + " " + noun(f.vars[0]) + "(s), " +
               write(f.children[0]);
      case Op::ForPairs:
        return "for pairs of " + noun(f.vars[0]) + "s and " + noun(f.vars[1]) + "s, " +
               write(f.children[0]);
      case Op::ForNPairs:
        return "for exactly " + std::to_string(f.count) + " pairs of " + noun(f.vars[0]) +
               "s and " + noun(f.vars[1]) + "s, " + write(f.children[0]);
    }
    return {};
  }

 private:
  std::string noun(int32_t var) const {
    return std::string(lemma(a_.variables.at(static_cast<size_t>(var))));
  }
  std::string term(int32_t t) const {
    return is_variable_term(t) ? "the " + noun(term_variable(t)) : object_text(a_, t);
  }
  std::string join(const std::vector<Formula>& items, std::string_view sep) const {
    std::string out;
    for (size_t i = 0; i < items.size(); ++i) {
      if (i) out += sep;
      out += write(items[i]);
    }
    return out;
  }

  const ActivityData& a_;
};

// Whether the sentence written for `f` starts with an object's name: an atom about an object,
// or an and / or whose first operand does.
bool object_first(const Formula& f) {
  if (f.op == Op::Atom) return !is_variable_term(f.args[0]);
  if ((f.op == Op::And || f.op == Op::Or) && !f.children.empty())
    return object_first(f.children[0]);
  return false;
}

// Sentences start with a capital unless they start with an object's name, which stays as the
// state text spells it.
void append_sentence(std::string& text, std::string sentence, bool capitalize) {
  if (capitalize && !sentence.empty())
    sentence[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(sentence[0])));
  if (!text.empty()) text += ' ';
  text += sentence;
  text += '.';
}

// `base` followed by what the instance name adds to its category ("_1").
std::string named(std::string_view instance, std::string_view category, std::string_view base) {
  if (instance.size() >= category.size() && instance.substr(0, category.size()) == category &&
      (instance.size() == category.size() || instance[category.size()] == '_')) {
    return std::string(base) + std::string(instance.substr(category.size()));
  }
  return underscores(instance);
}

}  // namespace

std::string display_name(std::string_view instance, std::string_view category) {
  return named(instance, category, lemma(category));
}

void fill_display_names(ActivityData& activity) {
  std::set<std::string> taken;
  for (const auto& o : activity.objects) {
    if (!o.display_name.empty() && !taken.insert(o.display_name).second)
      throw InvalidArgument("activity '" + activity.name + "': display name '" + o.display_name +
                            "' is given to two objects");
  }
  // Lemmas shared by several categories of this activity keep their sense.
  std::map<std::string, std::set<std::string>> categories_of_lemma;
  for (const auto& o : activity.objects)
    categories_of_lemma[std::string(lemma(o.category))].insert(o.category);
  for (auto& o : activity.objects) {
    if (!o.display_name.empty()) continue;
    const std::string_view l = lemma(o.category);
    std::string base(l);
    if (categories_of_lemma[base].size() > 1 && o.category.size() > l.size()) {
      base += '_';
      for (char c : o.category.substr(l.size()))
        if (c != '.') base += c;
    }
    std::string name = named(o.name, o.category, base);
    if (taken.count(name)) name = underscores(o.name);
    for (int k = 2; taken.count(name); ++k) name = underscores(o.name) + "_" + std::to_string(k);
    taken.insert(name);
    o.display_name = std::move(name);
  }
}

std::string_view predicate_phrase(Predicate p) {
  auto i = static_cast<size_t>(p);
  return i < kPhrases.size() ? kPhrases[i] : std::string_view("is related to");
}

void render_facts(const Fact* facts, size_t n, const std::vector<std::string>& names,
                  std::string& out) {
  out.clear();
  const auto count = static_cast<int32_t>(names.size());
  for (size_t i = 0; i < n; ++i) {
    const Fact& f = facts[i];
    const bool two = f.b >= 0;
    if (f.a < 0 || f.a >= count || f.b >= count) {
      throw InvalidArgument("render_facts: fact " + std::to_string(i) +
                            " names an object outside the " + std::to_string(count) + " names");
    }
    if (i) out += ' ';
    out += names[static_cast<size_t>(f.a)];
    out += ' ';
    out += predicate_phrase(f.predicate);
    if (two) {
      out += ' ';
      out += names[static_cast<size_t>(f.b)];
    } else if (is_robot_relation(f.predicate)) {
      out += " robot";
    }
    out += '.';
  }
}

std::string literal_sentence(const ActivityData& activity, const Literal& literal) {
  std::string out;
  for (int32_t k = 1; k < literal.negations; ++k) out += "the following is NOT true: ";
  out += clause(activity, literal, literal.negations > 0);
  return out + ".";
}

std::string init_text(const ActivityData& activity) {
  std::string out;
  for (const auto& l : activity.init) {
    if (!out.empty()) out += ' ';
    out += literal_sentence(activity, l);
  }
  return out;
}

std::string goal_text(const ActivityData& activity) {
  const GoalWriter writer(activity);
  std::string out;
  for (const Formula* c : activity.conjuncts())
    append_sentence(out, writer.write(*c), !object_first(*c));
  return out;
}

std::string description_text(const ActivityData& activity) {
  return (activity.init_text.empty() ? init_text(activity) : activity.init_text) + "\n" +
         (activity.goal_text.empty() ? goal_text(activity) : activity.goal_text);
}

std::string literal_sexpr(const ActivityData& activity, const Literal& literal) {
  std::string atom = "(" + std::string(predicate_name(literal.predicate)) + " " +
                     activity.objects.at(static_cast<size_t>(literal.a)).name;
  if (literal.predicate == Predicate::InRoom) {
    atom += " " + activity.rooms.at(static_cast<size_t>(literal.b));
  } else if (binary(literal)) {
    atom += " " + activity.objects.at(static_cast<size_t>(literal.b)).name;
  }
  atom += ")";
  for (int32_t k = 0; k < literal.negations; ++k) atom = "(not " + atom + ")";
  return atom;
}

std::string formula_sexpr(const ActivityData& activity, const Formula& f) {
  auto term = [&](int32_t t) {
    return is_variable_term(t) ? activity.variables.at(static_cast<size_t>(term_variable(t)))
                               : "?" + activity.objects.at(static_cast<size_t>(t)).name;
  };
  auto binding = [&](int i) {
    return "(" + activity.variables.at(static_cast<size_t>(f.vars[static_cast<size_t>(i)])) +
           " - " + f.categories[static_cast<size_t>(i)] + ")";
  };
  std::string out =
      "(" + std::string(f.op == Op::Atom ? predicate_name(f.predicate) : op_name(f.op));
  switch (f.op) {
    case Op::Atom:
      for (int i = 0; i < f.arity; ++i) out += " " + term(f.args[static_cast<size_t>(i)]);
      return out + ")";
    case Op::ForN:
    case Op::ForNPairs:
      out += " (" + std::to_string(f.count) + ")";
      break;
    default:
      break;
  }
  if (f.op == Op::ForAll || f.op == Op::Exists || f.op == Op::ForN) out += " " + binding(0);
  if (f.op == Op::ForPairs || f.op == Op::ForNPairs) out += " " + binding(0) + " " + binding(1);
  for (const auto& c : f.children) out += " " + formula_sexpr(activity, c);
  return out + ")";
}

std::string objects_sexpr(const ActivityData& activity) {
  std::string out;
  for (const auto& category : activity.categories()) {
    for (int32_t i : activity.objects_of(category))
      out += activity.objects[static_cast<size_t>(i)].name + " ";
    out += "- " + category;
    out += ' ';
  }
  if (!out.empty()) out.pop_back();
  return out;
}

std::string problem_sexpr(const ActivityData& activity) {
  std::string out = "(define (problem " + activity.problem_name + ")\n    (:domain igibson)\n" +
                    "    (:objects " + objects_sexpr(activity) + ")\n    (:init";
  for (const auto& l : activity.init) out += "\n        " + literal_sexpr(activity, l);
  return out + ")\n    (:goal " + formula_sexpr(activity, activity.goal) + "))\n";
}

}  // namespace lithe::activity
