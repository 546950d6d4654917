// The shape kinds: one Codec each, and the functions that visit them all.
#include "game/scenario/shapes.h"

#include <optional>
#include <utility>

#include "engine/assert.h"
#include "game/scenario/limits.h"
#include "scenario/kinds.h"
#include "scenario/shape_codec.h"
#include "scenario/yaml_writer.h"

namespace game {

namespace {

using MadeShape = std::variant<engine::Shape, std::string>;

// Everything about one kind of shape. Declared, never defined, for a kind without an entry, so
// that every use below of such a kind fails to compile.
template <class Spec>
struct Codec;

template <>
struct Codec<CircleSpec> {
  static constexpr const char* kName = "circle";
  static std::vector<std::string> Keys() { return {"radius"}; }
  static CircleSpec Read(const MapReader& r, const std::string&) {
    return {r.Size(r.Required("radius"), "radius")};
  }
  static void Write(YAML::Emitter& out, const CircleSpec& s) { Pair(out, "radius", s.radius); }
  static MadeShape Make(const CircleSpec& s) { return engine::CircleShape{s.radius}; }
  static void Numbers(CircleSpec& s, const ShapeNumberField& field) {
    field("radius", s.radius, kMinSize, kMaxMagnitude);
  }
};

template <>
struct Codec<BoxSpec> {
  static constexpr const char* kName = "box";
  static std::vector<std::string> Keys() { return {"width", "height"}; }
  static BoxSpec Read(const MapReader& r, const std::string&) {
    return {r.Size(r.Required("width"), "width"), r.Size(r.Required("height"), "height")};
  }
  static void Write(YAML::Emitter& out, const BoxSpec& s) {
    Pair(out, "width", s.width);
    Pair(out, "height", s.height);
  }
  static MadeShape Make(const BoxSpec& s) { return engine::MakeBox(s.width, s.height); }
  static void Numbers(BoxSpec& s, const ShapeNumberField& field) {
    field("width", s.width, kMinSize, kMaxMagnitude);
    field("height", s.height, kMinSize, kMaxMagnitude);
  }
};

template <>
struct Codec<PolygonSpec> {
  static constexpr const char* kName = "polygon";
  static std::vector<std::string> Keys() { return {"points"}; }
  static PolygonSpec Read(const MapReader& r, const std::string&) {
    return {ReadPoints(r, r.Required("points"), "points")};
  }
  static void Write(YAML::Emitter& out, const PolygonSpec& s) {
    out << YAML::Key << "points" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const engine::Vec2 p : s.points) {
      out << YAML::Flow << YAML::BeginSeq << Number(p.x) << Number(p.y) << YAML::EndSeq;
    }
    out << YAML::EndSeq;
  }
  static MadeShape Make(const PolygonSpec& s) {
    auto polygon = engine::MakePolygon(s.points);
    if (auto* problem = std::get_if<std::string>(&polygon)) return std::move(*problem);
    return std::get<engine::PolygonShape>(std::move(polygon));
  }
  static void Numbers(PolygonSpec&, const ShapeNumberField&) {}  // vertices: in the view
};

template <>
struct Codec<WallSpec> {
  static constexpr const char* kName = "wall";
  static std::vector<std::string> Keys() { return {"from", "to", "thickness"}; }
  static WallSpec Read(const MapReader& r, const std::string& what) {
    const YAML::Node fromNode = r.Required("from");
    WallSpec wall{ReadPoint(r, fromNode, "from"), ReadPoint(r, r.Required("to"), "to"),
                  r.Size(r.Required("thickness"), "thickness")};
    if (engine::Distance(wall.from, wall.to) < kMinSize) {
      r.Fail(fromNode, what + ": a wall needs 'from' and 'to' apart");
    }
    return wall;
  }
  static void Write(YAML::Emitter& out, const WallSpec& s) {
    Point(out, "from", s.from);
    Point(out, "to", s.to);
    Pair(out, "thickness", s.thickness);
  }
  static MadeShape Make(const WallSpec& s) { return engine::MakeWall(s.from, s.to, s.thickness); }
  static void Numbers(WallSpec& s, const ShapeNumberField& field) {
    field("from x", s.from.x, -kMaxMagnitude, kMaxMagnitude);
    field("from y", s.from.y, -kMaxMagnitude, kMaxMagnitude);
    field("to x", s.to.x, -kMaxMagnitude, kMaxMagnitude);
    field("to y", s.to.y, -kMaxMagnitude, kMaxMagnitude);
    field("thickness", s.thickness, kMinSize, kMaxMagnitude);
  }
};

// f(Codec<Kind>{}) for each kind, in order, until f returns true.
template <class F>
bool AnyKind(F&& f) {
  return AnyKindOf<Codec, ShapeSpec>(std::forward<F>(f));
}

template <class Spec>
using CodecOf = Codec<std::decay_t<Spec>>;

}  // namespace

MadeShape MakeShape(const ShapeSpec& spec) {
  return std::visit([](const auto& s) { return CodecOf<decltype(s)>::Make(s); }, spec);
}

const char* ShapeKindName(const ShapeSpec& spec) {
  return std::visit([](const auto& s) { return CodecOf<decltype(s)>::kName; }, spec);
}

std::vector<std::string> ShapeKindNames() {
  std::vector<std::string> names;
  AnyKind([&](auto codec) {
    names.push_back(decltype(codec)::kName);
    return false;
  });
  return names;
}

void ForEachShapeNumber(ShapeSpec& spec, const ShapeNumberField& field) {
  std::visit([&](auto& s) { CodecOf<decltype(s)>::Numbers(s, field); }, spec);
}

std::optional<std::vector<std::string>> ShapeKeys(const std::string& kind) {
  std::optional<std::vector<std::string>> keys;
  AnyKind([&](auto codec) {
    if (kind != decltype(codec)::kName) return false;
    keys = decltype(codec)::Keys();
    return true;
  });
  return keys;
}

ShapeSpec ReadShape(const MapReader& obstacle, const std::string& kind, const std::string& what) {
  std::optional<ShapeSpec> spec;
  AnyKind([&](auto codec) {
    if (kind != decltype(codec)::kName) return false;
    spec = decltype(codec)::Read(obstacle, what);
    return true;
  });
  ENGINE_ASSERT(spec.has_value());  // the caller checked the kind (ShapeKeys)
  return *std::move(spec);
}

void WriteShape(YAML::Emitter& out, const ShapeSpec& spec) {
  out << YAML::Key << "shape" << YAML::Value << ShapeKindName(spec);
  std::visit([&](const auto& s) { CodecOf<decltype(s)>::Write(out, s); }, spec);
}

}  // namespace game
