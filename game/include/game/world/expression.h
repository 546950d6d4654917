// Motion expressions: x(t), y(t) and theta(t) of scripted obstacles (method §4, Table I),
// compiled by muparser and evaluated from its bytecode by a loop of muparser's own operations.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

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
/// Each instance has its own t and evaluation stack, so instances on different threads never
/// share state: a copy of one that reads t is its bytecode pointed at its own t (only what the
/// bytecode loop does not take keeps a muparser parser of its own); one that does not read t
/// is its value.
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

}  // namespace game
