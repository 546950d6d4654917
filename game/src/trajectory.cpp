// Expressions of t compiled by muparser.
#include "game/trajectory.h"

#include <muParser.h>

#include <algorithm>
#include <numbers>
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
  std::string text;
  mutable double t = 0.0;  // the parser reads t through a pointer to this
  mu::Parser parser;

  explicit Impl(std::string source) : text(std::move(source)) {
    if (const int at = FindAssignment(text); at >= 0) {
      throw ExpressionError(at, "assignment is not allowed in a motion expression");
    }
    try {
      parser.DefineVar("t", &t);
      parser.DefineConst("pi", std::numbers::pi);
      parser.SetExpr(text);
      parser.Eval();  // muparser compiles lazily: force it so errors surface here
      if (parser.GetNumResults() != 1) {
        throw ExpressionError(
            0, "expected one expression, found " + std::to_string(parser.GetNumResults()));
      }
    } catch (const mu::Parser::exception_type& error) {
      throw ExpressionError(std::max(0, error.GetPos()), WithoutPosition(error.GetMsg()));
    }
  }
};

Expression::Expression(const std::string& text) : m_impl(std::make_unique<Impl>(text)) {}
Expression::Expression(const Expression& other)
    : m_impl(std::make_unique<Impl>(other.m_impl->text)) {}
Expression& Expression::operator=(const Expression& other) {
  if (this != &other) m_impl = std::make_unique<Impl>(other.m_impl->text);
  return *this;
}
Expression::Expression(Expression&&) noexcept = default;
Expression& Expression::operator=(Expression&&) noexcept = default;
Expression::~Expression() = default;

double Expression::Evaluate(double t) const {
  m_impl->t = t;
  return m_impl->parser.Eval();
}

const std::string& Expression::Text() const { return m_impl->text; }

}  // namespace game
