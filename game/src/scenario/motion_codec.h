// Motions in scenario YAML: an obstacle's `pose` or `motion`, read and written by the codec of
// its kind (game/src only; motions.cpp).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "game/scenario/scenario.h"
#include "scenario/yaml_reader.h"

namespace game {

/// The obstacle keys the motion kinds read (`pose`, `motion`).
const std::vector<std::string>& MotionKeys();

/// What evaluating the scripted motions of a list of obstacles at ticks + 1 ticks costs, in
/// expression characters x ticks, found before any is evaluated.
double MotionWork(const YAML::Node& obstacles, std::uint64_t ticks);

/// Room the scripted motions sample into, reused from one obstacle to the next.
struct MotionScratch {
  std::vector<double> xs, ys, thetas;
};

/// An obstacle's motion, read by the first kind whose keys it has (what names the obstacle in
/// messages). A script is evaluated at every one of ticks + 1 ticks of scenario.dt, its
/// warnings added to scenario.warnings. Throws engine::InputError.
Trajectory ReadMotion(const MapReader& obstacle, const std::string& what, std::uint64_t ticks,
                      Scenario& scenario, MotionScratch& scratch);

/// The motion's keys, into the obstacle's mapping begun.
void WriteMotion(YAML::Emitter& out, const Trajectory& motion);

}  // namespace game
