// Expressions of t compiled by muparser, evaluated from its bytecode (game/world/expression.h).
#include "game/world/expression.h"

#include <muParser.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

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

// What Run takes of muparser's bytecode (muparser 2.3, ParserBase::ParseCmdCodeBulk): every
// token but string functions, bulk functions, user operators and assignments (which motion
// expressions do not have), with functions of up to three arguments or of any number, but not
// both a function of any number and a branch (muparser checks at each evaluation that its
// arguments are there, which only a branch can upset). Its variables must all be t and its
// functions hold no data of the parser's, so that the program alone is the expression.
constexpr std::size_t kMaxStack = 16, kMaxProgram = 24;
bool ReadsVariable(mu::ECmdCode cmd) { return cmd >= mu::cmVARPOW2 && cmd <= mu::cmVARMUL; }
bool Runnable(const mu::ParserByteCode& code, const double* t) {
  // Twice the depth muparser counts, as its own buffer has room to spare too.
  if (2 * code.GetMaxStackSize() + 1 > kMaxStack || code.GetSize() > kMaxProgram) return false;
  const mu::SToken* token = code.GetBase();
  bool branches = false, anyCount = false;
  for (std::size_t i = 0; i < code.GetSize(); ++i) {
    const mu::ECmdCode cmd = token[i].Cmd;
    branches = branches || cmd == mu::cmIF;
    const bool function =
        cmd == mu::cmFUNC && token[i].Fun.argc <= 3 && token[i].Fun.cb._pUserData == nullptr;
    anyCount = anyCount || (function && token[i].Fun.argc < 0);
    if ((cmd == mu::cmVAR || ReadsVariable(cmd)) && token[i].Val.ptr != t) return false;
    const bool operation = cmd <= mu::cmLOR || (cmd >= mu::cmIF && cmd <= mu::cmENDIF) ||
                           (cmd >= mu::cmVAR && cmd <= mu::cmVARMUL) || cmd == mu::cmEND;
    if (!operation && !function) return false;
  }
  return !(branches && anyCount);
}

// muparser's own evaluation of its bytecode, operation for operation (the same IEEE operations
// in the same order, its own callbacks), so the same bits; without the parser's object around
// it, a thousand obstacles' expressions are a thousand short arrays, not a thousand parsers to
// bring into the cache each tick.
double Run(const mu::SToken* token, double* stack) {
  int top = 0;
  for (; token->Cmd != mu::cmEND; ++token) {
    switch (token->Cmd) {
      case mu::cmLE:
        --top;
        stack[top] = stack[top] <= stack[top + 1];
        continue;
      case mu::cmGE:
        --top;
        stack[top] = stack[top] >= stack[top + 1];
        continue;
      case mu::cmNEQ:
        --top;
        stack[top] = stack[top] != stack[top + 1];
        continue;
      case mu::cmEQ:
        --top;
        stack[top] = stack[top] == stack[top + 1];
        continue;
      case mu::cmLT:
        --top;
        stack[top] = stack[top] < stack[top + 1];
        continue;
      case mu::cmGT:
        --top;
        stack[top] = stack[top] > stack[top + 1];
        continue;
      case mu::cmADD:
        --top;
        stack[top] += stack[top + 1];
        continue;
      case mu::cmSUB:
        --top;
        stack[top] -= stack[top + 1];
        continue;
      case mu::cmMUL:
        --top;
        stack[top] *= stack[top + 1];
        continue;
      case mu::cmDIV:
        --top;
        stack[top] /= stack[top + 1];
        continue;
      case mu::cmPOW:
        --top;
        stack[top] = mu::MathImpl<double>::Pow(stack[top], stack[top + 1]);
        continue;
      case mu::cmLAND:
        --top;
        stack[top] = stack[top] && stack[top + 1];
        continue;
      case mu::cmLOR:
        --top;
        stack[top] = stack[top] || stack[top + 1];
        continue;
      case mu::cmIF:
        if (stack[top--] == 0) token += token->Oprt.offset;
        continue;
      case mu::cmELSE:
        token += token->Oprt.offset;
        continue;
      case mu::cmENDIF:
        continue;
      case mu::cmVAR:
        stack[++top] = *token->Val.ptr;
        continue;
      case mu::cmVAL:
        stack[++top] = token->Val.data2;
        continue;
      case mu::cmVARPOW2: {
        const double x = *token->Val.ptr;
        stack[++top] = x * x;
        continue;
      }
      case mu::cmVARPOW3: {
        const double x = *token->Val.ptr;
        stack[++top] = x * x * x;
        continue;
      }
      case mu::cmVARPOW4: {
        const double x = *token->Val.ptr;
        stack[++top] = x * x * x * x;
        continue;
      }
      case mu::cmVARMUL:
        stack[++top] = *token->Val.ptr * token->Val.data + token->Val.data2;
        continue;
      case mu::cmFUNC:
        switch (token->Fun.argc) {
          case 0:
            stack[++top] = token->Fun.cb.call_fun<0>();
            continue;
          case 1:
            stack[top] = token->Fun.cb.call_fun<1>(stack[top]);
            continue;
          case 2:
            top -= 1;
            stack[top] = token->Fun.cb.call_fun<2>(stack[top], stack[top + 1]);
            continue;
          case 3:
            top -= 2;
            stack[top] = token->Fun.cb.call_fun<3>(stack[top], stack[top + 1], stack[top + 2]);
            continue;
          default:  // any number of arguments, given as minus their count
            top -= -token->Fun.argc - 1;
            stack[top] = token->Fun.cb.call_multfun(&stack[top], -token->Fun.argc);
            continue;
        }
      default:
        continue;  // Runnable admits no other
    }
  }
  return stack[1];  // the one result (muparser's final result index)
}

}  // namespace

