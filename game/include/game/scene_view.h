// Pictures of runs in the style of the paper's Figures 2-4: the plane in metres with labelled
// axes, obstacles red, goal green, robot black, the start of the path blue, the path so far.
#pragma once

#include <string>
#include <vector>

#include "engine/canvas.h"
#include "engine/recording.h"
#include "game/scenario.h"

namespace game {

/// Colours of the pictures (spec 5, Figures 2-4).
namespace palette {
inline constexpr engine::Colour kBackground{255, 255, 255};
inline constexpr engine::Colour kObstacle{214, 39, 40};
inline constexpr engine::Colour kGoal{44, 160, 44};
inline constexpr engine::Colour kRobot{0, 0, 0};
inline constexpr engine::Colour kStart{31, 90, 220};
inline constexpr engine::Colour kPath{110, 110, 110};
inline constexpr engine::Colour kAxis{60, 60, 60};
inline constexpr engine::Colour kGrid{225, 225, 225};
inline constexpr engine::Colour kText{20, 20, 20};
}  // namespace palette

/// A rectangle of the plane, in metres.
struct WorldBox {
  double minX = 0, minY = 0, maxX = 1, maxY = 1;
};

/// The box that holds the start, the goal and every obstacle over the whole scenario.
WorldBox SceneBox(const Scenario& scenario);

/// Maps metres to pixels inside a plot rectangle: equal scale on both axes, y up, centred.
class PanelMap {
 public:
  PanelMap(const WorldBox& box, engine::Vec2 topLeft, engine::Vec2 size);
  engine::Vec2 ToPixel(engine::Vec2 metres) const;
  double PixelsPerMetre() const { return m_scale; }
  const WorldBox& Box() const { return m_box; }
  engine::Vec2 TopLeft() const { return m_topLeft; }
  engine::Vec2 Size() const { return m_size; }

 private:
  WorldBox m_box;
  engine::Vec2 m_topLeft;
  engine::Vec2 m_size;
  double m_scale;
  engine::Vec2 m_offset;
};

/// One moment of a run.
struct SceneState {
  double time = 0.0;
  engine::Pose2 robot;
  std::vector<engine::Vec2> path;       ///< the robot's positions from the start to now
  std::vector<engine::Vec2> obstacles;  ///< scenario order
};

/// The recorded run at time t; after the recording ends the robot stays where it stopped and
/// the obstacles go on along their scripts. Throws engine::InputError naming file if the
/// recording lacks a field it needs.
SceneState StateAt(const engine::Recording& recording, const Scenario& scenario, double t,
                   const std::string& file);

/// Sizes of one panel: the plot in the middle, room for tick labels and the caption.
struct PanelLayout {
  double pixelsPerMetre = 130.0;
  double left = 52.0, right = 16.0, top = 12.0, bottom = 62.0;
};

/// The pixel size of a panel of scenario.
engine::Vec2 PanelSize(const Scenario& scenario, const PanelLayout& layout = {});

/// The map from metres to pixels of the plot of a panel whose top-left corner is at origin.
PanelMap PanelMapOf(const Scenario& scenario, engine::Vec2 origin, const PanelLayout& layout = {});

/// Draws one panel with its top-left corner at origin; returns the map used for the plot.
PanelMap DrawPanel(engine::Canvas& canvas, engine::Vec2 origin, const Scenario& scenario,
                   const SceneState& state, const std::string& caption,
                   const PanelLayout& layout = {});

/// One panel as a picture, captioned with its time.
engine::Image RenderFrame(const Scenario& scenario, const SceneState& state);

/// Panels at t = 0, every, 2 every, ... before the scenario's end, `columns` to a row, under a
/// title.
engine::Image RenderSheet(const engine::Recording& recording, const Scenario& scenario,
                          double every, const std::string& title, const std::string& file,
                          int columns = 2);

/// The times 0, every, 2 every, ... that are before end (to within a microsecond).
std::vector<double> SampleTimes(double every, double end);

}  // namespace game
