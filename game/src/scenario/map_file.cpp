// ROS map_server maps: the YAML through the scenario reader, a PNG through stb_image, a binary
// PGM read here.
#include "game/scenario/map_file.h"

#include <stb/stb_image.h>
#include <zlib.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "engine/file_input.h"
#include "scenario/yaml_reader.h"

namespace game {

namespace {

namespace fs = std::filesystem;

std::uint32_t Crc(std::uint32_t crc, const std::string& bytes) {
  return static_cast<std::uint32_t>(
      crc32(crc, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size())));
}

bool IsPng(const std::string& bytes) { return bytes.starts_with("\x89PNG\r\n\x1a\n"); }
bool IsPgm(const std::string& bytes) { return bytes.starts_with("P5"); }

// A binary PGM's header (Netpbm's pgm(5)): "P5", width, height and maxval in decimal, separated
// by whitespace and comments (# to the end of the line), then one whitespace character and the
// raster: width x height samples, one byte each below a maxval of 256, else two, most
// significant first.
struct PgmHeader {
  std::size_t width = 0, height = 0;
  unsigned maxval = 0;
  std::size_t raster = 0;  // where the samples start
  std::size_t SampleBytes() const { return maxval < 256 ? 1 : 2; }
};

// The header, or what is wrong with it.
std::variant<PgmHeader, std::string> ReadPgmHeader(const std::string& bytes) {
  std::size_t at = 2;  // after "P5"
  const auto space = [](char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
  };
  // A number after whitespace and comments; at least one whitespace character before it.
  const auto number = [&](const char* what,
                          std::uint64_t most) -> std::variant<std::uint64_t, std::string> {
    const std::size_t before = at;
    while (at < bytes.size() && (space(bytes[at]) || bytes[at] == '#')) {
      if (bytes[at] == '#') {
        while (at < bytes.size() && bytes[at] != '\n' && bytes[at] != '\r') ++at;
      } else {
        ++at;
      }
    }
    if (at == before) return std::string("its header needs whitespace before the ") + what;
    if (at == bytes.size() || bytes[at] < '0' || bytes[at] > '9') {
      return std::string("its header has no ") + what;
    }
    std::uint64_t value = 0;
    while (at < bytes.size() && bytes[at] >= '0' && bytes[at] <= '9') {
      value = value * 10 + static_cast<std::uint64_t>(bytes[at++] - '0');
      if (value > most) {
        return std::string("its ") + what + " is more than " + std::to_string(most);
      }
    }
    return value;
  };
  PgmHeader header;
  std::uint64_t values[3];
  const char* names[3] = {"width", "height", "maxval"};
  // Any width or height past the cell limit is refused by it; maxval is at most 65535 (pgm(5)).
  const std::uint64_t most[3] = {std::uint64_t{1} << 40, std::uint64_t{1} << 40, 65535};
  for (int k = 0; k < 3; ++k) {
    auto read = number(names[k], most[k]);
    if (auto* problem = std::get_if<std::string>(&read)) return *problem;
    values[k] = std::get<std::uint64_t>(read);
    if (values[k] == 0) return std::string("its ") + names[k] + " is 0";
  }
  if (at == bytes.size() || !space(bytes[at])) {
    return std::string("its header must end in one whitespace character after the maxval");
  }
  header.width = static_cast<std::size_t>(values[0]);
  header.height = static_cast<std::size_t>(values[1]);
  header.maxval = static_cast<unsigned>(values[2]);
  header.raster = at + 1;
  return header;
}

// Cells from samples as map_server reads them: a pixel's value is the mean of its colour
// channels (an alpha channel is left out) over maxval; its occupancy that (negate) or one less
// it; top row first. sample(k) is the k-th sample of the image.
template <class Sample>
std::vector<std::uint8_t> Occupancy(std::size_t w, std::size_t h, int channels, double maxval,
                                    bool negate, double occupiedThreshold, double freeThreshold,
                                    UnknownCells unknown, const Sample& sample) {
  const int colours = channels == 2 || channels == 4 ? channels - 1 : channels;
  std::vector<std::uint8_t> occupied(w * h, 0);
  for (std::size_t row = 0; row < h; ++row) {
    for (std::size_t i = 0; i < w; ++i) {
      const std::size_t first = (row * w + i) * static_cast<std::size_t>(channels);
      double value = 0.0;
      for (int c = 0; c < colours; ++c) value += sample(first + static_cast<std::size_t>(c));
      value /= colours;
      const double occupancy = negate ? value / maxval : (maxval - value) / maxval;
      const bool isOccupied = occupancy > occupiedThreshold;
      const bool isFree = occupancy < freeThreshold;
      occupied[(h - 1 - row) * w + i] =
          isOccupied || (!isFree && unknown == UnknownCells::Occupied) ? 1 : 0;
    }
  }
  return occupied;
}

}  // namespace

