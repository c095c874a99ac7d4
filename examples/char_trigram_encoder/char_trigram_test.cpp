// The example's test: lithe's conformance suite, with no test framework.
#include <iostream>

#include <lithe/testing/conformance.h>

#include "char_trigram.h"

int main() {
  CharTrigramEncoder enc(lithe::Params::with_defaults(CharTrigramEncoder::info().params));
  auto report = lithe::testing::check_encoder(enc);
  std::cout << report.text() << "\n";
  return report.ok() ? 0 : 1;
}
