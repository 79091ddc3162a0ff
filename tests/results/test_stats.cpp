// The statistics behind the reported tables, checked against closed forms, textbook quantiles and reference
// values computed independently in pure Python (Simpson's rule on the t density, exact binomial sums).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "results/stats.hpp"

namespace stats = plga::results::stats;
using Catch::Detail::Approx;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kPi = std::acos(-1.0);

}  // namespace

TEST_CASE("mean and standard deviations", "[stats]") {
  const std::vector<double> x{0.2, 0.4, 0.9, 0.5};
  CHECK(stats::mean(x) == Approx(0.5));
  CHECK(stats::sample_std(x) == Approx(0.2943920288775949));
  CHECK(stats::population_std(x) == Approx(0.25495097567963926));
  // np.std(x) / sqrt(4), numpy's default ddof = 0
  CHECK(stats::standard_error(x) == Approx(0.12747548783981963));
}

TEST_CASE("mean and standard deviations of tiny samples", "[stats]") {
  const std::vector<double> empty;
  CHECK(stats::mean(empty) == 0.0);
  CHECK(stats::sample_std(empty) == 0.0);
  CHECK(stats::population_std(empty) == 0.0);
  CHECK(stats::standard_error(empty) == 0.0);

  const std::vector<double> one{0.7};
  CHECK(stats::mean(one) == Approx(0.7));
  CHECK(stats::sample_std(one) == 0.0);
  CHECK(stats::population_std(one) == 0.0);
  CHECK(stats::standard_error(one) == 0.0);

  // 0.1 is inexact in binary, yet a constant sample must have exactly zero spread
  const std::vector<double> constant{0.1, 0.1, 0.1, 0.1, 0.1};
  CHECK(stats::sample_std(constant) == 0.0);
  CHECK(stats::population_std(constant) == 0.0);
}

TEST_CASE("wilson score interval", "[stats]") {
  SECTION("8 of 10") {
    const stats::Interval i = stats::wilson(8, 10);
    CHECK(i.low == Approx(0.4901624715366418));
    CHECK(i.high == Approx(0.9433178485456248));
    CHECK(i.low == Approx(0.4902).margin(5e-5));
    CHECK(i.high == Approx(0.9433).margin(5e-5));
  }
  SECTION("0 of 5") {
    const stats::Interval i = stats::wilson(0, 5);
    CHECK(i.low == 0.0);
    CHECK(i.high == Approx(0.43448246478317476));
  }
  SECTION("5 of 5") {
    const stats::Interval i = stats::wilson(5, 5);
    CHECK(i.low == Approx(0.5655175352168251));
    CHECK(i.high == 1.0);
  }
  SECTION("1 of 1 and 37 of 50") {
    CHECK(stats::wilson(1, 1).low == Approx(0.20654931437723745));
    CHECK(stats::wilson(1, 1).high == 1.0);
    CHECK(stats::wilson(37, 50).low == Approx(0.6044684273515117));
    CHECK(stats::wilson(37, 50).high == Approx(0.8412847250644762));
  }
  SECTION("no trials") {
    const stats::Interval i = stats::wilson(0, 0);
    CHECK(i.low == 0.0);
    CHECK(i.high == 1.0);
  }
  SECTION("a wider z widens the interval") {
    CHECK(stats::wilson(8, 10, 2.5758293035489).low < stats::wilson(8, 10).low);
    CHECK(stats::wilson(8, 10, 2.5758293035489).high > stats::wilson(8, 10).high);
  }
  SECTION("invalid counts") {
    CHECK_THROWS_AS(stats::wilson(6, 5), std::invalid_argument);
    CHECK_THROWS_AS(stats::wilson(-1, 5), std::invalid_argument);
    CHECK_THROWS_AS(stats::wilson(0, -1), std::invalid_argument);
  }
}

