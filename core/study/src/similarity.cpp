#include "lithe/study/similarity.h"

#include <cmath>
#include <string_view>

namespace lithe::study {

std::vector<std::vector<double>> cosine_similarity(Encoder& enc,
                                                   const std::vector<std::string>& texts) {
  std::vector<std::string_view> views(texts.begin(), texts.end());
  if (enc.needs_fit()) enc.fit(views.data(), views.size());
  const size_t d = enc.dim(), n = texts.size();
  std::vector<float> v(n * d);
  if (n > 0) enc.encode(views.data(), n, v.data());
  // Each text's squared norm once, not once per pair (same sums, same order: same numbers).
  auto dot = [&](size_t i, size_t j) {
    double s = 0;
    for (size_t k = 0; k < d; ++k) s += double(v[i * d + k]) * v[j * d + k];
    return s;
  };
  std::vector<double> norm2(n);
  for (size_t i = 0; i < n; ++i) norm2[i] = dot(i, i);
  std::vector<std::vector<double>> m(n, std::vector<double>(n));
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j)
      m[i][j] = norm2[i] > 0 && norm2[j] > 0 ? dot(i, j) / std::sqrt(norm2[i] * norm2[j]) : 0.0;
  return m;
}

}  // namespace lithe::study
