// Offscreen drawing with SDL2's software renderer and SDL_ttf; PNG via stb, GIF via giflib.
#include "engine/canvas.h"

#include <SDL.h>
#include <SDL_ttf.h>
#include <gif_lib.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "engine/assert.h"
#include "engine/file_output.h"

namespace engine {

namespace {

SDL_Color ToSdl(Colour c) { return {c.r, c.g, c.b, c.a}; }

// SDL_ttf is initialised once per process and kept: fonts outlive any one canvas.
void InitialiseTtf() {
  static const bool ready = [] {
    if (TTF_Init() != 0) throw std::runtime_error(std::string("SDL_ttf: ") + TTF_GetError());
    return true;
  }();
  (void)ready;
}

}  // namespace

const std::filesystem::path& FontPath() {
  static const std::filesystem::path path = DBUGSIM_FONT_PATH;
  return path;
}

struct Canvas::Impl {
  int scale;
  SDL_Surface* surface = nullptr;
  SDL_Renderer* renderer = nullptr;
  std::map<int, TTF_Font*> fonts;  // by pixel size at the supersampled scale

  ~Impl() {
    for (auto& [size, font] : fonts) TTF_CloseFont(font);
    if (renderer != nullptr) SDL_DestroyRenderer(renderer);
    if (surface != nullptr) SDL_FreeSurface(surface);
  }

  float S(double value) const { return static_cast<float>(value * scale); }

  TTF_Font* Font(int pointSize) {
    const int size = pointSize * scale;
    auto it = fonts.find(size);
    if (it != fonts.end()) return it->second;
    TTF_Font* font = TTF_OpenFont(FontPath().c_str(), size);
    if (font == nullptr) {
      throw std::runtime_error(FontPath().string() + ": cannot open font: " + TTF_GetError());
    }
    return fonts.emplace(size, font).first->second;
  }

  void Triangles(const std::vector<SDL_Vertex>& vertices) {
    SDL_RenderGeometry(renderer, nullptr, vertices.data(), static_cast<int>(vertices.size()),
                       nullptr, 0);
  }

  static SDL_Vertex Vertex(float x, float y, Colour c) { return {{x, y}, ToSdl(c), {0, 0}}; }

