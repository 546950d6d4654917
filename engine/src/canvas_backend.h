// What a Canvas draws through, implemented by the drawing library (sdl_canvas.cpp, built as
// libdbugsim_draw.so) so that only programs that draw load SDL: the library is opened on the
// first Canvas. Coordinates and sizes as Canvas's.
#pragma once

#include <span>
#include <string>

#include "engine/canvas.h"

namespace engine::detail {

class CanvasBackend {
 public:
  virtual ~CanvasBackend() = default;
  virtual void Clear(Colour colour) = 0;
  virtual void Clip(Vec2 topLeft, Vec2 bottomRight) = 0;
  virtual void Unclip() = 0;
  virtual void FillCircle(Vec2 centre, double radius, Colour colour) = 0;
  virtual void FillConvex(std::span<const Vec2> vertices, Colour colour) = 0;
  virtual void Line(Vec2 from, Vec2 to, double width, Colour colour) = 0;
  virtual void Text(const std::string& text, Vec2 anchor, int pointSize, Colour colour,
                    TextAlign align) = 0;
  virtual Image Snapshot() const = 0;
};

/// The library's one entry point: a backend of width x height output pixels drawn at
/// supersample times the size with the font at fontPath, or null with the problem in *error.
using MakeCanvasBackend = CanvasBackend* (*)(int width, int height, int supersample,
                                             const char* fontPath, std::string* error);
inline constexpr char kMakeCanvasBackendSymbol[] = "dbugsim_make_canvas_backend";
inline constexpr char kDrawingLibrary[] = "libdbugsim_draw.so";

}  // namespace engine::detail
