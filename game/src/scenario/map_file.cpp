// ROS map_server maps: the YAML through the scenario reader, the image through stb_image.
#include "game/scenario/map_file.h"

#include <stb/stb_image.h>
#include <zlib.h>

#include <filesystem>

#include "engine/file_input.h"
#include "scenario/yaml_reader.h"

namespace game {

namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxMapYamlBytes = 1u << 16;
constexpr std::size_t kMaxImageBytes = std::size_t{1} << 30;

std::uint32_t Crc(std::uint32_t crc, const std::string& bytes) {
  return static_cast<std::uint32_t>(
      crc32(crc, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size())));
}

bool IsPng(const std::string& bytes) { return bytes.starts_with("\x89PNG\r\n\x1a\n"); }
// stb_image reads binary PGM (P5); ASCII PGM (P2) it does not.
bool IsPgm(const std::string& bytes) { return bytes.starts_with("P5"); }

}  // namespace

LoadedMap LoadMap(const std::string& path, UnknownCells unknown) {
  const std::string text = engine::ReadFileBounded(path, kMaxMapYamlBytes, "map file");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& error) {
    throw engine::InputError(path, error.mark.line + 1, error.mark.column + 1, error.msg);
  }
  if (!root.IsMap()) throw engine::InputError(path, 1, 1, "a map file must be a mapping");
  const MapReader map(
      root, path, "the map",
      {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"});
  const YAML::Node imageNode = map.Required("image");
  const double resolution = map.Size(map.Required("resolution"), "resolution");
  const YAML::Node originNode = map.Required("origin");
  if (!originNode.IsSequence() || originNode.size() != 3) {
    map.Fail(originNode, "'origin' must be [x, y, yaw]");
  }
  LoadedMap loaded;
  loaded.origin = {map.Coordinate(originNode[0], "origin"), map.Coordinate(originNode[1], "origin"),
                   engine::WrapAngle(map.Coordinate(originNode[2], "origin"))};
  const YAML::Node negateNode = map.Required("negate");
  const long long negate = map.Integer(negateNode, "negate");
  if (negate != 0 && negate != 1) map.Fail(negateNode, "'negate' must be 0 or 1");
  auto threshold = [&](const char* key) {
    const YAML::Node node = map.Required(key);
    const double value = map.Finite(node, key);
    if (value < 0.0 || value > 1.0) {
      map.Fail(node, std::string("'") + key + "' must be between 0 and 1, got " + node.Scalar());
    }
    return value;
  };
  const double occupiedThreshold = threshold("occupied_thresh");
  const double freeThreshold = threshold("free_thresh");
  if (freeThreshold > occupiedThreshold) {
    map.Fail(map.Required("free_thresh"), "'free_thresh' must not be above 'occupied_thresh'");
  }
  if (const YAML::Node mode = map.Optional("mode"); mode.IsDefined()) {
    // trinary and scale classify cells alike (only their costs differ); raw is not occupancy.
    map.Choice(mode, "mode", {"trinary", "scale"});
  }

  // The image, relative to the map file as map_server reads it.
  const std::string imageName = map.Text(imageNode, "image");
  fs::path image = imageName;
  if (image.is_relative()) image = fs::path(path).parent_path() / image;
  loaded.imagePath = image.string();
  std::error_code error;
  if (!fs::is_regular_file(image, error)) {
    map.Fail(imageNode, "image '" + imageName + "' does not exist (looked for " +
                            image.lexically_normal().string() + ")");
  }
  const std::string bytes = engine::ReadFileBounded(image, kMaxImageBytes, "map image");
  if (!IsPng(bytes) && !IsPgm(bytes)) {
    map.Fail(imageNode, "image '" + imageName + "' is not a PNG or a binary PGM (P5) image");
  }
  int width = 0, height = 0, channels = 0;
  const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
  const int size = static_cast<int>(bytes.size());
  if (stbi_info_from_memory(data, size, &width, &height, &channels) == 0) {
    map.Fail(imageNode, "image '" + imageName + "' cannot be read: " + stbi_failure_reason());
  }
  const double cells = static_cast<double>(width) * static_cast<double>(height);
  if (cells > kMaxMapCells) {
    map.Fail(imageNode, "image '" + imageName + "' is " + std::to_string(width) + " x " +
                            std::to_string(height) + " cells, more than the limit of " +
                            Show(kMaxMapCells) + " cells");
  }
  stbi_uc* pixels = stbi_load_from_memory(data, size, &width, &height, &channels, 0);
  if (pixels == nullptr) {
    map.Fail(imageNode, "image '" + imageName + "' cannot be read: " + stbi_failure_reason());
  }
  // map_server: the mean of the colour channels (an alpha channel is left out), top row first.
  const int colours = channels == 2 || channels == 4 ? channels - 1 : channels;
  const std::size_t w = static_cast<std::size_t>(width), h = static_cast<std::size_t>(height);
  std::vector<std::uint8_t> occupied(w * h, 0);
  for (std::size_t row = 0; row < h; ++row) {
    for (std::size_t i = 0; i < w; ++i) {
      const stbi_uc* pixel = pixels + (row * w + i) * static_cast<std::size_t>(channels);
      double value = 0.0;
      for (int c = 0; c < colours; ++c) value += pixel[c];
      value /= colours;
      const double occupancy = negate != 0 ? value / 255.0 : (255.0 - value) / 255.0;
      const bool isOccupied = occupancy > occupiedThreshold;
      const bool isFree = occupancy < freeThreshold;
      occupied[(h - 1 - row) * w + i] =
          isOccupied || (!isFree && unknown == UnknownCells::Occupied) ? 1 : 0;
    }
  }
  stbi_image_free(pixels);
  loaded.grid =
      std::make_shared<const engine::OccupancyGrid>(w, h, resolution, std::move(occupied));
  loaded.crc32 = Crc(Crc(0, text), bytes);
  return loaded;
}

}  // namespace game
