// Progress against the geodesic: where a scene has static geometry, the shortest way from the
// start to the goal is round it, not the straight line. `spl_geodesic` is SPL (Anderson et al.
// 2018, "On evaluation of embodied navigation agents": success times l / max(p, l)) with l that
// way's length, and `path_length_ratio` the path driven over l, for successes. Both are empty
// in a scene with nothing static, where `spl` (the straight line) is the same thing.
#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <string>

#include "engine/decimal.h"
#include "game/eval/episode.h"
#include "game/planners/global_planner.h"
#include "game/scenario/scenario.h"
#include "game/world/navigation.h"

namespace game {

namespace {

// The cell of the grid the geodesic is measured on, m (coarser where the scene would need more
// cells than a planning grid may have).
constexpr double kGeodesicCell = 0.02;

// The geodesic's length less the goal's tolerance (as `spl`'s straight line), measured as Lazy
// Theta* finds it on the static geometry grown by the robot's radius alone: any-angle, and no
// longer than the true geodesic by more than the grid's cells round each corner. None without
// static geometry or without a way.
std::optional<double> GeodesicLength(const Scenario& scenario) {
  const std::vector<StaticShape> shapes = StaticShapes(scenario);
  if (shapes.empty()) return std::nullopt;
  NavigationConfig config;
  config.planner = NavigationConfig::Planner::ThetaStar;
  config.inflation = 0.0;
  config.marginCost = 0.0;
  const engine::Vec2 start = scenario.robot.start.Position(), goal = scenario.goal.position;
  const double radius = scenario.robot.radius;
  // A coarser grid where the finest would have too many cells.
  config.resolution = kGeodesicCell;
  while (NavigationCells(scenario, config, radius, start, goal) >
         static_cast<double>(kMaxNavigationCells))
    config.resolution *= 2.0;
  Navigator navigator(scenario, config, radius, start, goal);
  if (!navigator.Plan(start)) return std::nullopt;
  return std::max(0.0, PolylineLength(navigator.Path()) - scenario.goal.tolerance);
}

// GeodesicLength, measured once per scene for all its episodes and both metrics: the scene is
// known by its text, its robot's start, goal and radius (what a generator or a caller changes
// without a new text).
std::optional<double> SceneGeodesic(const Scenario& scenario) {
  static std::mutex mutex;
  static std::map<std::string, std::optional<double>> lengths;
  const engine::Vec2 start = scenario.robot.start.Position(), goal = scenario.goal.position;
  std::string key = scenario.sourceText;
  for (const double v :
       {start.x, start.y, goal.x, goal.y, scenario.goal.tolerance, scenario.robot.radius}) {
    key.append("\n").append(engine::ShortestDecimal(v));
  }
  {
    const std::lock_guard lock(mutex);
    if (const auto it = lengths.find(key); it != lengths.end()) return it->second;
  }
  const std::optional<double> length = GeodesicLength(scenario);
  const std::lock_guard lock(mutex);
  return lengths.emplace(std::move(key), length).first->second;
}

class GeodesicMeasure final : public EpisodeMeasure {
 public:
  enum class Quantity { Spl, Ratio };
  GeodesicMeasure(const Scenario& scenario, Quantity quantity)
      : m_geodesic(SceneGeodesic(scenario)), m_quantity(quantity) {}
  void Observe(const EpisodeTick&) override {}
  std::optional<double> Value(const RunMetrics& m) const override {
    if (!m_geodesic) return std::nullopt;
    const double l = *m_geodesic;
    const bool success = m.Result() == Outcome::Success;
    if (m_quantity == Quantity::Ratio) {
      if (!success || l <= 0.0) return std::nullopt;
      return m.pathLength / l;
    }
    const double longer = std::max(m.pathLength, l);
    return !success ? 0.0 : longer > 0.0 ? l / longer : 1.0;
  }

 private:
  std::optional<double> m_geodesic;
  Quantity m_quantity;
};

[[maybe_unused]] const bool kSplGeodesic = RegisterEpisodeMetric({
    .key = "spl_geodesic",
    .kind = MetricColumn::Kind::Real,
    .summary = Summary::Mean,
    .table = ReportTable::Progress,
    .heading = "SPL (geodesic)",
    .digits = 3,
    .make =
        [](const Scenario& scenario) {
          return std::make_unique<GeodesicMeasure>(scenario, GeodesicMeasure::Quantity::Spl);
        },
});
[[maybe_unused]] const bool kPathRatio = RegisterEpisodeMetric({
    .key = "path_length_ratio",
    .kind = MetricColumn::Kind::Real,
    .summary = Summary::Mean,
    .table = ReportTable::Progress,
    .heading = "Path / geodesic",
    .digits = 3,
    .make =
        [](const Scenario& scenario) {
          return std::make_unique<GeodesicMeasure>(scenario, GeodesicMeasure::Quantity::Ratio);
        },
});

}  // namespace

}  // namespace game
