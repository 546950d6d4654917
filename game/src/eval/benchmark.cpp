// Episodes of the benchmark: what each measures, how it is stored and compared.
#include "game/eval/benchmark.h"

#include <time.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>
#include <tuple>

#include "engine/csv.h"
#include "engine/decimal.h"
#include "engine/input_error.h"

namespace game {

void Fingerprint::Add(std::string_view text) {
  // FNV-1a over the bytes, then a separator no text holds, so ("ab", "c") != ("a", "bc").
  for (const char c : text) {
    m_hash ^= static_cast<unsigned char>(c);
    m_hash *= 0x100000001b3ULL;
  }
  m_hash ^= 0xff;
  m_hash *= 0x100000001b3ULL;
}

std::string Fingerprint::Hex() const {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(m_hash));
  return text;
}

std::vector<Episode> EpisodeList(std::size_t scenes, std::size_t planners, std::uint64_t seedBase,
                                 std::uint64_t seeds) {
  std::vector<Episode> episodes;
  episodes.reserve(scenes * planners * seeds);
  for (std::size_t scene = 0; scene < scenes; ++scene) {
    for (std::uint64_t s = 0; s < seeds; ++s) {
      for (std::size_t planner = 0; planner < planners; ++planner) {
        episodes.push_back({episodes.size(), scene, planner, seedBase + s});
      }
    }
  }
  return episodes;
}

const std::vector<MetricColumn>& MetricColumns() {
  using K = MetricColumn::Kind;
  static const std::vector<MetricColumn> columns = {
      {Metric::Reached, "reached", "Reached", K::Flag, false},
      {Metric::TimeToGoal, "time_to_goal_s", "Time to goal (s)", K::Real, false},
      {Metric::PathLength, "path_length_m", "Path length (m)", K::Real, false},
      {Metric::StraightLine, "straight_line_m", "Straight line (m)", K::Real, false},
      {Metric::Spl, "spl", "SPL", K::Real, false},
      {Metric::MinClearance, "min_clearance_m", "Min. clearance (m)", K::Real, false},
      {Metric::MinClearanceSwept, "min_clearance_swept_m", "Min. clearance, swept (m)", K::Real,
       false},
      {Metric::CollisionTicks, "collision_ticks", "Contact ticks", K::Count, false},
      {Metric::CollisionEvents, "collision_events", "Contact events", K::Count, false},
      {Metric::SweptContactEvents, "swept_contact_events", "Contacts between ticks", K::Count,
       false},
      {Metric::Discomfort, "discomfort_frequency", "Discomfort frequency", K::Real, false},
      {Metric::AngularAcceleration, "angular_acceleration_radps2", "Mean abs. ang. accel. (rad/s²)",
       K::Real, false},
      {Metric::Jerk, "jerk_mps3", "Mean abs. jerk (m/s³)", K::Real, false},
      {Metric::Ticks, "ticks", "Ticks", K::Count, false},
      {Metric::Optimisations, "optimisations", "Optimisations", K::Count, false},
      {Metric::ExecTime, "exec_time_s", "Execution time (s)", K::Real, true},
      {Metric::PlannerCpuMean, "planner_cpu_mean_s", "Planner CPU per tick, mean (s)", K::Real,
       true},
      {Metric::PlannerCpuP50, "planner_cpu_p50_s", "Planner CPU per tick, p50 (s)", K::Real, true},
      {Metric::PlannerCpuP99, "planner_cpu_p99_s", "Planner CPU per tick, p99 (s)", K::Real, true},
      {Metric::PlannerCpuMax, "planner_cpu_max_s", "Planner CPU per tick, max (s)", K::Real, true},
  };
  return columns;
}

EpisodeMeter::EpisodeMeter(const Scenario& scenario, EpisodeOptions options)
    : m_scenario(&scenario), m_options(options) {
  for (std::size_t k = 0; k < scenario.obstacles.size(); ++k) {
    if (scenario.obstacles[k].agent) m_agents.push_back(k);
  }
}

