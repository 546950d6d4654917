// Confidence intervals for what benchmarks report: a rate (successes of n episodes) by the
// Wilson score interval, a mean by the percentile bootstrap from a seeded engine, so that a
// report made again is the same.
#pragma once

#include <cstdint>
#include <span>

namespace game {

/// A closed interval [lower, upper].
struct Interval {
  double lower = 0.0;
  double upper = 0.0;
};

/// The normal quantile of a two-sided 95 % interval.
inline constexpr double kZ95 = 1.959963984540054;

/// The Wilson score interval of a proportion, successes of n (E. B. Wilson, "Probable
/// inference, the law of succession, and statistical inference", JASA 22, 1927): centre
/// (p + z^2 / 2n) / (1 + z^2 / n), half-width z / (1 + z^2 / n) sqrt(p (1 - p) / n + z^2 / 4n^2).
/// n = 0 gives [0, 1].
Interval WilsonInterval(std::uint64_t successes, std::uint64_t n, double z = kZ95);

/// The percentile bootstrap interval of the mean (B. Efron, R. Tibshirani, "An Introduction to
/// the Bootstrap", 1993, ch. 13): `resamples` means of n values drawn with replacement by an
/// engine seeded with seed, and their (1 - level) / 2 and (1 + level) / 2 quantiles (the
/// order statistics at those fractions, nearest rank). No values give [0, 0].
Interval BootstrapMeanInterval(std::span<const double> values, std::uint64_t seed,
                               int resamples = 10000, double level = 0.95);

/// The same for a pooled mean, sum(w v) / sum(w) over pairs (values[i], weights[i]): each
/// resample draws n pairs, and one whose weights sum to zero has no mean and is left out (so are
/// the bounds, [0, 0], if every one is).
Interval BootstrapPooledInterval(std::span<const double> values, std::span<const double> weights,
                                 std::uint64_t seed, int resamples = 10000, double level = 0.95);

}  // namespace game
