#include "int8_linear.h"

#include <catch2/catch.hpp>
#include <random>
#include <vector>

using lithe::plugins::bert::int8::cpu_has_vnni;
using lithe::plugins::bert::int8::Kernel;
using lithe::plugins::bert::int8::multiply;
using lithe::plugins::bert::int8::PackedWeights;
using lithe::plugins::bert::int8::QuantizedLinear;

namespace {

struct Case {
  int64_t rows, out, in;
};

std::vector<int8_t> random_s8(size_t n, std::mt19937& rng) {
  std::uniform_int_distribution<int> d(-128, 127);
  std::vector<int8_t> v(n);
  for (auto& x : v) x = static_cast<int8_t>(d(rng));
  return v;
}

// x [rows, in] into the kernels' input layout: rows of in_padded, the padding zero.
std::vector<int8_t> padded(const std::vector<int8_t>& x, const Case& c, int64_t stride) {
  std::vector<int8_t> p(static_cast<size_t>(c.rows * stride), 0);
  for (int64_t r = 0; r < c.rows; ++r)
    std::copy_n(x.begin() + r * c.in, c.in, p.begin() + r * stride);
  return p;
}

// The kernel's output for the valid outputs, [rows, out].
std::vector<int32_t> product(const std::vector<int8_t>& x, const PackedWeights& w, const Case& c,
                             Kernel kernel) {
  const std::vector<int8_t> xp = padded(x, c, w.in_padded());
  std::vector<int32_t> acc(static_cast<size_t>(c.rows * w.out_padded()), -1);
  multiply(xp.data(), c.rows, w, acc.data(), kernel);
  std::vector<int32_t> y;
  for (int64_t r = 0; r < c.rows; ++r)
    for (int64_t o = 0; o < c.out; ++o)
      y.push_back(acc[static_cast<size_t>(r * w.out_padded() + o)]);
  return y;
}

std::vector<int32_t> naive(const std::vector<int8_t>& x, const std::vector<int8_t>& w,
                           const Case& c) {
  std::vector<int32_t> y;
  for (int64_t r = 0; r < c.rows; ++r)
    for (int64_t o = 0; o < c.out; ++o) {
      int64_t s = 0;
      for (int64_t k = 0; k < c.in; ++k) s += int64_t{x[r * c.in + k]} * w[o * c.in + k];
      y.push_back(static_cast<int32_t>(s));
    }
  return y;
}

// Shapes around the kernels' blocks (64 outputs, 4 inputs, 6 rows) and bert's own, and the
// extremes: every product -128 x -128 at the widest input the sums are exact for.
const std::vector<Case> kCases = {{1, 1, 1},     {3, 17, 5},     {6, 64, 4},   {7, 65, 31},
                                  {13, 130, 77}, {12, 192, 768}, {5, 70, 3072}};

}  // namespace

TEST_CASE("int8 kernels: the portable kernel equals a naive product exactly", "[encoder][bert]") {
  std::mt19937 rng(7);
  for (const Case& c : kCases) {
    INFO(c.rows << "x" << c.in << " by " << c.out);
    const auto x = random_s8(static_cast<size_t>(c.rows * c.in), rng);
    const auto w = random_s8(static_cast<size_t>(c.out * c.in), rng);
    const PackedWeights packed(w.data(), c.out, c.in);
    REQUIRE(product(x, packed, c, Kernel::Portable) == naive(x, w, c));
  }
}

TEST_CASE("int8 kernels: VNNI gives exactly the portable kernel's sums", "[encoder][bert]") {
  if (!cpu_has_vnni()) {  // Catch2 2 has no SKIP: a warning in the log, and nothing checked
    WARN("skipped: this CPU has no AVX-512 VNNI, so only the portable kernel runs here");
    return;
  }
  std::mt19937 rng(11);
  std::vector<Case> cases = kCases;
  cases.push_back({6, 64, 65535});  // the widest exact input, at the extremes below
  for (const Case& c : cases) {
    INFO(c.rows << "x" << c.in << " by " << c.out);
    auto x = random_s8(static_cast<size_t>(c.rows * c.in), rng);
    auto w = random_s8(static_cast<size_t>(c.out * c.in), rng);
    if (c.in == 65535) {
      std::fill(x.begin(), x.end(), int8_t{-128});
      std::fill(w.begin(), w.end(), int8_t{-128});
    }
    const PackedWeights packed(w.data(), c.out, c.in);
    const auto vnni = product(x, packed, c, Kernel::Vnni);
    REQUIRE(vnni == product(x, packed, c, Kernel::Portable));
    REQUIRE(vnni == naive(x, w, c));
  }
}

TEST_CASE("int8 linear: close to the float product, and a row never depends on the others",
          "[encoder][bert]") {
  std::mt19937 rng(3);
  std::normal_distribution<float> d(0.0f, 1.0f);
  QuantizedLinear::Matrix w(96, 200), x(9, 200);
  for (auto* m : {&w, &x})
    for (Eigen::Index i = 0; i < m->size(); ++i) m->data()[i] = d(rng);
  x.row(4).setZero();  // a row of zeros has scale 0
  Eigen::RowVectorXf b = Eigen::RowVectorXf::LinSpaced(96, -1.0f, 1.0f);
  const QuantizedLinear q(w, b);
  QuantizedLinear::Matrix y, one;
  QuantizedLinear::Scratch scratch;
  q.apply(x, y, scratch);
  const QuantizedLinear::Matrix exact = (x * w.transpose()).rowwise() + b;
  // Two 8-bit roundings of unit normals over 200 inputs: about 0.1 of a typical |y| of 14.
  CHECK((y - exact).cwiseAbs().maxCoeff() < 0.5f);
  CHECK(y.row(4) == b);
  for (Eigen::Index r = 0; r < x.rows(); ++r) {
    q.apply(x.row(r), one, scratch);
    REQUIRE(one == y.row(r));
  }
}
