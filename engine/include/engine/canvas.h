// Offscreen 2D drawing through SDL2's software renderer (no display, no GPU), and writing
// the result as PNG or animated GIF. Coordinates are output pixels, y down. SDL lives in the
// drawing library, opened by the first Canvas: programs that never draw never load it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/math.h"

namespace engine {

namespace detail {
class CanvasBackend;
}

/// An sRGB colour with alpha.
struct Colour {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend constexpr bool operator==(Colour, Colour) = default;
};

/// An RGBA image, rows top to bottom.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;

  /// The colour at pixel (x, y).
  Colour At(int x, int y) const {
    const std::size_t i = 4 * (static_cast<std::size_t>(y) * width + x);
    return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
  }
};

/// Where text sits relative to its anchor point.
enum class TextAlign { Left, Centre, Right };

/// The largest picture a Canvas draws, in output pixels (its supersampled surface is larger
/// still); callers check sizes against it to refuse with a message of their own.
inline constexpr long long kMaxCanvasPixels = 16'000'000;

/// A drawing surface. Shapes are drawn at `supersample` times the size and averaged down,
/// which smooths edges; the centre of a shape keeps its exact colour.
class Canvas {
 public:
  /// Throws std::runtime_error if the drawing library, SDL or the font cannot be set up, and
  /// std::invalid_argument for a size that is not positive or above kMaxCanvasPixels.
  Canvas(int width, int height, int supersample = 2);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  int Width() const { return m_width; }
  int Height() const { return m_height; }

  void Clear(Colour colour);
  /// Draws only within the rectangle from topLeft to bottomRight (output pixels) until Unclip.
  void Clip(Vec2 topLeft, Vec2 bottomRight);
  void Unclip();
  void FillCircle(Vec2 centre, double radius, Colour colour);
  /// A filled convex polygon (its vertices in order, either direction).
  void FillConvex(std::span<const Vec2> vertices, Colour colour);
  void Line(Vec2 from, Vec2 to, double width, Colour colour);
  /// A joined line through points (round joins).
  void Polyline(std::span<const Vec2> points, double width, Colour colour);
  /// Text of pointSize (in output pixels) with its top at anchor.y, aligned on anchor.x.
  void Text(const std::string& text, Vec2 anchor, int pointSize, Colour colour,
            TextAlign align = TextAlign::Left);

  /// What has been drawn, at output size.
  Image Snapshot() const;

 private:
  std::unique_ptr<detail::CanvasBackend> m_backend;
  int m_width;
  int m_height;
};

/// The font every picture uses (from Debian's fonts-dejavu-core).
const std::filesystem::path& FontPath();

/// The PNG file of image; none if it cannot be encoded.
std::optional<std::string> EncodePng(const Image& image);

/// Writes image as a PNG, atomically. Throws OutputError.
void WritePng(const std::filesystem::path& path, const Image& image);

/// A looping GIF animation written frame by frame, so memory holds one frame whatever the
/// length; the file appears whole at Finish (see OutputFile). Colours are mapped to a fixed
/// 256-colour palette. Throws OutputError.
class GifWriter {
 public:
  GifWriter(const std::filesystem::path& path, int width, int height, double frameSeconds);
  ~GifWriter();
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;

  /// Appends a frame of the writer's size.
  void Add(const Image& frame);
  /// Ends the animation and puts the file in place.
  void Finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace engine
