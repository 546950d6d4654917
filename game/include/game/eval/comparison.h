// How the episodes of two planners compare: paired outcomes, the sign test, the worst episode.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "game/eval/episode.h"

namespace game {

/// Which of two episodes on the same scene and seed went better: a success beats a failure; of
/// two successes the one that arrived sooner (equal times tie); two failures tie. +1 if a did
/// better, -1 if b did, 0 for a tie.
int CompareEpisodes(const EpisodeRecord& a, const EpisodeRecord& b);

/// Wins, losses and ties of a against b over paired episodes, and the exact two-sided sign test
/// of wins against losses (ties dropped): p = min(1, 2 P(X <= min(wins, losses))), X ~ B(n, 1/2),
/// n = wins + losses (W. J. Dixon and A. M. Mood, "The statistical sign test", JASA 41, 1946).
struct PairedComparison {
  std::size_t wins = 0, losses = 0, ties = 0;
  double pValue = 1.0;
};
double SignTestPValue(std::size_t wins, std::size_t losses);
PairedComparison ComparePlanners(std::span<const EpisodeRecord> episodes, const std::string& a,
                                 const std::string& b);

/// The worst of a planner's episodes, to look at first: a collision before a timeout before a
/// success; among collisions the most ticks in contact, then the deepest overlap; among timeouts
/// the longest path; among successes the latest arrival; then the first in episode order.
/// Returns an index into episodes, or nothing if the planner has none.
std::optional<std::size_t> WorstEpisode(std::span<const EpisodeRecord> episodes,
                                        const std::string& planner);

/// Quantile q of values by nearest rank (the smallest value with at least q of them at or below
/// it); values need not be sorted. None for no values.
std::optional<double> NearestRank(std::vector<double> values, double q);

}  // namespace game
