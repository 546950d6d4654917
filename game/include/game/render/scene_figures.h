// Pictures of runs in the style of the paper's Figures 2-4: panels of the plane in metres with
// labelled axes, the scene drawn in them by the one scene renderer (scene_drawing.h).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "engine/canvas.h"
#include "engine/recording.h"
#include "game/render/scene_drawing.h"
#include "game/scenario/scenario.h"
#include "game/world/navigation.h"

namespace game {

/// A rectangle of the plane, in metres.
struct WorldBox {
  double minX = 0, minY = 0, maxX = 1, maxY = 1;
};

/// The most panels one sheet holds, frames one replay writes, and pixels a panel's plot has
/// along its longer side (a larger scene is drawn at a smaller scale).
inline constexpr std::size_t kMaxSheetPanels = 100;
inline constexpr std::size_t kMaxFrames = 10000;
inline constexpr double kMaxPlotSide = 1600.0;

/// The box a picture of the scenario shows: the start and the goal with a margin, and the
/// obstacles over the whole scenario as far as they come within reach of those (a box grown
/// by half its size, at least 1 m); an obstacle that walks away is clipped, not followed.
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

/// A recorded run read once for drawing: the robot's path and the obstacles' positions, row by
/// row. After the recording ends the robot stays where it stopped, the obstacles go on along
/// their scripts and agents that react stay where they were last. Throws engine::InputError naming
/// file if the recording lacks a field it needs.
class RecordedRun {
 public:
  RecordedRun(const engine::Recording& recording, const Scenario& scenario,
              const std::string& file);

  /// The state at time t; its path points into this object.
  SceneState StateAt(double t) const;
  /// Time of the last recorded state, s.
  double EndTime() const;
  /// The box a picture of the run shows: the robot's path, start and goal with a margin, and
  /// the obstacles as far as they come within reach of those (see SceneBox).
  WorldBox Box() const;

 private:
  const Scenario* m_scenario;
  std::vector<engine::Vec2> m_path;                     // per row
  std::vector<engine::Pose2> m_poses;                   // per row
  std::vector<engine::Pose2> m_obstacles;               // per row, obstacles.size() each
  std::vector<bool> m_present;                          // the same, whether each is there
  std::vector<double> m_scans;                          // per row, the lidar's beams each (if any)
  std::vector<engine::Pose2> m_others;                  // per row, otherRobots.size() each
  std::vector<std::vector<engine::Vec2>> m_otherPaths;  // per other robot, per row
  std::vector<engine::Vec2> m_subGoals;  // per row, if it was recorded (planner.navigation)
  std::vector<PlannedPath> m_plans;      // the global paths of its summary, in order
};

/// Sizes of one panel: the plot of box in the middle, room for tick labels and the caption.
struct PanelLayout {
  WorldBox box;
  double pixelsPerMetre = 130.0;
  double left = 52.0, right = 16.0, top = 12.0, bottom = 62.0;
};

/// The layout of panels showing box: 130 px/m, fewer when the box is more than kMaxPlotSide
/// pixels along a side at that scale.
PanelLayout LayoutFor(const WorldBox& box);

/// The pixel size of a panel.
engine::Vec2 PanelSize(const PanelLayout& layout);

/// The map from metres to pixels of the plot of a panel whose top-left corner is at origin.
PanelMap PanelMapOf(engine::Vec2 origin, const PanelLayout& layout);

/// Draws one panel with its top-left corner at origin; returns the map used for the plot.
PanelMap DrawPanel(engine::Canvas& canvas, engine::Vec2 origin, const Scenario& scenario,
                   const SceneState& state, const std::string& caption, const PanelLayout& layout);

/// One panel as a picture, captioned with its time.
engine::Image RenderFrame(const Scenario& scenario, const SceneState& state,
                          const PanelLayout& layout);

/// The pixel size of a sheet of panels, `columns` to a row, under a title.
engine::Vec2 SheetSize(const PanelLayout& layout, std::size_t panels, int columns = 2);

/// Panels at the given times, `columns` to a row, under a title. Throws std::invalid_argument
/// if they are more than kMaxSheetPanels or the sheet more than engine::kMaxCanvasPixels.
engine::Image RenderSheet(const RecordedRun& run, const Scenario& scenario,
                          const std::vector<double>& times, const std::string& title,
                          const PanelLayout& layout, int columns = 2);

/// How many of the times 0, every, 2 every, ... are before end (to within a microsecond),
/// without making them (every may be tiny).
std::size_t SampleCount(double every, double end);

/// The times 0, every, 2 every, ... that are before end (to within a microsecond).
std::vector<double> SampleTimes(double every, double end);

/// text cut to at most maxCharacters (at a UTF-8 boundary) with "..." when it was longer.
std::string Shortened(const std::string& text, std::size_t maxCharacters);

}  // namespace game