LoadedMap LoadMap(const std::string& path, UnknownCells unknown) {
  const std::string text = engine::ReadFileBounded(path, kMaxMapFileBytes, "map file");
  const YAML::Node root = LoadYaml(text, path);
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
  const std::string bytes = engine::ReadFileBounded(image, kMaxMapImageBytes, "map image");
  if (!IsPng(bytes) && !IsPgm(bytes)) {
    map.Fail(imageNode, "image '" + imageName + "' is not a PNG or a binary PGM (P5) image");
  }
  const auto tooLarge = [&](std::uint64_t width, std::uint64_t height) {
    if (static_cast<double>(width) * static_cast<double>(height) > kMaxMapCells) {
      map.Fail(imageNode, "image '" + imageName + "' is " + std::to_string(width) + " x " +
                              std::to_string(height) + " cells, more than the limit of " +
                              Show(kMaxMapCells) + " cells");
    }
    // A map is a shape: its sides are sizes, so that it stays where the physics world is exact.
    const double side = static_cast<double>(std::max(width, height)) * resolution;
    if (side > kMaxMagnitude) {
      map.Fail(imageNode, "image '" + imageName + "' is " + std::to_string(width) + " x " +
                              std::to_string(height) + " cells of " + Show(resolution) +
                              " m, a side of " + Show(side) + " m, more than the limit of " +
                              Show(kMaxMagnitude) + " m");
    }
  };
  std::size_t w = 0, h = 0;
  std::vector<std::uint8_t> occupied;
  if (IsPgm(bytes)) {
    // Read here rather than by stb_image, which reads 16-bit samples least significant byte
    // first, does not scale by maxval and does not check that the raster is all there.
    auto read = ReadPgmHeader(bytes);
    if (const auto* problem = std::get_if<std::string>(&read)) {
      map.Fail(imageNode, "image '" + imageName + "' is not a valid binary PGM: " + *problem);
    }
    const PgmHeader header = std::get<PgmHeader>(read);
    tooLarge(header.width, header.height);
    w = header.width;
    h = header.height;
    const std::size_t needed = w * h * header.SampleBytes();
    if (bytes.size() - header.raster < needed) {
      map.Fail(imageNode, "image '" + imageName + "' ends after " +
                              std::to_string(bytes.size() - header.raster) + " of the " +
                              std::to_string(needed) + " bytes of samples its header gives (" +
                              std::to_string(w) + " x " + std::to_string(h) + ", maxval " +
                              std::to_string(header.maxval) + ")");
    }
    const auto* raster = reinterpret_cast<const unsigned char*>(bytes.data() + header.raster);
    const auto classify = [&](const auto& sample) {
      return Occupancy(w, h, 1, header.maxval, negate != 0, occupiedThreshold, freeThreshold,
                       unknown, sample);
    };
    occupied = header.SampleBytes() == 1
                   ? classify([&](std::size_t k) { return static_cast<double>(raster[k]); })
                   : classify([&](std::size_t k) {
                       return static_cast<double>(raster[2 * k] << 8 | raster[2 * k + 1]);
                     });
  } else {
    int width = 0, height = 0, channels = 0;
    const auto* data = reinterpret_cast<const stbi_uc*>(bytes.data());
    const int size = static_cast<int>(bytes.size());
    if (stbi_info_from_memory(data, size, &width, &height, &channels) == 0) {
      map.Fail(imageNode, "image '" + imageName + "' cannot be read: " + stbi_failure_reason());
    }
    tooLarge(static_cast<std::uint64_t>(width), static_cast<std::uint64_t>(height));
    // 8 bits a sample (stb_image scales 16-bit PNGs down); it refuses data cut off or corrupt.
    stbi_uc* pixels = stbi_load_from_memory(data, size, &width, &height, &channels, 0);
    if (pixels == nullptr) {
      map.Fail(imageNode, "image '" + imageName + "' cannot be read: " + stbi_failure_reason());
    }
    w = static_cast<std::size_t>(width);
    h = static_cast<std::size_t>(height);
    occupied = Occupancy(w, h, channels, 255.0, negate != 0, occupiedThreshold, freeThreshold,
                         unknown, [&](std::size_t k) { return static_cast<double>(pixels[k]); });
    stbi_image_free(pixels);
  }
  // What the grid will take is its rectangles' (and their trees' and fixtures'), not its cells':
  // a checkerboard within the cell limit would exhaust memory.
  const std::size_t rectangles = engine::MergedRectangleCount(occupied, w, h, 1) +
                                 engine::MergedRectangleCount(occupied, w, h, 0);
  if (rectangles > kMaxMapRectangles) {
    map.Fail(imageNode, "image '" + imageName + "' merges into " + std::to_string(rectangles) +
                            " rectangles of occupied and free cells, more than the limit of " +
                            std::to_string(kMaxMapRectangles) +
                            " (a map this patchy is noise, not walls)");
  }
  loaded.grid =
      std::make_shared<const engine::OccupancyGrid>(w, h, resolution, std::move(occupied));
  loaded.crc32 = Crc(Crc(0, text), bytes);
  return loaded;
}

}  // namespace game