void EpisodeMeter::Observe(const std::vector<engine::Pose2>& obstacles, engine::Pose2 robot,
                           bool driven, const Twist& applied, double) {
  if (!driven) return;
  ++m_driven;
  m_v.push_back(applied.v);
  m_omega.push_back(applied.omega);
  double nearest = INFINITY;
  for (const std::size_t k : m_agents) {
    nearest =
        std::min(nearest, engine::Distance(robot.Position(), obstacles[k].Position()) -
                              m_scenario->robot.radius - m_scenario->obstacles[k].agent->radius);
  }
  if (nearest < m_options.discomfortDistance) ++m_uncomfortable;
}

std::optional<Shard> ParseShard(std::string_view text) {
  const auto slash = text.find('/');
  if (slash == std::string_view::npos) return std::nullopt;
  const auto number = [](std::string_view part) -> std::optional<std::uint64_t> {
    std::uint64_t value = 0;
    const auto [ptr, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (part.empty() || error != std::errc() || ptr != part.data() + part.size()) {
      return std::nullopt;
    }
    return value;
  };
  const auto k = number(text.substr(0, slash)), n = number(text.substr(slash + 1));
  if (!k || !n || *k < 1 || *k > *n || *n > kMaxShards) return std::nullopt;
  return Shard{*k, *n};
}

std::optional<double> NearestRank(std::vector<double> values, double q) {
  if (values.empty()) return std::nullopt;
  const auto n = static_cast<double>(values.size());
  const auto rank = static_cast<std::size_t>(std::max(1.0, std::ceil(q * n)));
  const auto at = values.begin() + static_cast<std::ptrdiff_t>(std::min(rank, values.size()) - 1);
  std::nth_element(values.begin(), at, values.end());
  return *at;
}

EpisodeRecord EpisodeMeter::Finish(const RunMetrics& m, double execTime) {
  EpisodeRecord record;
  const auto set = [&](Metric metric, std::optional<double> value) {
    if (value && !std::isfinite(*value)) value.reset();
    record.values[static_cast<std::size_t>(metric)] = value;
  };
  record.outcome = m.Result();
  set(Metric::Reached, m.reached ? 1.0 : 0.0);
  set(Metric::TimeToGoal, m.arrivalTime);
  set(Metric::PathLength, m.pathLength);
  const double line = std::max(
      0.0, engine::Distance(m_scenario->robot.start.Position(), m_scenario->goal.position) -
               m_scenario->goal.tolerance);
  set(Metric::StraightLine, line);
  const double longer = std::max(m.pathLength, line);
  set(Metric::Spl, record.outcome != Outcome::Success ? 0.0 : longer > 0.0 ? line / longer : 1.0);
  set(Metric::MinClearance, m.minClearance);
  set(Metric::MinClearanceSwept, m.minClearanceSwept);
  set(Metric::CollisionTicks, static_cast<double>(m.collisionTicks));
  set(Metric::CollisionEvents, static_cast<double>(m.collisionEvents));
  set(Metric::SweptContactEvents, static_cast<double>(m.sweptContactEvents));
  if (!m_agents.empty() && m_driven > 0) {
    set(Metric::Discomfort, static_cast<double>(m_uncomfortable) / static_cast<double>(m_driven));
  }
  if (!m_v.empty()) {
    // From rest: the twist before the first driven tick, and before that, is zero.
    const double dt = m_scenario->dt;
    double angular = 0.0, jerk = 0.0;
    for (std::size_t k = 0; k < m_v.size(); ++k) {
      const double omega1 = k >= 1 ? m_omega[k - 1] : 0.0;
      const double v1 = k >= 1 ? m_v[k - 1] : 0.0;
      const double v2 = k >= 2 ? m_v[k - 2] : 0.0;
      angular += std::abs(m_omega[k] - omega1) / dt;
      jerk += std::abs(m_v[k] - 2.0 * v1 + v2) / (dt * dt);
    }
    const auto n = static_cast<double>(m_v.size());
    set(Metric::AngularAcceleration, angular / n);
    set(Metric::Jerk, jerk / n);
  }
  set(Metric::Ticks, static_cast<double>(m.ticks));
  set(Metric::Optimisations, static_cast<double>(m.optimisations));
  set(Metric::ExecTime, execTime);
  if (!m_cpu.empty()) {
    double sum = 0.0;
    for (const double t : m_cpu) sum += t;
    set(Metric::PlannerCpuMean, sum / static_cast<double>(m_cpu.size()));
    set(Metric::PlannerCpuP50, NearestRank(m_cpu, 0.50));
    set(Metric::PlannerCpuP99, NearestRank(m_cpu, 0.99));
    set(Metric::PlannerCpuMax, *std::max_element(m_cpu.begin(), m_cpu.end()));
  }
  return record;
}

namespace {

double ThreadCpuSeconds() {
  timespec now{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// The robot's own brain, with the CPU time of each decision counted: it decides exactly as the
// brain it holds.
class TimedBrain final : public Brain {
 public:
  TimedBrain(std::unique_ptr<Brain> brain, EpisodeMeter& meter)
      : m_brain(std::move(brain)), m_meter(meter) {}
  BrainDecision Decide(const BrainInput& input) override {
    const double start = ThreadCpuSeconds();
    BrainDecision decision = m_brain->Decide(input);
    m_meter.CountDecision(ThreadCpuSeconds() - start);
    return decision;
  }
  engine::DistanceMode Sensing() const override { return m_brain->Sensing(); }
  void SetTracing(bool on) override { m_brain->SetTracing(on); }
  void Draw(BrainCanvas& canvas, const engine::Pose2& pose) const override {
    m_brain->Draw(canvas, pose);
  }

 private:
  std::unique_ptr<Brain> m_brain;
  EpisodeMeter& m_meter;
};

}  // namespace

EpisodeRecord RunEpisode(const Scenario& scenario, const std::string& planner, std::uint64_t seed,
                         const EpisodeOptions& options, const StateObserver& observe) {
  const auto start = std::chrono::steady_clock::now();
  EpisodeMeter meter(scenario, options);
  std::vector<RobotSetup> robots = RobotsOf(scenario, planner, seed);
  robots.front().brain = std::make_unique<TimedBrain>(std::move(robots.front().brain), meter);
  std::uint64_t driven = 0;
  const RunResult result =
      RunRobots(scenario, std::move(robots), [&](Simulation& simulation, engine::Entity robot) {
        const RobotState& state = simulation.Robot(robot);
        const std::uint64_t ticks = simulation.Metrics(robot).ticks;
        static const std::vector<engine::Pose2> kNone;
        meter.Observe(meter.NeedsObstacles() ? simulation.ObstaclePoses() : kNone, state.pose,
                      ticks > driven, state.applied, scenario.dt);
        driven = ticks;
        if (observe) observe(simulation, robot);
      });
  EpisodeRecord record =
      meter.Finish(result.metrics,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  record.planner = planner;
  record.seed = seed;
  return record;
}

namespace {

constexpr const char* kIdentity[] = {"episode", "scene", "planner", "seed", "outcome"};
constexpr std::size_t kIdentityColumns = std::size(kIdentity);

}  // namespace

std::string EpisodeCsvHeader() {
  std::string header;
  for (const char* key : kIdentity) header += std::string(header.empty() ? "" : ",") + key;
  for (const MetricColumn& column : MetricColumns()) header += std::string(",") + column.key;
  return header + "\n";
}

std::string EpisodeCsvRow(const EpisodeRecord& record) {
  std::string row = std::to_string(record.episode) + "," + engine::CsvField(record.scene) + "," +
                    engine::CsvField(record.planner) + "," + std::to_string(record.seed) + "," +
                    OutcomeNames()[static_cast<std::size_t>(record.outcome)];
  for (const MetricColumn& column : MetricColumns()) {
    row += ",";
    const std::optional<double> value = record[column.metric];
    if (!value) continue;
    switch (column.kind) {
      case MetricColumn::Kind::Flag:
        row += *value != 0.0 ? "true" : "false";
        break;
      case MetricColumn::Kind::Count:
        row += std::to_string(static_cast<std::uint64_t>(*value));
        break;
      case MetricColumn::Kind::Real:
        row += engine::SeventeenDigits(*value);
        break;
    }
  }
  return row + "\n";
}

std::vector<EpisodeRecord> ParseEpisodeCsv(const std::string& text, const std::string& file,
                                           bool tornTail) {
  std::vector<EpisodeRecord> records;
  const std::string header = EpisodeCsvHeader();
  if (text.compare(0, header.size(), header) != 0) {
    throw engine::InputError(file, 1, 1,
                             "the header is not this version's episodes.csv header (" +
                                 header.substr(0, header.size() - 1) + ")");
  }
  const auto& columns = MetricColumns();
  std::vector<engine::CsvCell> cells;
  std::size_t at = header.size();
  int line = 1;
  while (at < text.size()) {
    ++line;
    const std::size_t end = text.find('\n', at);
    if (end == std::string::npos && tornTail) break;
    const std::string_view row(text.data() + at,
                               (end == std::string::npos ? text.size() : end) - at);
    at = end == std::string::npos ? text.size() : end + 1;
    const auto fail = [&](int column, const std::string& problem) {
      throw engine::InputError(file, line, column, problem);
    };
    if (!engine::SplitCsvRecord(row, cells))
      fail(1, "a quoted cell is not closed, or text follows it");
    if (cells.size() != kIdentityColumns + columns.size()) {
      fail(1, "expected " + std::to_string(kIdentityColumns + columns.size()) + " cells, got " +
                  std::to_string(cells.size()));
    }
    const auto whole = [&](const engine::CsvCell& cell, const char* what) {
      std::uint64_t value = 0;
      const char* first = cell.text.data();
      const char* last = first + cell.text.size();
      const auto [ptr, error] = std::from_chars(first, last, value);
      if (error != std::errc() || ptr != last || first == last) {
        fail(cell.column, std::string(what) + " must be a whole number, got '" + cell.text + "'");
      }
      return value;
    };
    EpisodeRecord record;
    record.episode = whole(cells[0], "episode");
    record.scene = cells[1].text;
    record.planner = cells[2].text;
    record.seed = whole(cells[3], "seed");
    const auto& names = OutcomeNames();
    const auto outcome = std::find(names.begin(), names.end(), cells[4].text);
    if (outcome == names.end()) fail(cells[4].column, "unknown outcome '" + cells[4].text + "'");
    record.outcome = static_cast<Outcome>(outcome - names.begin());
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const engine::CsvCell& cell = cells[kIdentityColumns + c];
      if (cell.text.empty()) continue;
      double value = 0.0;
      if (columns[c].kind == MetricColumn::Kind::Flag) {
        if (cell.text != "true" && cell.text != "false") {
          fail(cell.column, std::string(columns[c].key) + " must be true or false");
        }
        value = cell.text == "true" ? 1.0 : 0.0;
      } else if (columns[c].kind == MetricColumn::Kind::Count) {
        // Counts are kept as doubles: exact up to 2^53, far beyond any episode's.
        const std::uint64_t count = whole(cell, columns[c].key);
        if (count > (std::uint64_t{1} << 53)) {
          fail(cell.column, std::string(columns[c].key) + " must be at most 2^53");
        }
        value = static_cast<double>(count);
      } else {
        const char* first = cell.text.data();
        const char* last = first + cell.text.size();
        const auto [ptr, error] = std::from_chars(first, last, value);
        if (error != std::errc() || ptr != last || !std::isfinite(value)) {
          fail(cell.column,
               std::string(columns[c].key) + " must be a finite number, got '" + cell.text + "'");
        }
      }
      record.values[static_cast<std::size_t>(columns[c].metric)] = value;
    }
    records.push_back(std::move(record));
  }
  return records;
}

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

}  // namespace game
