// Scripted obstacle motion: x(t) and y(t) as expressions of time (spec 4, Table I).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "engine/math.h"

namespace game {

/// An expression that does not compile; position is a 0-based offset into its text.
class ExpressionError : public std::runtime_error {
 public:
  ExpressionError(int position, const std::string& problem)
      : std::runtime_error(problem), m_position(position) {}
  int Position() const { return m_position; }

 private:
  int m_position;
};

/// A compiled expression of one variable `t` (muparser syntax, plus the constant `pi`).
/// Each instance owns its own parser, so instances on different threads never share state.
class Expression {
 public:
  /// Compiles text; throws ExpressionError if it does not parse, uses a name other than `t`
  /// or assigns to anything.
  explicit Expression(const std::string& text);
  Expression(const Expression& other);
  Expression& operator=(const Expression& other);
  Expression(Expression&&) noexcept;
  Expression& operator=(Expression&&) noexcept;
  ~Expression();

  /// The value at time t.
  double Evaluate(double t) const;

  /// The source text.
  const std::string& Text() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

/// A path through the plane given by x(t) and y(t).
class Trajectory {
 public:
  Trajectory(Expression x, Expression y) : m_x(std::move(x)), m_y(std::move(y)) {}

  /// The position at time t.
  engine::Vec2 At(double t) const { return {m_x.Evaluate(t), m_y.Evaluate(t)}; }

  const Expression& X() const { return m_x; }
  const Expression& Y() const { return m_y; }

 private:
  Expression m_x;
  Expression m_y;
};

}  // namespace game
