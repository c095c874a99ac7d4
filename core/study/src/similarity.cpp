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
  std::vector<std::vector<double>> m(n, std::vector<double>(n));
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      double dot = 0, ni = 0, nj = 0;
      for (size_t k = 0; k < d; ++k) {
        dot += double(v[i * d + k]) * v[j * d + k];
        ni += double(v[i * d + k]) * v[i * d + k];
        nj += double(v[j * d + k]) * v[j * d + k];
      }
      m[i][j] = ni > 0 && nj > 0 ? dot / std::sqrt(ni * nj) : 0.0;
    }
  return m;
}

}  // namespace lithe::study
