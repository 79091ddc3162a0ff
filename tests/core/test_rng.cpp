#include <catch2/catch.hpp>

#include <set>

#include "core/rng.hpp"

using plga::Rng;

TEST_CASE("the same seed gives the same sequence") {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next();
    REQUIRE(x == b.next());
    differs |= x != c.next();
  }
  REQUIRE(differs);
}

TEST_CASE("the first values of seed 0 are pinned") {
  // changing the generator changes every scene: this pins it
  Rng r(0);
  REQUIRE(r.next() == 0x99ec5f36cb75f2b4ULL);
}

TEST_CASE("uniform and index stay in range and cover it") {
  Rng r(7);
  std::set<std::size_t> seen;
  for (int i = 0; i < 2000; ++i) {
    const double u = r.uniform(-0.5, 0.25);
    REQUIRE(u >= -0.5);
    REQUIRE(u < 0.25);
    const auto k = r.index(5);
    REQUIRE(k < 5);
    seen.insert(k);
  }
  REQUIRE(seen.size() == 5);
}

TEST_CASE("forks depend on the seed and label, not on the parent's position") {
  Rng parent(9);
  const Rng before = parent.fork("demos");
  parent.next();
  parent.next();
  Rng after = parent.fork("demos");
  Rng copy = before;
  REQUIRE(copy.next() == after.next());
  REQUIRE(Rng(9).fork("demos").next() != Rng(9).fork("test").next());
  REQUIRE(Rng(9).fork(1).next() != Rng(9).fork(2).next());
}