  // A filled disc of radius (supersampled pixels) as a fan of triangles.
  void Disc(Vec2 centre, double radius, Colour colour) {
    const int segments = std::clamp(static_cast<int>(radius * 0.8) + 16, 16, 256);
    std::vector<SDL_Vertex> vertices;
    const float cx = S(centre.x), cy = S(centre.y);
    const auto r = static_cast<float>(radius);
    for (int i = 0; i < segments; ++i) {
      const double a0 = 2 * std::numbers::pi * i / segments;
      const double a1 = 2 * std::numbers::pi * (i + 1) / segments;
      vertices.push_back(Vertex(cx, cy, colour));
      vertices.push_back(Vertex(cx + r * static_cast<float>(std::cos(a0)),
                                cy + r * static_cast<float>(std::sin(a0)), colour));
      vertices.push_back(Vertex(cx + r * static_cast<float>(std::cos(a1)),
                                cy + r * static_cast<float>(std::sin(a1)), colour));
    }
    Triangles(vertices);
  }
};

Canvas::Canvas(int width, int height, int supersample)
    : m_impl(std::make_unique<Impl>()), m_width(width), m_height(height) {
  ENGINE_ASSERT(supersample >= 1);
  if (width <= 0 || height <= 0 ||
      static_cast<long long>(width) * static_cast<long long>(height) > kMaxCanvasPixels) {
    throw std::invalid_argument("a picture of " + std::to_string(width) + " x " +
                                std::to_string(height) + " pixels is beyond the " +
                                std::to_string(kMaxCanvasPixels) + " pixels this dbugsim draws");
  }
  InitialiseTtf();
  m_impl->scale = supersample;
  m_impl->surface = SDL_CreateRGBSurfaceWithFormat(0, width * supersample, height * supersample, 32,
                                                   SDL_PIXELFORMAT_RGBA32);
  if (m_impl->surface == nullptr) throw std::runtime_error(std::string("SDL: ") + SDL_GetError());
  m_impl->renderer = SDL_CreateSoftwareRenderer(m_impl->surface);
  if (m_impl->renderer == nullptr) throw std::runtime_error(std::string("SDL: ") + SDL_GetError());
  SDL_SetRenderDrawBlendMode(m_impl->renderer, SDL_BLENDMODE_BLEND);
}

Canvas::~Canvas() = default;

void Canvas::Clear(Colour colour) {
  SDL_SetRenderDrawColor(m_impl->renderer, colour.r, colour.g, colour.b, colour.a);
  SDL_RenderClear(m_impl->renderer);
}

void Canvas::Clip(Vec2 topLeft, Vec2 bottomRight) {
  const double k = m_impl->scale;
  const SDL_Rect rect{static_cast<int>(std::floor(topLeft.x * k)),
                      static_cast<int>(std::floor(topLeft.y * k)),
                      static_cast<int>(std::ceil((bottomRight.x - topLeft.x) * k)),
                      static_cast<int>(std::ceil((bottomRight.y - topLeft.y) * k))};
  SDL_RenderSetClipRect(m_impl->renderer, &rect);
}

void Canvas::Unclip() { SDL_RenderSetClipRect(m_impl->renderer, nullptr); }

void Canvas::FillCircle(Vec2 centre, double radius, Colour colour) {
  m_impl->Disc(centre, radius * m_impl->scale, colour);
}

void Canvas::FillConvex(std::span<const Vec2> vertices, Colour colour) {
  std::vector<SDL_Vertex> fan;
  for (std::size_t i = 1; i + 1 < vertices.size(); ++i) {
    for (const Vec2 v : {vertices[0], vertices[i], vertices[i + 1]}) {
      fan.push_back(Impl::Vertex(m_impl->S(v.x), m_impl->S(v.y), colour));
    }
  }
  if (!fan.empty()) m_impl->Triangles(fan);
}

void Canvas::Line(Vec2 from, Vec2 to, double width, Colour colour) {
  const Vec2 along = to - from;
  const double length = Length(along);
  if (length == 0.0) return;
  const Vec2 normal = (width / 2 / length) * Vec2{-along.y, along.x};
  const Vec2 corners[4] = {from + normal, to + normal, to - normal, from - normal};
  auto v = [&](int i) {
    return Impl::Vertex(m_impl->S(corners[i].x), m_impl->S(corners[i].y), colour);
  };
  m_impl->Triangles({v(0), v(1), v(2), v(0), v(2), v(3)});
}

void Canvas::Polyline(std::span<const Vec2> points, double width, Colour colour) {
  for (std::size_t i = 1; i < points.size(); ++i) Line(points[i - 1], points[i], width, colour);
  if (width > 2.0) {
    for (std::size_t i = 1; i + 1 < points.size(); ++i) FillCircle(points[i], width / 2, colour);
  }
}

void Canvas::Text(const std::string& text, Vec2 anchor, int pointSize, Colour colour,
                  TextAlign align) {
  if (text.empty()) return;
  SDL_Surface* rendered =
      TTF_RenderUTF8_Blended(m_impl->Font(pointSize), text.c_str(), ToSdl(colour));
  if (rendered == nullptr) throw std::runtime_error(std::string("SDL_ttf: ") + TTF_GetError());
  SDL_Texture* texture = SDL_CreateTextureFromSurface(m_impl->renderer, rendered);
  const double width = static_cast<double>(rendered->w) / m_impl->scale;
  const double left = align == TextAlign::Left     ? anchor.x
                      : align == TextAlign::Centre ? anchor.x - width / 2
                                                   : anchor.x - width;
  const SDL_FRect target{m_impl->S(left), m_impl->S(anchor.y), static_cast<float>(rendered->w),
                         static_cast<float>(rendered->h)};
  SDL_RenderCopyF(m_impl->renderer, texture, nullptr, &target);
  SDL_DestroyTexture(texture);
  SDL_FreeSurface(rendered);
}

Image Canvas::Snapshot() const {
  SDL_RenderFlush(m_impl->renderer);
  const SDL_Surface* surface = m_impl->surface;
  const int s = m_impl->scale;
  Image image{m_width, m_height, std::vector<std::uint8_t>(4u * m_width * m_height)};
  const auto* pixels = static_cast<const std::uint8_t*>(surface->pixels);
  for (int y = 0; y < m_height; ++y) {
    for (int x = 0; x < m_width; ++x) {
      unsigned sum[4] = {0, 0, 0, 0};
      for (int dy = 0; dy < s; ++dy) {
        const std::uint8_t* row = pixels + static_cast<std::size_t>(y * s + dy) * surface->pitch;
        for (int dx = 0; dx < s; ++dx) {
          for (int c = 0; c < 4; ++c) sum[c] += row[4 * (x * s + dx) + c];
        }
      }
      for (int c = 0; c < 4; ++c) {
        image.rgba[4 * (static_cast<std::size_t>(y) * m_width + x) + c] =
            static_cast<std::uint8_t>((sum[c] + s * s / 2) / (s * s));
      }
    }
  }
  return image;
}

std::optional<std::string> EncodePng(const Image& image) {
  std::string bytes;
  auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), size);
  };
  if (stbi_write_png_to_func(append, &bytes, image.width, image.height, 4, image.rgba.data(),
                             image.width * 4) == 0) {
    return std::nullopt;
  }
  return bytes;
}

void WritePng(const std::filesystem::path& path, const Image& image) {
  const auto bytes = EncodePng(image);
  if (!bytes) throw OutputError(path.string() + ": cannot encode PNG");
  WriteFileAtomically(path, *bytes);
}

