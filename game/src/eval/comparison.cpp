// Paired comparisons of planners and the episodes to look at first.
#include "game/eval/comparison.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace game {

int CompareEpisodes(const EpisodeRecord& a, const EpisodeRecord& b) {
  const bool sa = a.outcome == Outcome::Success, sb = b.outcome == Outcome::Success;
  if (sa != sb) return sa ? 1 : -1;
  if (!sa) return 0;
  const double ta = *a[Metric::TimeToGoal], tb = *b[Metric::TimeToGoal];
  return ta < tb ? 1 : ta > tb ? -1 : 0;
}

double SignTestPValue(std::size_t wins, std::size_t losses) {
  const std::size_t n = wins + losses;
  if (n == 0) return 1.0;
  // Each term C(n, i) / 2^n in logarithms, so that thousands of episodes do not overflow.
  const double logHalfN = static_cast<double>(n) * std::log(0.5);
  const auto logChoose = [&](std::size_t i) {
    return std::lgamma(static_cast<double>(n) + 1.0) - std::lgamma(static_cast<double>(i) + 1.0) -
           std::lgamma(static_cast<double>(n - i) + 1.0);
  };
  double tail = 0.0;
  for (std::size_t i = 0; i <= std::min(wins, losses); ++i) {
    tail += std::exp(logChoose(i) + logHalfN);
  }
  return std::min(1.0, 2.0 * tail);
}

PairedComparison ComparePlanners(std::span<const EpisodeRecord> episodes, const std::string& a,
                                 const std::string& b) {
  // Pairs by scene and seed; the episode list puts a scene's seeds and planners together, but any
  // order (a merge of shards) pairs the same.
  std::map<std::pair<std::string, std::uint64_t>, const EpisodeRecord*> ofB;
  for (const EpisodeRecord& e : episodes) {
    if (e.planner == b) ofB[{e.scene, e.seed}] = &e;
  }
  PairedComparison result;
  for (const EpisodeRecord& e : episodes) {
    if (e.planner != a) continue;
    const auto other = ofB.find({e.scene, e.seed});
    if (other == ofB.end()) continue;
    const int better = CompareEpisodes(e, *other->second);
    (better > 0 ? result.wins : better < 0 ? result.losses : result.ties)++;
  }
  result.pValue = SignTestPValue(result.wins, result.losses);
  return result;
}

std::optional<std::size_t> WorstEpisode(std::span<const EpisodeRecord> episodes,
                                        const std::string& planner) {
  // A key that is larger for a worse episode, compared in order.
  const auto badness = [](const EpisodeRecord& e) -> std::tuple<int, double, double> {
    switch (e.outcome) {
      case Outcome::Collision:
        return {2, e[Metric::CollisionTicks].value_or(0.0), -e[Metric::MinClearance].value_or(0.0)};
      case Outcome::Timeout:
        return {1, e[Metric::PathLength].value_or(0.0), 0.0};
      case Outcome::NoPath:  // the scene's fault, not the planner's: no worse than a timeout
        return {1, 0.0, 0.0};
      case Outcome::Success:
        break;
    }
    return {0, e[Metric::TimeToGoal].value_or(0.0), 0.0};
  };
  std::optional<std::size_t> worst;
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    if (episodes[i].planner != planner) continue;
    if (!worst || badness(episodes[i]) > badness(episodes[*worst])) worst = i;
  }
  return worst;
}

std::optional<double> NearestRank(std::vector<double> values, double q) {
  if (values.empty()) return std::nullopt;
  const auto n = static_cast<double>(values.size());
  const auto rank = static_cast<std::size_t>(std::max(1.0, std::ceil(q * n)));
  const auto at = values.begin() + static_cast<std::ptrdiff_t>(std::min(rank, values.size()) - 1);
  std::nth_element(values.begin(), at, values.end());
  return *at;
}

}  // namespace game
