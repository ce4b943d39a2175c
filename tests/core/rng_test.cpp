#include "core/rng.h"

#include <catch2/catch.hpp>

using namespace mjnav;

TEST_CASE("seeded draws repeat exactly and stay in range", "[core]") {
  Rng a(42), b(42);
  for (int k = 0; k < 1000; ++k) {
    double u = Uniform01(a);
    CHECK(u == Uniform01(b));
    CHECK(u >= 0.0);
    CHECK(u < 1.0);
    int n = UniformInt(a, 7);
    CHECK(n == UniformInt(b, 7));
    CHECK((n >= 0 && n < 7));
  }
  CHECK(ChildRng(1, 2)() == ChildRng(1, 2)());
  CHECK(ChildRng(1, 2)() != ChildRng(1, 3)());
  std::vector<int> v{1, 2, 3, 4, 5}, w = v;
  Rng c(7), d(7);
  Shuffle(v, c);
  Shuffle(w, d);
  CHECK(v == w);
}
