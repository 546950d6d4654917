// Pictures of runs (method §5, Figures 2-4).
#include "game/render/scene_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "engine/input_error.h"
#include "game/io/recorder.h"

namespace game {

namespace {

// The scene renderer's canvas on a panel: metres through the panel's map onto the picture.
class PanelCanvas final : public SceneCanvas {
 public:
  PanelCanvas(engine::Canvas& canvas, const PanelMap& map) : m_canvas(canvas), m_map(map) {}
  void FillCircle(engine::Vec2 centre, double radius, engine::Colour colour) override {
    m_canvas.FillCircle(m_map.ToPixel(centre), radius * m_map.PixelsPerMetre(), colour);
  }
  void FillConvex(std::span<const engine::Vec2> vertices, engine::Colour colour) override {
    m_canvas.FillConvex(Pixels(vertices), colour);
  }
  void Line(engine::Vec2 from, engine::Vec2 to, double widthPixels,
            engine::Colour colour) override {
    m_canvas.Line(m_map.ToPixel(from), m_map.ToPixel(to), widthPixels, colour);
  }
  void Path(std::span<const engine::Vec2> points, engine::Colour colour,
            double widthPixels) override {
    m_canvas.Polyline(Pixels(points), widthPixels, colour);
  }
  void Circle(engine::Vec2 centre, double radius, engine::Colour colour,
              double widthPixels) override {
    // A closed polyline of 64 sides: under a tenth of a pixel from the circle below 80 px radius.
    std::vector<engine::Vec2> rim;
    for (int i = 0; i <= 64; ++i) {
      const double angle = 2.0 * std::numbers::pi * i / 64;
      rim.push_back(
          m_map.ToPixel(centre + radius * engine::Vec2{std::cos(angle), std::sin(angle)}));
    }
    m_canvas.Polyline(rim, widthPixels, colour);
  }
  engine::Vec2 ToPixel(engine::Vec2 metres) const override { return m_map.ToPixel(metres); }
  double PixelsPerMetre() const override { return m_map.PixelsPerMetre(); }

 private:
  std::vector<engine::Vec2> Pixels(std::span<const engine::Vec2> points) const {
    std::vector<engine::Vec2> pixels;
    pixels.reserve(points.size());
    for (const engine::Vec2 p : points) pixels.push_back(m_map.ToPixel(p));
    return pixels;
  }
  engine::Canvas& m_canvas;
  const PanelMap& m_map;
};

// A tick step of 1, 2 or 5 times a power of ten giving about `count` ticks over span.
double TickStep(double span, int count) {
  const double raw = span / count;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double factor : {1.0, 2.0, 5.0}) {
    if (factor * power >= raw) return factor * power;
  }
  return 10.0 * power;
}

std::string Label(double value, double step) {
  char text[32];
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  std::snprintf(text, sizeof text, "%.*f", decimals, std::abs(value) < step / 2 ? 0.0 : value);
  return text;
}

}  // namespace

namespace {

// The smallest box holding what was included, each point with a radius.
class BoxBuilder {
 public:
  void Include(engine::Vec2 p, double radius) {
    m_box.minX = std::min(m_box.minX, p.x - radius);
    m_box.maxX = std::max(m_box.maxX, p.x + radius);
    m_box.minY = std::min(m_box.minY, p.y - radius);
    m_box.maxY = std::max(m_box.maxY, p.y + radius);
    m_empty = false;
  }
  bool Empty() const { return m_empty; }
  const WorldBox& Box() const { return m_box; }

