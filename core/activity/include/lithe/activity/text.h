// Texts of an activity, in the style of the paper (Jiang et al. 2023):
//  - state (Fig. 1): one sentence per fact, "bowl_1 is inside cabinet_2. cabinet_1 is dusty.
//    countertop_1 is in reach of robot.";
//  - goal (Fig. 2): one sentence per top-level conjunct, upstream bddl's templates
//    (gen_natural_language_conditions) on one line: "For every cabinet, the following is NOT
//    true: the cabinet is dusty. For at least one cabinet, for every bowl, the bowl is inside
//    the cabinet, and the following is NOT true: cup_1 is inside the cabinet.";
//  - description: the initial state followed by the goal, what similarity studies embed.
// Objects appear under their display names ("cabinet_1", not "cabinet.n.01_1"), derived the
// same way in every activity; a bound variable is "the <name>" ("the cabinet").
#ifndef LITHE_ACTIVITY_TEXT_H_
#define LITHE_ACTIVITY_TEXT_H_

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "lithe/sdk/activity.h"

namespace lithe::activity {

// "cabinet.n.01_1" of category "cabinet.n.01" -> "cabinet_1": the category's lemma (the text
// before the first '.') followed by what the instance name adds to the category. Names that do
// not start with their category keep their own text with '.' replaced by '_'.
std::string display_name(std::string_view instance, std::string_view category);
// Fills every empty display_name. When two categories of the activity share a lemma
// (food.n.01, food.n.02), their objects keep the sense to stay apart ("food_n02_1"); any
// remaining clash gets the instance name with '.' replaced by '_'. Throws InvalidArgument if
// display names given by the activity are not unique.
void fill_display_names(ActivityData& activity);

// "is inside", "is on top of", "is toggled on", "is in reach of": the words between the
// subject and the object of a predicate.
std::string_view predicate_phrase(Predicate p);

// Fig. 1 state text: one sentence per fact, "<a> <phrase>[ <b>]." separated by single spaces,
// with a robot relation ending "... of robot.". names[i] is the text for index i as used by
// the facts (b = -1 for unary facts). Overwrites `out` and reuses its capacity: no allocation
// once it has grown.
void render_facts(const Fact* facts, size_t n, const std::vector<std::string>& names,
                  std::string& out);
inline std::string render_facts(const std::vector<Fact>& facts,
                                const std::vector<std::string>& names) {
  std::string out;
  render_facts(facts.data(), facts.size(), names, out);
  return out;
}

// One ground literal as a sentence: "rag_1 is not soaked.", "cabinet_1 is in the kitchen.",
// "the following is NOT true: the following is NOT true: cup_1 is open." for deeper nots.
std::string literal_sentence(const ActivityData& activity, const Literal& literal);

std::string init_text(const ActivityData& activity);  // every :init literal, in order
std::string goal_text(const ActivityData& activity);  // Fig. 2
// The activity's init_text and goal_text (each computed when empty), joined by a newline.
std::string description_text(const ActivityData& activity);

// BDDL spellings with instance names, as upstream prints them: "(inside bowl.n.01_1
// cabinet.n.01_1)", "(not (dusty cabinet.n.01_1))", "(inroom sink.n.01_1 kitchen)".
std::string literal_sexpr(const ActivityData& activity, const Literal& literal);
// The formula with bound variables by name, on one line.
std::string formula_sexpr(const ActivityData& activity, const Formula& formula);
// The body of (:objects ...): "bowl.n.01_1 bowl.n.01_2 - bowl.n.01 cabinet.n.01_1 - ...".
std::string objects_sexpr(const ActivityData& activity);
// The activity as a BDDL problem file of domain igibson, which parse_problem reads back as the
// same objects, rooms, init literals, goal and variables.
std::string problem_sexpr(const ActivityData& activity);

}  // namespace lithe::activity

#endif  // LITHE_ACTIVITY_TEXT_H_