TEST_CASE("student t cdf", "[stats]") {
  SECTION("closed forms for df = 1 and df = 2") {
    for (const double t : {-50.0, -3.0, -1.0, -0.2, 0.0, 0.4, 1.3, 7.0, 1e3}) {
      CHECK(stats::student_t_cdf(t, 1) == Approx(0.5 + std::atan(t) / kPi).epsilon(1e-12));
      CHECK(stats::student_t_cdf(t, 2) == Approx(0.5 + t / (2 * std::sqrt(2 + t * t))).epsilon(1e-12));
    }
  }
  SECTION("textbook quantiles") {
    CHECK(stats::student_t_cdf(2.015048, 5) == Approx(0.95).margin(1e-6));
    CHECK(stats::student_t_cdf(1.812461, 10) == Approx(0.95).margin(1e-6));
    CHECK(stats::student_t_cdf(2.228139, 10) == Approx(0.975).margin(1e-6));
    CHECK(stats::student_t_cdf(-2.228139, 10) == Approx(0.025).margin(1e-6));
  }
  SECTION("Simpson's rule references, including non-integer df") {
    CHECK(stats::student_t_cdf(2.015048, 5) == Approx(0.9499999761825508).epsilon(1e-10));
    CHECK(stats::student_t_cdf(0.5, 3.7) == Approx(0.6773321833400355).epsilon(1e-10));
    CHECK(stats::student_t_cdf(-1.25, 7.3) == Approx(0.12494084065691119).epsilon(1e-10));
    CHECK(stats::student_t_cdf(3.0, 2.5) == Approx(0.9637119522254849).epsilon(1e-10));
    CHECK(stats::student_t_cdf(-4.0, 12.0) == Approx(0.0008808481221982412).epsilon(1e-9));
    CHECK(stats::student_t_cdf(1.0, 30.0) == Approx(0.8373456922869857).epsilon(1e-10));
    CHECK(stats::student_t_cdf(0.0, 4.2) == Approx(0.5).epsilon(1e-14));
  }
  SECTION("far tails keep relative precision") {
    // upper tails P(T > t) from the closed form for df = 3 and Simpson's rule for df = 6.5
    CHECK(stats::student_t_cdf(-8.0, 3.0) == Approx(0.002038288793892673).epsilon(1e-10));
    CHECK(stats::student_t_cdf(-20.0, 6.5) == Approx(2.2029699262880256e-07).epsilon(1e-8));
    CHECK(stats::student_t_cdf(-1e6, 1.0) == Approx(3.1830988617143063e-07).epsilon(1e-10));
  }
  SECTION("symmetry") {
    for (const double df : {1.0, 2.5, 4.0, 17.3, 200.0}) {
      for (const double t : {0.1, 0.9, 2.0, 6.0}) {
        CHECK(stats::student_t_cdf(t, df) + stats::student_t_cdf(-t, df) == Approx(1.0).epsilon(1e-14));
      }
    }
  }
  SECTION("large df approaches the normal") {
    CHECK(stats::student_t_cdf(1.959963984540054, 1e7) == Approx(0.975).margin(1e-6));
  }
  SECTION("infinities and invalid arguments") {
    CHECK(stats::student_t_cdf(kInf, 3.0) == 1.0);
    CHECK(stats::student_t_cdf(-kInf, 3.0) == 0.0);
    CHECK(stats::student_t_cdf(kInf, 0.7) == 1.0);
    CHECK(std::isnan(stats::student_t_cdf(kNaN, 3.0)));
    CHECK(std::isnan(stats::student_t_cdf(1.0, 0.0)));
    CHECK(std::isnan(stats::student_t_cdf(1.0, -2.0)));
    CHECK(std::isnan(stats::student_t_cdf(1.0, kNaN)));
  }
}

