#include "lithe/activity/sexpr.h"

namespace lithe::activity {

namespace {

bool is_space(unsigned char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

std::string hex_byte(unsigned char c) {
  static constexpr char kDigits[] = "0123456789abcdef";
  return std::string("0x") + kDigits[c >> 4] + kDigits[c & 15];
}

}  // namespace

std::string_view SExpr::head() const {
  if (!is_list || items.empty() || items[0].is_list) return {};
  return items[0].token;
}

std::string describe(const SExpr& e) {
  if (!e.is_list) return "'" + e.token + "'";
  if (e.items.empty()) return "'()'";
  if (e.items[0].is_list) return "'((...) ...)'";
  return "'(" + e.items[0].token + (e.items.size() > 1 ? " ...)'" : ")'");
}

// Over the cognitive-complexity limit: the reader is one pass over the bytes, a branch per kind
// of byte sharing the line and column (docs/development.md).
// NOLINTNEXTLINE(readability-function-cognitive-complexity)
SExpr read_sexpr(std::string_view text, const std::string& file, const ReadLimits& limits) {
  if (text.size() > limits.max_bytes) {
    throw BddlError(file, {1, 1},
                    "expected a BDDL file of at most " + std::to_string(limits.max_bytes) +
                        " bytes, found " + std::to_string(text.size()) + " bytes");
  }
  std::vector<SExpr> open;  // lists being read, innermost last
  std::vector<SExpr> top;   // complete top-level expressions
  uint32_t line = 1, column = 1;
  size_t i = 0;
  auto after_top = [&](Location where, const std::string& found) {
    return BddlError(file, where,
                     "expected end of file after the expression at " +
                         std::to_string(top[0].where.line) + ":" +
                         std::to_string(top[0].where.column) + ", found " + found);
  };
  auto finish = [&](SExpr e) {
    if (open.empty()) {
      top.push_back(std::move(e));
    } else {
      open.back().items.push_back(std::move(e));
    }
  };
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    const Location here{line, column};
    if (c == '\n') {
      ++line;
      column = 1;
      ++i;
    } else if (is_space(c)) {
      ++column;
      ++i;
    } else if (c == ';') {
      // Upstream removes comments before anything else, so any byte may appear in one.
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (c == '(') {
      if (open.size() >= limits.max_depth) {
        throw BddlError(file, here,
                        "expected at most " + std::to_string(limits.max_depth) +
                            " nested parentheses, found more");
      }
      if (open.empty() && !top.empty()) throw after_top(here, "'('");
      SExpr list;
      list.is_list = true;
      list.where = here;
      open.push_back(std::move(list));
      ++column;
      ++i;
    } else if (c == ')') {
      if (open.empty()) {
        throw BddlError(file, here,
                        top.empty() ? "expected '(', found ')'"
                                    : "expected end of file, found ')' with no '(' to close");
      }
      SExpr done = std::move(open.back());
      open.pop_back();
      done.end = here;
      finish(std::move(done));
      ++column;
      ++i;
    } else {
      SExpr tok;
      tok.where = here;
      while (i < text.size()) {
        const auto t = static_cast<unsigned char>(text[i]);
        if (is_space(t) || t == '(' || t == ')' || t == ';') break;
        if (t < 0x21 || t > 0x7e) {
          throw BddlError(file, {line, column},
                          "expected printable ASCII text, found byte " + hex_byte(t));
        }
        tok.token += static_cast<char>(t >= 'A' && t <= 'Z' ? t - 'A' + 'a' : t);
        ++column;
        ++i;
      }
      if (open.empty()) {
        if (!top.empty()) throw after_top(here, describe(tok));
        throw BddlError(file, here, "expected '(', found " + describe(tok));
      }
      finish(std::move(tok));
    }
  }
  if (!open.empty()) {
    const Location at = open.back().where;
    throw BddlError(file, {line, column},
                    "expected ')' to close the '(' at " + std::to_string(at.line) + ":" +
                        std::to_string(at.column) + ", found end of file");
  }
  if (top.empty()) throw BddlError(file, {line, column}, "expected '(', found end of file");
  return std::move(top[0]);
}

}  // namespace lithe::activity