 private:
  WorldBox m_box{INFINITY, INFINITY, -INFINITY, -INFINITY};
  bool m_empty = true;
};

// focus, and of the obstacles' box what lies within reach of it (focus grown by half its size,
// at least 1 m), with a margin all round.
WorldBox Framed(const WorldBox& focus, const BoxBuilder& obstacles) {
  WorldBox box = focus;
  if (!obstacles.Empty()) {
    const double grow =
        std::max(1.0, 0.5 * std::max(focus.maxX - focus.minX, focus.maxY - focus.minY));
    const WorldBox& o = obstacles.Box();
    const double minX = std::max(o.minX, focus.minX - grow);
    const double maxX = std::min(o.maxX, focus.maxX + grow);
    const double minY = std::max(o.minY, focus.minY - grow);
    const double maxY = std::min(o.maxY, focus.maxY + grow);
    if (minX <= maxX && minY <= maxY) {
      box = {std::min(box.minX, minX), std::min(box.minY, minY), std::max(box.maxX, maxX),
             std::max(box.maxY, maxY)};
    }
  }
  const double margin = 0.05 * std::max(box.maxX - box.minX, box.maxY - box.minY) + 0.05;
  return {box.minX - margin, box.minY - margin, box.maxX + margin, box.maxY + margin};
}

// The start and the goal, where every picture's focus begins.
BoxBuilder StartAndGoal(const Scenario& scenario) {
  BoxBuilder focus;
  focus.Include(scenario.robot.start.Position(), scenario.robot.radius);
  focus.Include(scenario.goal.position, scenario.robot.radius);
  for (const OtherRobot& other : scenario.otherRobots) {
    focus.Include(other.robot.start.Position(), other.robot.radius);
    focus.Include(other.goal.position, other.robot.radius);
  }
  return focus;
}

// Every obstacle's scripted position at ticks from `first` to the scenario's end; at most
// about kSamples ticks are visited, evenly, so a long scenario costs no more than a short one.
// The corners of the map, if there is one (Framed keeps what is near the run).
void IncludeMap(const Scenario& scenario, BoxBuilder& box) {
  if (!scenario.map) return;
  const engine::OccupancyGrid& grid = *scenario.map->loaded.grid;
  const double w = static_cast<double>(grid.Width()) * grid.Resolution();
  const double h = static_cast<double>(grid.Height()) * grid.Resolution();
  for (const engine::Vec2 corner : {engine::Vec2{0, 0}, {w, 0}, {w, h}, {0, h}}) {
    box.Include(engine::ToWorld(corner, scenario.map->loaded.origin), 0.0);
  }
}

void IncludeScripts(const Scenario& scenario, std::uint64_t first, BoxBuilder& box) {
  constexpr std::uint64_t kSamples = 2000;
  const std::uint64_t last = scenario.DurationTicks();
  const std::uint64_t stride = std::max<std::uint64_t>(1, (last + 1) / kSamples);
  for (std::uint64_t tick = first; tick <= last; tick += stride) {
    const double t = static_cast<double>(tick) * scenario.dt;
    for (const auto& obstacle : scenario.obstacles) {
      if (obstacle.motion.PresentAt(t)) {
        box.Include(obstacle.motion.At(t), engine::BoundingRadius(obstacle.shape));
      }
    }
  }
  // An agent that reacts has no script: where it is going.
  for (const auto& obstacle : scenario.obstacles) {
    if (!obstacle.Reacts()) continue;
    for (const engine::Vec2 goal : obstacle.agent->goals) box.Include(goal, obstacle.agent->radius);
  }
}

}  // namespace

WorldBox SceneBox(const Scenario& scenario) {
  BoxBuilder obstacles;
  IncludeScripts(scenario, 0, obstacles);
  IncludeMap(scenario, obstacles);
  return Framed(StartAndGoal(scenario).Box(), obstacles);
}

PanelMap::PanelMap(const WorldBox& box, engine::Vec2 topLeft, engine::Vec2 size)
    : m_box(box), m_topLeft(topLeft), m_size(size) {
  const double width = box.maxX - box.minX;
  const double height = box.maxY - box.minY;
  m_scale = std::min(size.x / width, size.y / height);
  m_offset = {topLeft.x + (size.x - m_scale * width) / 2,
              topLeft.y + (size.y - m_scale * height) / 2};
}

