// Canvas, drawing through the drawing library (canvas_backend.h) opened on first use; PNG via
// stb, GIF via giflib.
#include "engine/canvas.h"

#include <dlfcn.h>
#include <gif_lib.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include "canvas_backend.h"
#include "engine/assert.h"
#include "engine/file_output.h"

namespace engine {

namespace {

// The drawing library's factory. It is looked for beside the program (or the module) that holds
// this code, then where the build put it; opened once per process and never closed.
detail::MakeCanvasBackend DrawingLibrary() {
  static std::once_flag once;
  static detail::MakeCanvasBackend make = nullptr;
  static std::string problem;
  std::call_once(once, [] {
    std::vector<std::string> places;
    Dl_info self{};
    if (::dladdr(reinterpret_cast<void*>(&DrawingLibrary), &self) != 0 &&
        self.dli_fname != nullptr) {
      places.push_back(
          (std::filesystem::path(self.dli_fname).parent_path() / detail::kDrawingLibrary).string());
    }
    places.push_back(DBUGSIM_DRAWING_LIBRARY);
    for (const std::string& place : places) {
      void* library = ::dlopen(place.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (library == nullptr) {
        problem += (problem.empty() ? "" : "; ") + std::string(::dlerror());
        continue;
      }
      make = reinterpret_cast<detail::MakeCanvasBackend>(
          ::dlsym(library, detail::kMakeCanvasBackendSymbol));
      if (make != nullptr) return;
      ::dlclose(library);
      problem += "; " + place + ": no " + detail::kMakeCanvasBackendSymbol;
    }
  });
  if (make == nullptr) {
    throw std::runtime_error(std::string("cannot open the drawing library ") +
                             detail::kDrawingLibrary + ": " + problem);
  }
  return make;
}

}  // namespace

const std::filesystem::path& FontPath() {
  static const std::filesystem::path path = DBUGSIM_FONT_PATH;
  return path;
}

Canvas::Canvas(int width, int height, int supersample) : m_width(width), m_height(height) {
  ENGINE_ASSERT(supersample >= 1);
  if (width <= 0 || height <= 0 ||
      static_cast<long long>(width) * static_cast<long long>(height) > kMaxCanvasPixels) {
    throw std::invalid_argument("a picture of " + std::to_string(width) + " x " +
                                std::to_string(height) + " pixels is beyond the " +
                                std::to_string(kMaxCanvasPixels) + " pixels this dbugsim draws");
  }
  std::string problem;
  m_backend.reset(DrawingLibrary()(width, height, supersample, FontPath().c_str(), &problem));
  if (m_backend == nullptr) throw std::runtime_error(problem);
}

Canvas::~Canvas() = default;

void Canvas::Clear(Colour colour) { m_backend->Clear(colour); }
void Canvas::Clip(Vec2 topLeft, Vec2 bottomRight) { m_backend->Clip(topLeft, bottomRight); }
void Canvas::Unclip() { m_backend->Unclip(); }
void Canvas::FillCircle(Vec2 centre, double radius, Colour colour) {
  m_backend->FillCircle(centre, radius, colour);
}
void Canvas::FillConvex(std::span<const Vec2> vertices, Colour colour) {
  m_backend->FillConvex(vertices, colour);
}
void Canvas::Line(Vec2 from, Vec2 to, double width, Colour colour) {
  m_backend->Line(from, to, width, colour);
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
  m_backend->Text(text, anchor, pointSize, colour, align);
}

Image Canvas::Snapshot() const { return m_backend->Snapshot(); }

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

}  // namespace engine
