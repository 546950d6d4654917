// Occupancy-grid maps in the ROS map_server format: a YAML file naming a PGM or PNG image.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "engine/math.h"
#include "engine/occupancy_grid.h"

namespace game {

/// The largest map file and image, in bytes.
inline constexpr std::size_t kMaxMapFileBytes = std::size_t{1} << 16;
inline constexpr std::size_t kMaxMapImageBytes = std::size_t{1} << 30;
/// The largest map, in cells (width x height), checked before the image is decoded.
inline constexpr double kMaxMapCells = 1e8;
/// The most rectangles a map's occupied and free cells may merge into, checked before they are
/// built: each costs about 0.4 kB in its tree and Box2D (a 1000 x 1000 checkerboard, 10^6 of
/// them, peaks at 418 MB); real maps merge into thousands.
inline constexpr std::size_t kMaxMapRectangles = 1'000'000;

/// What counts as an obstacle among cells that are neither free nor occupied.
enum class UnknownCells { Occupied, Free };

/// A loaded map.
struct LoadedMap {
  std::shared_ptr<const engine::OccupancyGrid> grid;
  engine::Pose2 origin;     ///< the pose of the lower-left corner of the bottom-left cell
  std::uint32_t crc32 = 0;  ///< of the YAML's and the image's bytes: says if either changed
  std::string imagePath;    ///< the image, as resolved
};

/// Reads a map_server YAML (image, resolution, origin [x, y, yaw], negate, occupied_thresh,
/// free_thresh; mode trinary or scale) and its image. A pixel's occupancy is
/// (255 - value) / 255, or value / 255 with negate: above occupied_thresh it is occupied, below
/// free_thresh free, otherwise unknown. Row 0 of the image is the top of the map. Throws
/// engine::InputError naming the file and the place.
LoadedMap LoadMap(const std::string& path, UnknownCells unknown = UnknownCells::Occupied);

}  // namespace game