engine::Vec2 PanelMap::ToPixel(engine::Vec2 metres) const {
  return {m_offset.x + (metres.x - m_box.minX) * m_scale,
          m_offset.y + (m_box.maxY - metres.y) * m_scale};
}

RecordedRun::RecordedRun(const engine::Recording& recording, const Scenario& scenario,
                         const std::string& file)
    : m_scenario(&scenario) {
  if (recording.RowCount() == 0) throw engine::InputError(file, 0, 0, "recording has no ticks");
  const std::size_t x = engine::FieldIndex(recording, "x_m", file);
  const std::size_t y = engine::FieldIndex(recording, "y_m", file);
  const std::size_t theta = engine::FieldIndex(recording, "theta_rad", file);
  struct PoseFields {
    std::size_t x, y, theta;
  };
  std::vector<PoseFields> obstacleFields;
  std::vector<std::optional<std::size_t>> presenceFields;
  for (std::size_t k = 0; k < scenario.obstacles.size(); ++k) {
    const std::string prefix = "obstacle" + std::to_string(k + 1) + "_";
    obstacleFields.push_back({engine::FieldIndex(recording, prefix + "x_m", file),
                              engine::FieldIndex(recording, prefix + "y_m", file),
                              engine::FieldIndex(recording, prefix + "theta_rad", file)});
    presenceFields.push_back(
        scenario.obstacles[k].motion.Comes()
            ? std::optional(engine::FieldIndex(recording, PresenceField(k), file))
            : std::nullopt);
  }
  std::vector<std::size_t> beamFields;
  if (const auto& lidar = scenario.robot.lidar) {
    for (int i = 1; i <= lidar->beams; ++i) {
      beamFields.push_back(engine::FieldIndex(recording, "lidar" + std::to_string(i) + "_m", file));
    }
  }
  std::vector<PoseFields> robotFields;
  for (std::size_t k = 1; k <= scenario.otherRobots.size(); ++k) {
    const std::string prefix = OtherRobotPrefix(k);
    robotFields.push_back({engine::FieldIndex(recording, prefix + "x_m", file),
                           engine::FieldIndex(recording, prefix + "y_m", file),
                           engine::FieldIndex(recording, prefix + "theta_rad", file)});
  }
  m_otherPaths.resize(robotFields.size());
  // A run with a global planner recorded its sub-goal (game/io/recorder.h).
  const auto& fields = recording.header.fields;
  const auto named = [&](const char* name) {
    return std::find_if(fields.begin(), fields.end(),
                        [&](const engine::Field& f) { return f.name == name; }) -
           fields.begin();
  };
  const auto subGoalX = static_cast<std::size_t>(named("subgoal_x_m"));
  const auto subGoalY = static_cast<std::size_t>(named("subgoal_y_m"));
  const bool subGoals = subGoalX < fields.size() && subGoalY < fields.size();
  if (recording.summary) {
    for (std::size_t k = 0;; ++k) {
      const auto text = engine::Lookup(*recording.summary, PlanKey(k));
      if (!text) break;
      auto plan = ParsePlan(*text);
      if (!plan)
        throw engine::InputError(file, 0, 0, "summary entry " + PlanKey(k) + " is not a path");
      m_plans.push_back(std::move(*plan));
    }
  }
  for (std::size_t row = 0; row < recording.RowCount(); ++row) {
    const auto values = recording.Row(row);
    if (subGoals) m_subGoals.push_back({values[subGoalX].AsF64(), values[subGoalY].AsF64()});
    for (std::size_t k = 0; k < robotFields.size(); ++k) {
      const PoseFields& f = robotFields[k];
      m_others.push_back({values[f.x].AsF64(), values[f.y].AsF64(), values[f.theta].AsF64()});
      m_otherPaths[k].push_back(m_others.back().Position());
    }
    for (const std::size_t f : beamFields) m_scans.push_back(values[f].AsF64());
    m_poses.push_back({values[x].AsF64(), values[y].AsF64(), values[theta].AsF64()});
    m_path.push_back(m_poses.back().Position());
    for (std::size_t k = 0; k < obstacleFields.size(); ++k) {
      const PoseFields& f = obstacleFields[k];
      m_obstacles.push_back({values[f.x].AsF64(), values[f.y].AsF64(), values[f.theta].AsF64()});
      m_present.push_back(!presenceFields[k] || values[*presenceFields[k]].AsI64() != 0);
    }
  }
}