TEST_CASE("one-sided welch t-test", "[stats]") {
  SECTION("hand-checked example") {
    // means 0.8 and 0.2, both sample variances 0.08 / 2 = 0.04, so se^2 = 0.04/3 + 0.04/3 = 0.08/3;
    // t = 0.6 / sqrt(0.08/3) = 3.6742; df = (0.08/3)^2 / (2 * (0.04/3)^2 / 2) = 4;
    // p = P(T_4 > 3.6742) = 0.0106558 (the df = 4 closed form and Simpson's rule agree)
    const stats::TTest r = stats::welch_greater({0.8, 1.0, 0.6}, {0.2, 0.0, 0.4});
    CHECK(r.testable);
    CHECK(r.note.empty());
    CHECK(r.t == Approx(3.674234614174766));
    CHECK(r.df == Approx(4.0));
    CHECK(r.p == Approx(0.010655820564378415).epsilon(1e-10));
  }
  SECTION("the reversed hypothesis gives the complementary p") {
    const stats::TTest r = stats::welch_greater({0.2, 0.0, 0.4}, {0.8, 1.0, 0.6});
    CHECK(r.testable);
    CHECK(r.t == Approx(-3.674234614174766));
    CHECK(r.p == Approx(0.989344179435617).epsilon(1e-10));
  }
  SECTION("unequal sizes and variances give non-integer df") {
    const stats::TTest r = stats::welch_greater({0.55, 0.61, 0.72, 0.48, 0.66, 0.59}, {0.50, 0.41, 0.63, 0.30});
    CHECK(r.testable);
    CHECK(r.t == Approx(1.8209176713054123));
    CHECK(r.df == Approx(4.455592818637355));
    CHECK(r.p == Approx(0.06768141398971593).epsilon(1e-9));
  }
  SECTION("one constant group is still testable") {
    // df comes from the varying group alone: n - 1 = 3
    const stats::TTest r = stats::welch_greater({0.9, 0.7, 0.8, 1.0}, {0.5, 0.5, 0.5});
    CHECK(r.testable);
    CHECK(r.t == Approx(5.422176684690385));
    CHECK(r.df == Approx(3.0));
    CHECK(r.p == Approx(0.0061537759107430645).epsilon(1e-10));
  }
  SECTION("fewer than 2 values in a group") {
    for (const auto& [a, b] : std::vector<std::pair<std::vector<double>, std::vector<double>>>{
             {{0.9}, {0.1, 0.2}}, {{0.1, 0.2}, {0.9}}, {{}, {0.1, 0.2, 0.3}}, {{}, {}}}) {
      const stats::TTest r = stats::welch_greater(a, b);
      CHECK_FALSE(r.testable);
      CHECK(std::isnan(r.p));
      CHECK(r.note == "needs at least 2 values per group");
    }
  }
  SECTION("both groups constant") {
    for (const auto& [a, b] : std::vector<std::pair<std::vector<double>, std::vector<double>>>{
             {{1.0, 1.0, 1.0}, {0.0, 0.0}}, {{0.1, 0.1, 0.1}, {0.1, 0.1, 0.1}}}) {
      const stats::TTest r = stats::welch_greater(a, b);
      CHECK_FALSE(r.testable);
      CHECK(std::isnan(r.p));
      CHECK(std::isnan(r.t));
      CHECK(r.note == "both groups are constant");
    }
  }
}

TEST_CASE("holm-bonferroni adjustment", "[stats]") {
  SECTION("textbook example, in input order") {
    const std::vector<double> adj = stats::holm({0.01, 0.04, 0.03, 0.005});
    REQUIRE(adj.size() == 4);
    CHECK(adj[0] == Approx(0.03));
    CHECK(adj[1] == Approx(0.06));
    CHECK(adj[2] == Approx(0.06));
    CHECK(adj[3] == Approx(0.02));
  }
  SECTION("capped at 1") {
    // 0.01 * 3, then min(1, 0.6 * 2), then the running max holds 1 over 0.7 * 1
    const std::vector<double> adj = stats::holm({0.7, 0.01, 0.6});
    REQUIRE(adj.size() == 3);
    CHECK(adj[0] == 1.0);
    CHECK(adj[1] == Approx(0.03));
    CHECK(adj[2] == 1.0);
  }
  SECTION("NaN entries stay NaN and are not counted") {
    const std::vector<double> adj = stats::holm({0.01, kNaN, 0.04, 0.03, kNaN, 0.005});
    REQUIRE(adj.size() == 6);
    CHECK(adj[0] == Approx(0.03));
    CHECK(std::isnan(adj[1]));
    CHECK(adj[2] == Approx(0.06));
    CHECK(adj[3] == Approx(0.06));
    CHECK(std::isnan(adj[4]));
    CHECK(adj[5] == Approx(0.02));
  }
  SECTION("ties, a single value and empty input") {
    const std::vector<double> tied = stats::holm({0.02, 0.02});
    REQUIRE(tied.size() == 2);
    CHECK(tied[0] == Approx(0.04));
    CHECK(tied[1] == Approx(0.04));
    CHECK(stats::holm({0.2}) == std::vector<double>{0.2});
    CHECK(stats::holm({}).empty());
    const std::vector<double> all_nan = stats::holm({kNaN, kNaN});
    REQUIRE(all_nan.size() == 2);
    CHECK(std::isnan(all_nan[0]));
    CHECK(std::isnan(all_nan[1]));
  }
}
