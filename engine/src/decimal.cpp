// Shortest exact decimals with std::to_chars.
#include "engine/decimal.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace engine {

std::string ShortestDecimal(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[40];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

std::string SeventeenDigits(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

std::string FixedDigits(double value, int digits) {
  char text[400];  // %f of 1e308
  if (digits < 0) {
    std::snprintf(text, sizeof text, "%.*e", -digits, value);
  } else {
    std::snprintf(text, sizeof text, "%.*f", digits, value);
  }
  return text;
}

std::string SignificantDigits(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  return text;
}

}  // namespace engine