double RecordedRun::EndTime() const {
  return static_cast<double>(m_poses.size() - 1) * m_scenario->dt;
}

SceneState RecordedRun::StateAt(double t) const {
  const Scenario& scenario = *m_scenario;
  const std::size_t last = m_poses.size() - 1;
  const double rounded = std::llround(std::clamp(t / scenario.dt, 0.0, 1e18));
  const auto row = std::min<std::size_t>(static_cast<std::size_t>(rounded), last);
  SceneState state;
  state.time = t;
  state.path = std::span(m_path).first(row + 1);
  state.robot = m_poses[row];
  if (!m_subGoals.empty()) state.subGoal = m_subGoals[row];
  for (const PlannedPath& plan : m_plans) {
    if (plan.tick <= row) state.globalPath = plan.path;
  }
  if (const auto& lidar = scenario.robot.lidar) {
    const auto beams = static_cast<std::size_t>(lidar->beams);
    state.scan = std::span(m_scans).subspan(row * beams, beams);
  }
  const std::size_t robots = m_otherPaths.size();
  for (std::size_t k = 0; k < robots; ++k) {
    state.others.push_back(m_others[row * robots + k]);
    state.otherPaths.push_back(std::span(m_otherPaths[k]).first(row + 1));
  }
  const std::size_t count = scenario.obstacles.size();
  // Rows of an agent's trail: those of the last kTrailSeconds.
  const auto trailRows = static_cast<std::size_t>(std::llround(kTrailSeconds / scenario.dt));
  const std::size_t from = row > trailRows ? row - trailRows : 0;
  for (std::size_t k = 0; k < count; ++k) {
    const Trajectory& motion = scenario.obstacles[k].motion;
    // After the end, what has a script goes on along it; an agent that reacts stays.
    if (row == last && static_cast<double>(row) * scenario.dt < t &&
        !scenario.obstacles[k].Reacts()) {
      state.obstacles.push_back(motion.PoseAt(t));
      state.present.push_back(motion.PresentAt(t));
    } else {
      state.obstacles.push_back(m_obstacles[row * count + k]);
      state.present.push_back(m_present[row * count + k]);
    }
    std::vector<engine::Vec2>& trail = state.trails.emplace_back();
    if (!scenario.obstacles[k].agent) continue;
    for (std::size_t r = from; r <= row; ++r) {
      if (m_present[r * count + k]) trail.push_back(m_obstacles[r * count + k].Position());
    }
    if (!state.present.back()) trail.clear();
  }
  return state;
}

WorldBox RecordedRun::Box() const {
  BoxBuilder focus = StartAndGoal(*m_scenario);
  for (const engine::Vec2 p : m_path) focus.Include(p, m_scenario->robot.radius);
  for (std::size_t k = 0; k < m_otherPaths.size(); ++k) {
    for (const engine::Vec2 p : m_otherPaths[k]) {
      focus.Include(p, m_scenario->otherRobots[k].robot.radius);
    }
  }
  BoxBuilder obstacles;
  const std::size_t count = m_scenario->obstacles.size();
  for (std::size_t i = 0; i < m_obstacles.size(); ++i) {
    if (!m_present[i]) continue;
    obstacles.Include(m_obstacles[i].Position(),
                      engine::BoundingRadius(m_scenario->obstacles[i % count].shape));
  }
  IncludeScripts(*m_scenario, m_poses.size(), obstacles);
  IncludeMap(*m_scenario, obstacles);
  return Framed(focus.Box(), obstacles);
}

