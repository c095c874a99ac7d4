// lithe SDK: the "did you mean" guess and the list of valid names that lithe's error messages
// carry, so a plugin that checks names of its own words them as the host does.
#ifndef LITHE_SDK_SUGGEST_H_
#define LITHE_SDK_SUGGEST_H_

#include <string>
#include <vector>

namespace lithe {

// The closest candidate to `word` if it is plausibly a typo of it (a small, case-insensitive
// edit distance, or containment: "simbo" -> "simbody"), else "".
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);
// The same as a clause for an error message: "; did you mean 'x'?", or "" when there is none.
std::string did_you_mean_clause(const std::string& word,
                                const std::vector<std::string>& candidates);
// "a, b, c" (or "none").
std::string join(const std::vector<std::string>& items, const std::string& sep = ", ");

}  // namespace lithe

#endif  // LITHE_SDK_SUGGEST_H_
