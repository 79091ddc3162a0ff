#pragma once
// Summary statistics and significance tests for the benchmark's reported numbers: means, standard errors,
// Wilson intervals for success rates, one-sided Welch t-tests and Holm's correction. The t distribution
// is Boost.Math's (libboost-math-dev, header-only).
#include <string>
#include <vector>

namespace plga::results::stats {

/// Arithmetic mean; 0 for an empty sample.
double mean(const std::vector<double>& x);

/// Sample standard deviation (ddof = 1); 0 when there are fewer than 2 values.
double sample_std(const std::vector<double>& x);

/// Population standard deviation (ddof = 0, numpy's np.std default); 0 for an empty sample.
double population_std(const std::vector<double>& x);

/// The paper's standard error of the mean: population_std(x) / sqrt(n), i.e. np.std(x) / sqrt(n) with
/// numpy's default ddof = 0. 0 for an empty sample.
double standard_error(const std::vector<double>& x);

/// A closed interval [low, high].
struct Interval {
  double low;
  double high;
};

/// Wilson score interval for a binomial proportion successes / trials at normal quantile z (default: 95%).
/// trials == 0 gives {0, 1}; the bounds are clamped to [0, 1]. Throws std::invalid_argument unless
/// 0 <= successes <= trials.
Interval wilson(int successes, int trials, double z = 1.959963984540054);

/// Cumulative distribution function of Student's t with df > 0 degrees of freedom (df need not be an integer).
/// t = -inf gives 0, t = +inf gives 1; NaN for NaN arguments, df <= 0, or an evaluation that fails.
double student_t_cdf(double t, double df);

/// Result of a t-test. When testable is false, p is NaN and note says why.
struct TTest {
  double t;
  double df;
  double p;
  bool testable;
  std::string note;
};

/// One-sided Welch t-test of H1: mean(a) > mean(b), with sample variances and Welch–Satterthwaite degrees of
/// freedom. Not testable when either group has fewer than 2 values, both groups are constant, or the CDF
/// cannot be evaluated (the note says which).
TTest welch_greater(const std::vector<double>& a, const std::vector<double>& b);

/// Holm–Bonferroni adjusted p-values, in the input order: step-down, monotone, capped at 1. NaN entries stay
/// NaN and do not count towards the number of hypotheses.
std::vector<double> holm(const std::vector<double>& p);

}  // namespace plga::results::stats