PanelLayout LayoutFor(const WorldBox& box) {
  PanelLayout layout;
  layout.box = box;
  const double side = std::max(box.maxX - box.minX, box.maxY - box.minY);
  layout.pixelsPerMetre = std::min(layout.pixelsPerMetre, kMaxPlotSide / side);
  return layout;
}

engine::Vec2 PanelSize(const PanelLayout& layout) {
  const WorldBox& box = layout.box;
  return {std::ceil((box.maxX - box.minX) * layout.pixelsPerMetre + layout.left + layout.right),
          std::ceil((box.maxY - box.minY) * layout.pixelsPerMetre + layout.top + layout.bottom)};
}

PanelMap PanelMapOf(engine::Vec2 origin, const PanelLayout& layout) {
  const WorldBox& box = layout.box;
  const engine::Vec2 plotSize{(box.maxX - box.minX) * layout.pixelsPerMetre,
                              (box.maxY - box.minY) * layout.pixelsPerMetre};
  return PanelMap(box, origin + engine::Vec2{layout.left, layout.top}, plotSize);
}

PanelMap DrawPanel(engine::Canvas& canvas, engine::Vec2 origin, const Scenario& scenario,
                   const SceneState& state, const std::string& caption, const PanelLayout& layout) {
  using namespace palette;
  const PanelMap map = PanelMapOf(origin, layout);
  const WorldBox& box = map.Box();
  const engine::Vec2 plotSize = map.Size();
  const engine::Vec2 corner = map.TopLeft();
  const engine::Vec2 far = corner + plotSize;

  // Grid and tick labels every 1, 2 or 5 x 10^k m, the same on both axes, about one tick per
  // 40 pixels along the shorter one.
  const double shorter = std::min(plotSize.x, plotSize.y);
  const double step =
      TickStep(shorter / map.PixelsPerMetre(), std::max(2, static_cast<int>(shorter / 40)));
  constexpr int kLabel = 11;
  for (double gx = std::ceil(box.minX / step) * step; gx <= box.maxX; gx += step) {
    const double px = map.ToPixel({gx, 0}).x;
    canvas.Line({px, corner.y}, {px, far.y}, 1.0, kGrid);
    canvas.Line({px, far.y}, {px, far.y + 4}, 1.0, kAxis);
    canvas.Text(Label(gx, step), {px, far.y + 6}, kLabel, kText, engine::TextAlign::Centre);
  }
  for (double gy = std::ceil(box.minY / step) * step; gy <= box.maxY; gy += step) {
    const double py = map.ToPixel({0, gy}).y;
    canvas.Line({corner.x, py}, {far.x, py}, 1.0, kGrid);
    canvas.Line({corner.x - 4, py}, {corner.x, py}, 1.0, kAxis);
    canvas.Text(Label(gy, step), {corner.x - 6, py - kLabel * 0.65}, kLabel, kText,
                engine::TextAlign::Right);
  }
  canvas.Line(corner, {far.x, corner.y}, 1.0, kAxis);
  canvas.Line({far.x, corner.y}, far, 1.0, kAxis);
  canvas.Line(far, {corner.x, far.y}, 1.0, kAxis);
  canvas.Line({corner.x, far.y}, corner, 1.0, kAxis);
  canvas.Text("x (m)", {far.x, far.y + 20}, kLabel, kText, engine::TextAlign::Right);
  canvas.Text("y (m)", {corner.x + 4, corner.y + 2}, kLabel, kText);

  // The world within the plot only: walls, beams and obstacles may reach past its edges.
  canvas.Clip(corner, far);
  PanelCanvas scene(canvas, map);
  DrawScene(scene, scenario, MarksOf(scenario), state);
  canvas.Unclip();

  canvas.Text(caption, {(corner.x + far.x) / 2, far.y + 34}, 13, kText, engine::TextAlign::Centre);
  return map;
}

