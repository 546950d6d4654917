// Recorded pedestrian tracks in the ETH/UCY text format (Pellegrini et al., ICCV 2009; Lerner
// et al., Eurographics 2007, as the trajectory-forecasting literature distributes them): one
// row per person per frame, `frame person x y`, separated by tabs or spaces, positions in
// metres in the scene's fixed frame.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "engine/math.h"

namespace game {

/// The largest track file, in bytes (the largest of the five shipped is 0.9 MB).
inline constexpr std::size_t kMaxTrackFileBytes = std::size_t{1} << 26;
/// Seconds per frame number: the files number their frames in steps of 10, 0.4 s apart (the
/// annotations' 2.5 Hz).
inline constexpr double kEthUcyFrameTime = 0.04;

/// One person's track: the times (s, frame x frame time) at which the recording has them, in
/// increasing order, and where they were then.
struct Track {
  long long person = 0;  ///< the file's person id
  std::vector<double> times;
  std::vector<engine::Vec2> positions;
};

/// Every person of a track file, by person id. What real files hold is taken as it is: a
/// person's rows scattered through the file, frames missing for a while, a row given twice
/// (kept once). What is broken is refused with engine::InputError naming the file, the line and
/// the column: a row that is not four numbers, a frame or person that is not a whole number, a
/// position beyond the world, the same person in two places in one frame, or a frame earlier
/// than that person's last.
std::vector<Track> ParseTracks(const std::string& text, const std::string& file,
                               double frameTime = kEthUcyFrameTime);
/// ParseTracks of a file read within kMaxTrackFileBytes.
std::vector<Track> LoadTracks(const std::string& path, double frameTime = kEthUcyFrameTime);

}  // namespace game
