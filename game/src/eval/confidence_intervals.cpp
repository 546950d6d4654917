// Confidence intervals.
#include "game/eval/confidence_intervals.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "game/core/random.h"

namespace game {

Interval WilsonInterval(std::uint64_t successes, std::uint64_t n, double z) {
  if (n == 0) return {0.0, 1.0};
  const double count = static_cast<double>(n);
  const double p = static_cast<double>(successes) / count;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / count;
  const double centre = (p + z2 / (2.0 * count)) / denominator;
  const double half =
      z / denominator * std::sqrt(p * (1.0 - p) / count + z2 / (4.0 * count * count));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

namespace {

// The (1 - level) / 2 and (1 + level) / 2 quantiles of sorted, by nearest rank: the smallest
// value with at least that fraction of the values at or below it.
Interval Percentiles(std::vector<double>& resampled, double level) {
  if (resampled.empty()) return {};
  std::sort(resampled.begin(), resampled.end());
  const auto rank = [&](double fraction) {
    const double position = std::ceil(fraction * static_cast<double>(resampled.size()));
    const auto index = static_cast<std::size_t>(std::max(1.0, position)) - 1;
    return resampled[std::min(index, resampled.size() - 1)];
  };
  return {rank((1.0 - level) / 2.0), rank((1.0 + level) / 2.0)};
}

}  // namespace

Interval BootstrapMeanInterval(std::span<const double> values, std::uint64_t seed, int resamples,
                               double level) {
  if (values.empty() || resamples < 1) return {};
  Random random(seed);
  std::vector<double> means(static_cast<std::size_t>(resamples));
  const Random::Bounded index(values.size());
  for (double& mean : means) {
    double sum = 0.0;
    for (std::size_t i = 0; i < values.size(); ++i) sum += values[random.Below(index)];
    mean = sum / static_cast<double>(values.size());
  }
  return Percentiles(means, level);
}

Interval BootstrapPooledInterval(std::span<const double> values, std::span<const double> weights,
                                 std::uint64_t seed, int resamples, double level) {
  if (values.empty() || resamples < 1) return {};
  Random random(seed);
  std::vector<double> means;
  means.reserve(static_cast<std::size_t>(resamples));
  const Random::Bounded index(values.size());
  for (int r = 0; r < resamples; ++r) {
    double sum = 0.0, total = 0.0;
    for (std::size_t i = 0; i < values.size(); ++i) {
      const std::size_t k = random.Below(index);
      sum += weights[k] * values[k];
      total += weights[k];
    }
    if (total > 0.0) means.push_back(sum / total);
  }
  return Percentiles(means, level);
}

}  // namespace game