std::size_t SampleCount(double every, double end) {
  const double span = end - 1e-6;
  if (span <= 0.0) return 0;
  const double count = std::ceil(span / every);
  return count >= 1e18 ? static_cast<std::size_t>(1e18) : static_cast<std::size_t>(count);
}

std::vector<double> SampleTimes(double every, double end) {
  std::vector<double> times;
  for (std::size_t k = 0;; ++k) {
    const double t = static_cast<double>(k) * every;
    if (t >= end - 1e-6) break;
    times.push_back(t);
  }
  return times;
}

std::string Shortened(const std::string& text, std::size_t maxCharacters) {
  std::size_t bytes = 0;
  for (std::size_t characters = 0; bytes < text.size(); ++characters) {
    if (characters == maxCharacters) {
      return text.substr(0, bytes) + "...";
    }
    ++bytes;
    while (bytes < text.size() && (static_cast<unsigned char>(text[bytes]) & 0xC0) == 0x80) ++bytes;
  }
  return text;
}

namespace {

std::string TimeCaption(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "t = %.2f s", t);
  return text;
}

}  // namespace

engine::Image RenderFrame(const Scenario& scenario, const SceneState& state,
                          const PanelLayout& layout) {
  const engine::Vec2 size = PanelSize(layout);
  engine::Canvas canvas(static_cast<int>(size.x), static_cast<int>(size.y));
  canvas.Clear(palette::kBackground);
  DrawPanel(canvas, {0, 0}, scenario, state, TimeCaption(state.time), layout);
  return canvas.Snapshot();
}

namespace {
constexpr double kTitle = 40.0;
}  // namespace

engine::Vec2 SheetSize(const PanelLayout& layout, std::size_t panels, int columns) {
  const engine::Vec2 panel = PanelSize(layout);
  const auto rows = std::max<std::size_t>(1, (panels + columns - 1) / columns);
  return {panel.x * columns, kTitle + panel.y * static_cast<double>(rows)};
}

engine::Image RenderSheet(const RecordedRun& run, const Scenario& scenario,
                          const std::vector<double>& times, const std::string& title,
                          const PanelLayout& layout, int columns) {
  if (times.size() > kMaxSheetPanels) {
    throw std::invalid_argument("a sheet of " + std::to_string(times.size()) +
                                " panels is more than the " + std::to_string(kMaxSheetPanels) +
                                " one sheet holds");
  }
  const engine::Vec2 panel = PanelSize(layout);
  const engine::Vec2 sheet = SheetSize(layout, times.size(), columns);
  const double width = sheet.x;
  const double height = sheet.y;
  if (width * height > static_cast<double>(engine::kMaxCanvasPixels)) {
    throw std::invalid_argument(
        "a sheet of " + std::to_string(static_cast<long long>(width)) + " x " +
        std::to_string(static_cast<long long>(height)) + " pixels is more than the " +
        std::to_string(engine::kMaxCanvasPixels) + " pixels one picture holds");
  }
  engine::Canvas canvas(static_cast<int>(width), static_cast<int>(height));
  canvas.Clear(palette::kBackground);
  canvas.Text(Shortened(title, 160), {canvas.Width() / 2.0, 10}, 16, palette::kText,
              engine::TextAlign::Centre);
  for (std::size_t i = 0; i < times.size(); ++i) {
    const engine::Vec2 origin{panel.x * static_cast<double>(i % columns),
                              kTitle + panel.y * static_cast<double>(i / columns)};
    DrawPanel(canvas, origin, scenario, run.StateAt(times[i]), TimeCaption(times[i]), layout);
  }
  return canvas.Snapshot();
}

}  // namespace game
