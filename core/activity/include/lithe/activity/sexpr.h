// BDDL's lexical level: s-expressions read exactly as upstream bddl 1.0.1 tokenizes them
// (`;` comments to end of line, the whole text lower-cased, tokens are '(' ')' or runs of
// characters that are neither whitespace nor parentheses), plus what upstream lacks: source
// locations, and limits that turn hostile input into errors instead of crashes or hangs.
//
// Not installed: C++20 like the rest of lithe (only the SDK headers keep to C++17).
#ifndef LITHE_ACTIVITY_SEXPR_H_
#define LITHE_ACTIVITY_SEXPR_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "lithe/activity/errors.h"

namespace lithe::activity {

// One token or one parenthesised list.
struct SExpr {
  bool is_list = false;
  std::string token;         // lower-cased token text (tokens only)
  Location where;            // the token's first character, or the list's '('
  Location end;              // lists: the closing ')'
  std::vector<SExpr> items;  // list elements (lists only)

  bool is_token() const { return !is_list; }
  bool is_token(std::string_view text) const { return !is_list && token == text; }
  // The list's first element if it is a token, else "".
  std::string_view head() const;
};

struct ReadLimits {
  size_t max_bytes = size_t{4} << 20;  // BEHAVIOR files are < 10 KB
  size_t max_depth = 256;              // nesting of parentheses; BEHAVIOR goals reach ~8
};

// Reads the single top-level s-expression of `text`. Anything else (no expression, a second
// one, unbalanced parentheses, bytes that are not printable ASCII outside comments, input
// over the limits) throws BddlError located in `file`.
SExpr read_sexpr(std::string_view text, const std::string& file, const ReadLimits& limits = {});

// How an element is quoted in messages: 'token', '(head ...)', '()'.
std::string describe(const SExpr& e);

}  // namespace lithe::activity

#endif  // LITHE_ACTIVITY_SEXPR_H_
