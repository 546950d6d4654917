// Pictures of runs (spec 5, Figures 2-4).
#include "game/scene_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/input_error.h"

namespace game {

namespace {

double RadiusOf(const engine::Shape& shape) { return engine::BoundingRadius(shape); }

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

std::size_t FieldIndex(const engine::Recording& recording, const std::string& name,
                       const std::string& file) {
  const auto& fields = recording.header.fields;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (fields[i].name == name) return i;
  }
  throw engine::InputError(file, 0, 0, "recording has no field '" + name + "'");
}

}  // namespace

WorldBox SceneBox(const Scenario& scenario) {
  const engine::Vec2 start = scenario.robot.start.Position();
  WorldBox box{start.x, start.y, start.x, start.y};
  auto include = [&](engine::Vec2 p, double radius) {
    box.minX = std::min(box.minX, p.x - radius);
    box.maxX = std::max(box.maxX, p.x + radius);
    box.minY = std::min(box.minY, p.y - radius);
    box.maxY = std::max(box.maxY, p.y + radius);
  };
  include(start, scenario.robot.radius);
  include(scenario.goal.position, scenario.robot.radius);
  for (std::uint64_t tick = 0; tick <= scenario.TickLimit(); ++tick) {
    for (const auto& obstacle : scenario.obstacles) {
      include(obstacle.motion.At(static_cast<double>(tick) * scenario.dt),
              RadiusOf(obstacle.shape));
    }
  }
  const double margin = 0.05 * std::max(box.maxX - box.minX, box.maxY - box.minY) + 0.05;
  return {box.minX - margin, box.minY - margin, box.maxX + margin, box.maxY + margin};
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

SceneState StateAt(const engine::Recording& recording, const Scenario& scenario, double t,
                   const std::string& file) {
  if (recording.RowCount() == 0) throw engine::InputError(file, 0, 0, "recording has no ticks");
  const std::size_t x = FieldIndex(recording, "x_m", file);
  const std::size_t y = FieldIndex(recording, "y_m", file);
  const std::size_t theta = FieldIndex(recording, "theta_rad", file);
  const auto last = recording.RowCount() - 1;
  const auto row =
      std::min<std::size_t>(static_cast<std::size_t>(std::llround(t / scenario.dt)), last);
  SceneState state;
  state.time = t;
  for (std::size_t k = 0; k <= row; ++k) {
    const auto values = recording.Row(k);
    state.path.push_back({values[x].AsF64(), values[y].AsF64()});
  }
  const auto values = recording.Row(row);
  state.robot = {values[x].AsF64(), values[y].AsF64(), values[theta].AsF64()};
  for (std::size_t k = 0; k < scenario.obstacles.size(); ++k) {
    const std::string prefix = "obstacle" + std::to_string(k + 1) + "_";
    if (row == last && static_cast<double>(row) * scenario.dt < t) {
      state.obstacles.push_back(scenario.obstacles[k].motion.At(t));
    } else {
      state.obstacles.push_back({values[FieldIndex(recording, prefix + "x_m", file)].AsF64(),
                                 values[FieldIndex(recording, prefix + "y_m", file)].AsF64()});
    }
  }
  return state;
}

engine::Vec2 PanelSize(const Scenario& scenario, const PanelLayout& layout) {
  const WorldBox box = SceneBox(scenario);
  return {std::ceil((box.maxX - box.minX) * layout.pixelsPerMetre + layout.left + layout.right),
          std::ceil((box.maxY - box.minY) * layout.pixelsPerMetre + layout.top + layout.bottom)};
}

PanelMap PanelMapOf(const Scenario& scenario, engine::Vec2 origin, const PanelLayout& layout) {
  const WorldBox box = SceneBox(scenario);
  const engine::Vec2 plotSize{(box.maxX - box.minX) * layout.pixelsPerMetre,
                              (box.maxY - box.minY) * layout.pixelsPerMetre};
  return PanelMap(box, origin + engine::Vec2{layout.left, layout.top}, plotSize);
}

PanelMap DrawPanel(engine::Canvas& canvas, engine::Vec2 origin, const Scenario& scenario,
                   const SceneState& state, const std::string& caption, const PanelLayout& layout) {
  using namespace palette;
  const PanelMap map = PanelMapOf(scenario, origin, layout);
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

  const double ppm = map.PixelsPerMetre();
  const double robotRadius = scenario.robot.radius * ppm;
  canvas.FillCircle(map.ToPixel(scenario.goal.position), robotRadius, kGoal);
  std::vector<engine::Vec2> path;
  for (const engine::Vec2 p : state.path) path.push_back(map.ToPixel(p));
  canvas.Polyline(path, 2.0, kPath);
  canvas.FillCircle(map.ToPixel(scenario.robot.start.Position()), robotRadius, kStart);
  for (std::size_t k = 0; k < state.obstacles.size(); ++k) {
    canvas.FillCircle(map.ToPixel(state.obstacles[k]), RadiusOf(scenario.obstacles[k].shape) * ppm,
                      kObstacle);
  }
  const engine::Vec2 robot = map.ToPixel(state.robot.Position());
  canvas.FillCircle(robot, robotRadius, kRobot);
  // Heading: a white tick from the centre to the rim (y flips from metres to pixels).
  canvas.Line(
      robot,
      robot + robotRadius * engine::Vec2{std::cos(state.robot.theta), -std::sin(state.robot.theta)},
      std::max(1.5, robotRadius / 4), kBackground);

  canvas.Text(caption, {(corner.x + far.x) / 2, far.y + 34}, 13, kText, engine::TextAlign::Centre);
  return map;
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

namespace {

std::string TimeCaption(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "t = %.2f s", t);
  return text;
}

}  // namespace

engine::Image RenderFrame(const Scenario& scenario, const SceneState& state) {
  const engine::Vec2 size = PanelSize(scenario);
  engine::Canvas canvas(static_cast<int>(size.x), static_cast<int>(size.y));
  canvas.Clear(palette::kBackground);
  DrawPanel(canvas, {0, 0}, scenario, state, TimeCaption(state.time));
  return canvas.Snapshot();
}

engine::Image RenderSheet(const engine::Recording& recording, const Scenario& scenario,
                          double every, const std::string& title, const std::string& file,
                          int columns) {
  const std::vector<double> times = SampleTimes(every, scenario.duration);
  const engine::Vec2 panel = PanelSize(scenario);
  const int rows = static_cast<int>((times.size() + columns - 1) / columns);
  constexpr double kTitle = 40.0;
  engine::Canvas canvas(static_cast<int>(panel.x * columns),
                        static_cast<int>(kTitle + panel.y * rows));
  canvas.Clear(palette::kBackground);
  canvas.Text(title, {canvas.Width() / 2.0, 10}, 16, palette::kText, engine::TextAlign::Centre);
  for (std::size_t i = 0; i < times.size(); ++i) {
    const engine::Vec2 origin{panel.x * static_cast<double>(i % columns),
                              kTitle + panel.y * static_cast<double>(i / columns)};
    DrawPanel(canvas, origin, scenario, StateAt(recording, scenario, times[i], file),
              TimeCaption(times[i]));
  }
  return canvas.Snapshot();
}

}  // namespace game
