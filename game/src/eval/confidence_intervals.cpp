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
  std::sort(means.begin(), means.end());
  // Nearest rank: the smallest mean with at least that fraction of the means at or below it.
  const auto rank = [&](double fraction) {
    const double position = std::ceil(fraction * static_cast<double>(means.size()));
    const auto index = static_cast<std::size_t>(std::max(1.0, position)) - 1;
    return means[std::min(index, means.size() - 1)];
  };
  return {rank((1.0 - level) / 2.0), rank((1.0 + level) / 2.0)};
}

}  // namespace game
