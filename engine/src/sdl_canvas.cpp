// The drawing library (libdbugsim_draw.so): Canvas's backend on SDL2's software renderer and
// SDL_ttf. Only programs that draw open it, so only they load SDL (canvas_backend.h).
#include <SDL.h>
#include <SDL_ttf.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "canvas_backend.h"

namespace engine {

namespace {

SDL_Color ToSdl(Colour c) { return {c.r, c.g, c.b, c.a}; }

// SDL_ttf is initialised once per process and kept: fonts outlive any one canvas.
bool InitialiseTtf(std::string* error) {
  static const bool ready = TTF_Init() == 0;
  if (!ready) *error = std::string("SDL_ttf: ") + TTF_GetError();
  return ready;
}

class SdlCanvas final : public detail::CanvasBackend {
 public:
  SdlCanvas(int width, int height, int scale, std::string fontPath)
      : m_width(width), m_height(height), m_scale(scale), m_fontPath(std::move(fontPath)) {}

  ~SdlCanvas() override {
    for (auto& [size, font] : m_fonts) TTF_CloseFont(font);
    if (m_renderer != nullptr) SDL_DestroyRenderer(m_renderer);
    if (m_surface != nullptr) SDL_FreeSurface(m_surface);
  }

  bool Open(std::string* error) {
    m_surface = SDL_CreateRGBSurfaceWithFormat(0, m_width * m_scale, m_height * m_scale, 32,
                                               SDL_PIXELFORMAT_RGBA32);
    if (m_surface != nullptr) m_renderer = SDL_CreateSoftwareRenderer(m_surface);
    if (m_renderer == nullptr) {
      *error = std::string("SDL: ") + SDL_GetError();
      return false;
    }
    SDL_SetRenderDrawBlendMode(m_renderer, SDL_BLENDMODE_BLEND);
    return true;
  }

  void Clear(Colour colour) override {
    SDL_SetRenderDrawColor(m_renderer, colour.r, colour.g, colour.b, colour.a);
    SDL_RenderClear(m_renderer);
  }

  void Clip(Vec2 topLeft, Vec2 bottomRight) override {
    const double k = m_scale;
    const SDL_Rect rect{static_cast<int>(std::floor(topLeft.x * k)),
                        static_cast<int>(std::floor(topLeft.y * k)),
                        static_cast<int>(std::ceil((bottomRight.x - topLeft.x) * k)),
                        static_cast<int>(std::ceil((bottomRight.y - topLeft.y) * k))};
    SDL_RenderSetClipRect(m_renderer, &rect);
  }

  void Unclip() override { SDL_RenderSetClipRect(m_renderer, nullptr); }

  void FillCircle(Vec2 centre, double radius, Colour colour) override {
    Disc(centre, radius * m_scale, colour);
  }

  void FillConvex(std::span<const Vec2> vertices, Colour colour) override {
    std::vector<SDL_Vertex> fan;
    for (std::size_t i = 1; i + 1 < vertices.size(); ++i) {
      for (const Vec2 v : {vertices[0], vertices[i], vertices[i + 1]}) {
        fan.push_back(Vertex(S(v.x), S(v.y), colour));
      }
    }
    if (!fan.empty()) Triangles(fan);
  }

  void Line(Vec2 from, Vec2 to, double width, Colour colour) override {
    const Vec2 along = to - from;
    const double length = Length(along);
    if (length == 0.0) return;
    const Vec2 normal = (width / 2 / length) * Vec2{-along.y, along.x};
    const Vec2 corners[4] = {from + normal, to + normal, to - normal, from - normal};
    auto v = [&](int i) { return Vertex(S(corners[i].x), S(corners[i].y), colour); };
    Triangles({v(0), v(1), v(2), v(0), v(2), v(3)});
  }

  void Text(const std::string& text, Vec2 anchor, int pointSize, Colour colour,
            TextAlign align) override {
    SDL_Surface* rendered = TTF_RenderUTF8_Blended(Font(pointSize), text.c_str(), ToSdl(colour));
    if (rendered == nullptr) throw std::runtime_error(std::string("SDL_ttf: ") + TTF_GetError());
    SDL_Texture* texture = SDL_CreateTextureFromSurface(m_renderer, rendered);
    const double width = static_cast<double>(rendered->w) / m_scale;
    const double left = align == TextAlign::Left     ? anchor.x
                        : align == TextAlign::Centre ? anchor.x - width / 2
                                                     : anchor.x - width;
    const SDL_FRect target{S(left), S(anchor.y), static_cast<float>(rendered->w),
                           static_cast<float>(rendered->h)};
    SDL_RenderCopyF(m_renderer, texture, nullptr, &target);
    SDL_DestroyTexture(texture);
    SDL_FreeSurface(rendered);
  }

  Image Snapshot() const override {
    SDL_RenderFlush(m_renderer);
    const int s = m_scale;
    Image image{m_width, m_height, std::vector<std::uint8_t>(4u * m_width * m_height)};
    const auto* pixels = static_cast<const std::uint8_t*>(m_surface->pixels);
    for (int y = 0; y < m_height; ++y) {
      for (int x = 0; x < m_width; ++x) {
        unsigned sum[4] = {0, 0, 0, 0};
        for (int dy = 0; dy < s; ++dy) {
          const std::uint8_t* row =
              pixels + static_cast<std::size_t>(y * s + dy) * m_surface->pitch;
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

 private:
  float S(double value) const { return static_cast<float>(value * m_scale); }

  TTF_Font* Font(int pointSize) {
    const int size = pointSize * m_scale;
    auto it = m_fonts.find(size);
    if (it != m_fonts.end()) return it->second;
    TTF_Font* font = TTF_OpenFont(m_fontPath.c_str(), size);
    if (font == nullptr) {
      throw std::runtime_error(m_fontPath + ": cannot open font: " + TTF_GetError());
    }
    return m_fonts.emplace(size, font).first->second;
  }

  void Triangles(const std::vector<SDL_Vertex>& vertices) {
    SDL_RenderGeometry(m_renderer, nullptr, vertices.data(), static_cast<int>(vertices.size()),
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

  int m_width, m_height, m_scale;
  std::string m_fontPath;
  SDL_Surface* m_surface = nullptr;
  SDL_Renderer* m_renderer = nullptr;
  std::map<int, TTF_Font*> m_fonts;  // by pixel size at the supersampled scale
};

}  // namespace

}  // namespace engine

extern "C" __attribute__((visibility("default"))) engine::detail::CanvasBackend*
dbugsim_make_canvas_backend(int width, int height, int supersample, const char* fontPath,
                            std::string* error) {
  if (!engine::InitialiseTtf(error)) return nullptr;
  auto canvas = std::make_unique<engine::SdlCanvas>(width, height, supersample, fontPath);
  if (!canvas->Open(error)) return nullptr;
  return canvas.release();
}
