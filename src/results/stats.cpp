#include "results/stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <boost/math/distributions/students_t.hpp>

namespace plga::results::stats {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Sum of squared deviations from the mean.
double squared_deviations(const std::vector<double>& x) {
  // a constant sample must give exactly 0: the rounded mean would otherwise leave a tiny residue, and
  // welch_greater relies on an exact zero to detect constant groups
  if (std::all_of(x.begin(), x.end(), [&](double v) { return v == x.front(); })) return 0.0;
  const double m = mean(x);
  double ss = 0.0;
  for (const double v : x) ss += (v - m) * (v - m);
  return ss;
}

/// Sample variance (ddof = 1); 0 for fewer than 2 values.
double sample_variance(const std::vector<double>& x) {
  if (x.size() < 2) return 0.0;
  return squared_deviations(x) / static_cast<double>(x.size() - 1);
}

// Boost.Math's errors as exceptions, caught below: a series that does not converge is no p value
using Policy = boost::math::policies::policy<>;

}  // namespace

double mean(const std::vector<double>& x) {
  if (x.empty()) return 0.0;
  return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

double sample_std(const std::vector<double>& x) { return std::sqrt(sample_variance(x)); }

double population_std(const std::vector<double>& x) {
  if (x.empty()) return 0.0;
  return std::sqrt(squared_deviations(x) / static_cast<double>(x.size()));
}

double standard_error(const std::vector<double>& x) {
  if (x.empty()) return 0.0;
  return population_std(x) / std::sqrt(static_cast<double>(x.size()));
}

Interval wilson(int successes, int trials, double z) {
  if (trials < 0 || successes < 0 || successes > trials) {
    throw std::invalid_argument("wilson: need 0 <= successes <= trials");
  }
  if (trials == 0) return {0.0, 1.0};
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double denom = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denom;
  const double half = z / denom * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  Interval out{std::clamp(centre - half, 0.0, 1.0), std::clamp(centre + half, 0.0, 1.0)};
  // at the extremes the bound is exactly 0 or 1 in exact arithmetic; rounding would leave ~1e-17
  if (successes == 0) out.low = 0.0;
  if (successes == trials) out.high = 1.0;
  return out;
}

double student_t_cdf(double t, double df) {
  if (std::isnan(t) || std::isnan(df) || df <= 0.0) return kNaN;
  if (std::isinf(t)) return t > 0.0 ? 1.0 : 0.0;
  try {
    return boost::math::cdf(boost::math::students_t_distribution<double, Policy>(df), t);
  } catch (const std::exception&) {
    return kNaN;
  }
}

TTest welch_greater(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() < 2 || b.size() < 2) return {kNaN, kNaN, kNaN, false, "needs at least 2 values per group"};
  const double na = static_cast<double>(a.size());
  const double nb = static_cast<double>(b.size());
  const double sa = sample_variance(a) / na;
  const double sb = sample_variance(b) / nb;
  const double se2 = sa + sb;
  if (se2 == 0.0) return {kNaN, kNaN, kNaN, false, "both groups are constant"};
  const double t = (mean(a) - mean(b)) / std::sqrt(se2);
  const double df = se2 * se2 / (sa * sa / (na - 1.0) + sb * sb / (nb - 1.0));
  // upper tail by symmetry, so small p-values are not lost to 1 - (value near 1)
  const double p = student_t_cdf(-t, df);
  if (std::isnan(p))
    return {t, df, kNaN, false,
            "the t distribution's CDF did not converge (t " + std::to_string(t) + ", df " + std::to_string(df) + ")"};
  return {t, df, p, true, ""};
}

std::vector<double> holm(const std::vector<double>& p) {
  std::vector<double> adjusted(p.size(), kNaN);
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!std::isnan(p[i])) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return p[i] < p[j]; });
  const double m = static_cast<double>(order.size());
  double running = 0.0;
  for (std::size_t rank = 0; rank < order.size(); ++rank) {
    // the running max keeps adjusted values in the same order as the raw ones (step-down monotonicity)
    running = std::max(running, std::min(1.0, (m - static_cast<double>(rank)) * p[order[rank]]));
    adjusted[order[rank]] = running;
  }
  return adjusted;
}

}  // namespace plga::results::stats