namespace {

// A fixed palette: a 6 x 6 x 6 colour cube and 40 greys, so every frame shares it.
constexpr int kCube = 216;
constexpr int kGreys = 40;

std::uint8_t PaletteIndex(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  const int hi = std::max({r, g, b});
  const int lo = std::min({r, g, b});
  if (hi - lo < 12)
    return static_cast<std::uint8_t>(kCube + ((r + g + b) / 3) * (kGreys - 1) / 255);
  auto level = [](int c) { return (c * 5 + 127) / 255; };
  return static_cast<std::uint8_t>(36 * level(r) + 6 * level(g) + level(b));
}

}  // namespace

struct GifWriter::Impl {
  std::filesystem::path path;
  OutputFile file;
  std::string pending;  // giflib's output since the last flush to the file
  GifFileType* gif = nullptr;
  int width;
  int height;
  int delay;
  std::vector<GifPixelType> line;

  Impl(const std::filesystem::path& target, int w, int h, double frameSeconds)
      : path(target),
        file(target),
        width(w),
        height(h),
        delay(std::max(1, static_cast<int>(std::lround(frameSeconds * 100)))),
        line(static_cast<std::size_t>(w)) {}

  ~Impl() {
    int error = 0;
    if (gif != nullptr) EGifCloseFile(gif, &error);
  }

  [[noreturn]] void Fail(const std::string& what) {
    throw OutputError(path.string() + ": cannot write GIF: " + what);
  }

  // giflib writes through a C callback into `pending`; errors are raised here, in C++.
  void Flush() {
    file.Write(pending);
    pending.clear();
  }
};

GifWriter::GifWriter(const std::filesystem::path& path, int width, int height, double frameSeconds)
    : m_impl(std::make_unique<Impl>(path, width, height, frameSeconds)) {
  Impl& impl = *m_impl;
  auto output = [](GifFileType* gif, const GifByteType* data, int size) {
    static_cast<std::string*>(gif->UserData)->append(reinterpret_cast<const char*>(data), size);
    return size;
  };
  int error = 0;
  impl.gif = EGifOpen(&impl.pending, output, &error);
  if (impl.gif == nullptr) impl.Fail(GifErrorString(error));
  GifColorType colours[256];
  for (int i = 0; i < kCube; ++i) {
    colours[i] = {static_cast<GifByteType>(i / 36 * 51), static_cast<GifByteType>(i / 6 % 6 * 51),
                  static_cast<GifByteType>(i % 6 * 51)};
  }
  for (int i = 0; i < kGreys; ++i) {
    const auto grey = static_cast<GifByteType>(i * 255 / (kGreys - 1));
    colours[kCube + i] = {grey, grey, grey};
  }
  ColorMapObject* map = GifMakeMapObject(256, colours);
  EGifSetGifVersion(impl.gif, true);
  const int status = EGifPutScreenDesc(impl.gif, width, height, 8, 0, map);
  GifFreeMapObject(map);
  if (status == GIF_ERROR) impl.Fail("screen");
  // NETSCAPE2.0: loop forever.
  const GifByteType loop[3] = {1, 0, 0};
  if (EGifPutExtensionLeader(impl.gif, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
      EGifPutExtensionBlock(impl.gif, 11, "NETSCAPE2.0") == GIF_ERROR ||
      EGifPutExtensionBlock(impl.gif, 3, loop) == GIF_ERROR ||
      EGifPutExtensionTrailer(impl.gif) == GIF_ERROR) {
    impl.Fail("loop extension");
  }
  impl.Flush();
}

GifWriter::~GifWriter() = default;

void GifWriter::Add(const Image& frame) {
  Impl& impl = *m_impl;
  if (frame.width != impl.width || frame.height != impl.height) impl.Fail("frames differ in size");
  const GifByteType control[4] = {0, static_cast<GifByteType>(impl.delay & 0xff),
                                  static_cast<GifByteType>(impl.delay >> 8), 0};
  if (EGifPutExtension(impl.gif, GRAPHICS_EXT_FUNC_CODE, 4, control) == GIF_ERROR ||
      EGifPutImageDesc(impl.gif, 0, 0, impl.width, impl.height, false, nullptr) == GIF_ERROR) {
    impl.Fail("frame");
  }
  for (int y = 0; y < impl.height; ++y) {
    for (int x = 0; x < impl.width; ++x) {
      const Colour c = frame.At(x, y);
      impl.line[x] = PaletteIndex(c.r, c.g, c.b);
    }
    if (EGifPutLine(impl.gif, impl.line.data(), impl.width) == GIF_ERROR) impl.Fail("line");
  }
  impl.Flush();
}

void GifWriter::Finish() {
  Impl& impl = *m_impl;
  int error = 0;
  GifFileType* gif = impl.gif;
  impl.gif = nullptr;
  if (EGifCloseFile(gif, &error) == GIF_ERROR) impl.Fail(GifErrorString(error));
  impl.Flush();
  impl.file.Commit();
}

void WriteGif(const std::filesystem::path& path, std::span<const Image> frames,
              double frameSeconds) {
  if (frames.empty()) throw OutputError(path.string() + ": no frames to write");
  GifWriter writer(path, frames[0].width, frames[0].height, frameSeconds);
  for (const Image& frame : frames) writer.Add(frame);
  writer.Finish();
}

}  // namespace engine
