// A recorded run as an MCAP file for Foxglove: Foxglove's well-known schemas in JSON encoding,
// log times from the simulation clock.
#pragma once

#include <filesystem>
#include <string>

#include "engine/recording.h"
#include "game/scenario/scenario.h"

namespace game {

/// The topics an export writes, and their schemas.
inline constexpr const char* kWorldTopic = "/world";      ///< foxglove.SceneUpdate
inline constexpr const char* kTransformTopic = "/tf";     ///< foxglove.FrameTransform
inline constexpr const char* kScanTopic = "/lidar";       ///< foxglove.LaserScan, with a lidar
inline constexpr const char* kPlannerTopic = "/planner";  ///< dbugsim.PlannerValues

/// Writes the run that recording holds (of scenario; file names it in messages) to out, a
/// message per recorded state on each topic at its time (ns from the start):
/// - /world: the obstacles, agents and other robots where they are, the robot (a disc with a
///   heading line); the first message adds what stays: the goal (its tolerance), the path the
///   robot drove, the map's occupied cells;
/// - /tf: the robot's frame `robot` in `world`;
/// - /lidar: the scan in the robot's frame, when the robot has a lidar;
/// - /planner: every other recorded value of the state (the command, as the robot's model names
///   it, wheels, the planner's values, d_obs, theta_obs) by its column name; the channel's
///   metadata names the planner and the robot's model.
/// Throws engine::InputError naming file if the recording lacks a column it needs, OutputError
/// if out cannot be written (an earlier file there is then left as it was).
void WriteMcap(const std::filesystem::path& out, const engine::Recording& recording,
               const Scenario& scenario, const std::string& file);

}  // namespace game