// What Evaluate reads comes first and together: a thousand obstacles' expressions a tick are a
// few cache lines each. Only an expression that Run does not take keeps its parser.
struct Expression::Impl {
  mutable double t = 0.0;          // the parser and the program read t through a pointer to this
  std::optional<double> constant;  // the value of an expression that does not read t
  mutable std::array<double, kMaxStack> stack;
  std::size_t size = 0;                         // tokens in program; 0: the parser evaluates it
  std::array<mu::SToken, kMaxProgram> program;  // the parser's bytecode, for Run
  std::string text;
  std::unique_ptr<mu::Parser> parser;  // of one that reads t and Run does not take

  explicit Impl(std::string source) : text(std::move(source)) {
    if (const int at = FindAssignment(text); at >= 0) {
      throw ExpressionError(at, "assignment is not allowed in a motion expression");
    }
    try {
      Compile();
      // Evaluated once, as it is the same each time (no muparser function has a state).
      if (parser->GetUsedVar().empty()) {
        constant = parser->Eval();
        size = 0;
      }
      if (constant || size > 0) parser.reset();
    } catch (const mu::Parser::exception_type& error) {
      throw ExpressionError(std::max(0, error.GetPos()), WithoutPosition(error.GetMsg()));
    }
  }
  // A copy reads its own t: the program, pointed at it, or a parser compiled again.
  Impl(const Impl& other) : constant(other.constant), size(other.size), text(other.text) {
    if (constant) return;
    if (size == 0) {
      Compile();
      return;
    }
    std::copy(other.program.begin(), other.program.begin() + size, program.begin());
    for (std::size_t i = 0; i < size; ++i) {
      if (program[i].Cmd == mu::cmVAR || ReadsVariable(program[i].Cmd)) program[i].Val.ptr = &t;
    }
  }
  Impl& operator=(const Impl&) = delete;

  void Compile() {
    parser = std::make_unique<mu::Parser>();
    parser->DefineVar("t", &t);
    parser->DefineConst("pi", std::numbers::pi);
    parser->SetExpr(text);
    parser->Eval();  // muparser compiles lazily: force it so errors surface here
    if (parser->GetNumResults() != 1) {
      throw ExpressionError(
          0, "expected one expression, found " + std::to_string(parser->GetNumResults()));
    }
    if (const mu::ParserByteCode& code = parser->GetByteCode(); Runnable(code, &t)) {
      std::copy(code.GetBase(), code.GetBase() + code.GetSize(), program.begin());
      size = code.GetSize();
    }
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
  const Impl& impl = *m_impl;
  if (impl.constant) return *impl.constant;
  impl.t = t;
  return impl.size == 0 ? impl.parser->Eval() : Run(impl.program.data(), impl.stack.data());
}

const std::string& Expression::Text() const { return m_impl->text; }

}  // namespace game
