// Expressions of t compiled by muparser, and waypoint paths.
#include "game/trajectory.h"

#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <string>

namespace game {

namespace {

// muparser treats `=` as assignment; a motion expression must not change anything.
int FindAssignment(const std::string& text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '=') continue;
    const char before = i > 0 ? text[i - 1] : ' ';
    const char after = i + 1 < text.size() ? text[i + 1] : ' ';
    if (after == '=' || before == '=' || before == '<' || before == '>' || before == '!') continue;
    return static_cast<int>(i);
  }
  return -1;
}

// The caller names the place, so drop muparser's own trailing "at position N".
std::string WithoutPosition(const std::string& message) {
  std::size_t cut = message.size();
  for (const char* marker :
       {" found at position ", " at expression position ", " at position ", " (position: "}) {
    cut = std::min(cut, message.find(marker));
  }
  return message.substr(0, cut);
}

}  // namespace

struct Expression::Impl {
  struct Compiled {
    double t = 0.0;  // the parser reads t through a pointer to this
    mu::Parser parser;
  };
  std::string text;
  std::optional<double> constant;      // the value of an expression that does not read t
  std::unique_ptr<Compiled> compiled;  // the parser of one that does

  explicit Impl(std::string source) : text(std::move(source)) {
    if (const int at = FindAssignment(text); at >= 0) {
      throw ExpressionError(at, "assignment is not allowed in a motion expression");
    }
    try {
      compiled = Compile(text);
      // Evaluated once, as it is the same each time (no muparser function has a state); its
      // copies need no parser then.
      if (compiled->parser.GetUsedVar().empty()) {
        constant = compiled->parser.Eval();
        compiled.reset();
      }
    } catch (const mu::Parser::exception_type& error) {
      throw ExpressionError(std::max(0, error.GetPos()), WithoutPosition(error.GetMsg()));
    }
  }
  // A copy compiles what compiled already.
  Impl(const Impl& other)
      : text(other.text), constant(other.constant), compiled(constant ? nullptr : Compile(text)) {}

  static std::unique_ptr<Compiled> Compile(const std::string& text) {
    auto compiled = std::make_unique<Compiled>();
    mu::Parser& parser = compiled->parser;
    parser.DefineVar("t", &compiled->t);
    parser.DefineConst("pi", std::numbers::pi);
    parser.SetExpr(text);
    parser.Eval();  // muparser compiles lazily: force it so errors surface here
    if (parser.GetNumResults() != 1) {
      throw ExpressionError(
          0, "expected one expression, found " + std::to_string(parser.GetNumResults()));
    }
    return compiled;
  }
};

Expression::Expression(const std::string& text) : m_impl(std::make_unique<Impl>(text)) {}
Expression::Expression(const Expression& other) : m_impl(std::make_unique<Impl>(*other.m_impl)) {}
Expression& Expression::operator=(const Expression& other) {
  if (this != &other) m_impl = std::make_unique<Impl>(*other.m_impl);
  return *this;
}
Expression::Expression(Expression&&) noexcept = default;
Expression& Expression::operator=(Expression&&) noexcept = default;
Expression::~Expression() = default;

double Expression::Evaluate(double t) const {
  if (m_impl->constant) return *m_impl->constant;
  m_impl->compiled->t = t;
  return m_impl->compiled->parser.Eval();
}

const std::string& Expression::Text() const { return m_impl->text; }

engine::Vec2 WaypointPath::At(double t) const {
  // The points in the order they are reached: forward, then back for ping-pong or round to the
  // first for a loop; each leg is driven in its length / speed and followed by the wait.
  const std::size_t n = points.size();
  const std::size_t last = mode == Mode::Once ? n - 1 : mode == Mode::Loop ? n : 2 * n - 2;
  const auto point = [&](std::size_t j) {
    return j < n ? points[j] : mode == Mode::Loop ? points[0] : points[2 * n - 2 - j];
  };
  double cycle = 0.0;
  for (std::size_t j = 1; j <= last; ++j) {
    cycle += engine::Distance(point(j - 1), point(j)) / speed + wait;
  }
  if (!(t > 0.0)) return points.front();
  if (mode == Mode::Once) {
    if (t >= cycle) return points.back();
  } else {
    t = std::fmod(t, cycle);
  }
  for (std::size_t j = 1; j <= last; ++j) {
    const engine::Vec2 from = point(j - 1), to = point(j);
    const double drive = engine::Distance(from, to) / speed;
    if (t < drive) return from + (t / drive) * (to - from);
    t -= drive;
    if (t < wait) return to;
    t -= wait;
  }
  return point(last);  // rounding at the very end of a cycle
}

double Trajectory::TravelBound(double from, double to, double dt) const {
  // Rounded up a little: the times, the steps and the positions all round.
  const auto bound = [&](double speed) { return speed * (to - from) * (1.0 + 1e-6) + 1e-9; };
  if (m_path) return bound(m_path->speed);
  if (!m_x) return 0.0;
  if (!m_sampled || m_sampled->dt != dt || !(to <= m_sampled->until)) return INFINITY;
  return bound(m_sampled->speed);
}

std::string WaypointProblem(const WaypointPath& path) {
  if (path.points.size() < 2) {
    return "a path needs at least 2 waypoints, got " + std::to_string(path.points.size());
  }
  for (std::size_t i = 1; i < path.points.size(); ++i) {
    if (path.points[i] == path.points[i - 1]) {
      return "waypoints " + std::to_string(i) + " and " + std::to_string(i + 1) +
             " are the same point";
    }
  }
  if (!(path.speed > 0.0) || !std::isfinite(path.speed)) return "'speed' must be more than 0";
  if (!(path.wait >= 0.0) || !std::isfinite(path.wait)) return "'wait' must be 0 or more";
  return {};
}

const char* ModeName(WaypointPath::Mode mode) {
  switch (mode) {
    case WaypointPath::Mode::Once:
      return "once";
    case WaypointPath::Mode::Loop:
      return "loop";
    case WaypointPath::Mode::PingPong:
      return "pingpong";
  }
  return "once";
}

namespace {
constexpr WaypointPath::Mode kModes[] = {WaypointPath::Mode::Once, WaypointPath::Mode::Loop,
                                         WaypointPath::Mode::PingPong};
}  // namespace

std::vector<std::string> ModeNames() {
  std::vector<std::string> names;
  for (const auto mode : kModes) names.emplace_back(ModeName(mode));
  return names;
}

std::optional<WaypointPath::Mode> ModeNamed(const std::string& name) {
  for (const auto mode : kModes) {
    if (name == ModeName(mode)) return mode;
  }
  return std::nullopt;
}

}  // namespace game
