// Reading ETH/UCY track files (game/scenario/track_file.h).
#include "game/scenario/track_file.h"

#include <charconv>
#include <cmath>
#include <map>
#include <string_view>

#include "engine/decimal.h"
#include "engine/file_input.h"
#include "engine/input_error.h"
#include "game/scenario/limits.h"

namespace game {

namespace {

struct Field {
  std::string_view text;
  int column = 0;  // 1-based
};

// The whitespace-separated fields of a line.
std::vector<Field> Split(std::string_view line) {
  std::vector<Field> fields;
  std::size_t at = 0;
  while (at < line.size()) {
    while (at < line.size() && (line[at] == ' ' || line[at] == '\t' || line[at] == '\r')) ++at;
    const std::size_t start = at;
    while (at < line.size() && line[at] != ' ' && line[at] != '\t' && line[at] != '\r') ++at;
    if (at > start) fields.push_back({line.substr(start, at - start), static_cast<int>(start) + 1});
  }
  return fields;
}

// Where a person was last seen, for the checks of its next row.
struct Last {
  long long frame = 0;
  engine::Vec2 position;
  int line = 0;
};

}  // namespace

std::vector<Track> ParseTracks(const std::string& text, const std::string& file, double frameTime) {
  std::map<long long, Track> tracks;
  std::map<long long, Last> last;
  std::size_t begin = 0;
  int line = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string_view row(text.data() + begin, end - begin);
    begin = end + 1;
    ++line;
    const std::vector<Field> fields = Split(row);
    if (fields.empty()) continue;  // a blank line
    const auto fail = [&](int column, const std::string& problem) {
      throw engine::InputError(file, line, column, problem);
    };
    if (fields.size() != 4) {
      fail(fields.front().column, "a row is 4 numbers (frame, person, x, y), this one has " +
                                      std::to_string(fields.size()) + " fields");
    }
    double values[4];
    static const char* const kNames[] = {"frame", "person", "x", "y"};
    for (int k = 0; k < 4; ++k) {
      const Field& field = fields[static_cast<std::size_t>(k)];
      const char* first = field.text.data();
      const char* stop = first + field.text.size();
      const auto [ptr, error] = std::from_chars(first, stop, values[k]);
      if (error != std::errc() || ptr != stop || !std::isfinite(values[k])) {
        fail(field.column, std::string("the ") + kNames[k] + " must be a number, got '" +
                               std::string(field.text) + "'");
      }
    }
    for (int k = 0; k < 2; ++k) {
      if (values[k] != std::floor(values[k]) || std::abs(values[k]) > 1e15) {
        fail(fields[static_cast<std::size_t>(k)].column,
             std::string("the ") + kNames[k] + " must be a whole number, got '" +
                 std::string(fields[static_cast<std::size_t>(k)].text) + "'");
      }
    }
    for (int k = 2; k < 4; ++k) {
      if (std::abs(values[k]) > kMaxMagnitude) {
        fail(fields[static_cast<std::size_t>(k)].column,
             std::string("the ") + kNames[k] + " must be between -" +
                 engine::ShortestDecimal(kMaxMagnitude) + " and " +
                 engine::ShortestDecimal(kMaxMagnitude) + " m, got " +
                 std::string(fields[static_cast<std::size_t>(k)].text));
      }
    }
    const auto frame = static_cast<long long>(values[0]);
    const auto person = static_cast<long long>(values[1]);
    const engine::Vec2 at{values[2], values[3]};
    if (const auto seen = last.find(person); seen != last.end()) {
      const Last& before = seen->second;
      if (frame == before.frame) {
        if (at == before.position) continue;  // the same row again
        fail(fields[0].column, "person " + std::to_string(person) + " is in two places in frame " +
                                   std::to_string(frame) + " (line " + std::to_string(before.line) +
                                   " has them elsewhere)");
      }
      if (frame < before.frame) {
        fail(fields[0].column, "person " + std::to_string(person) + "'s frame " +
                                   std::to_string(frame) + " comes after their frame " +
                                   std::to_string(before.frame) + " (line " +
                                   std::to_string(before.line) + "): time goes backwards");
      }
    }
    last[person] = {frame, at, line};
    Track& track = tracks[person];
    track.person = person;
    track.times.push_back(static_cast<double>(frame) * frameTime);
    track.positions.push_back(at);
  }
  std::vector<Track> result;
  result.reserve(tracks.size());
  for (auto& [person, track] : tracks) result.push_back(std::move(track));
  return result;
}

std::vector<Track> LoadTracks(const std::string& path, double frameTime) {
  return ParseTracks(engine::ReadFileBounded(path, kMaxTrackFileBytes, "track file"), path,
                     frameTime);
}

}  // namespace game
