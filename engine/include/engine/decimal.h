// Numbers as text: decimals that read back to exactly the same double, and the fixed formats
// of tables.
#pragma once

#include <string>

namespace engine {

/// The shortest decimal that reads back to exactly value ("0.1", "1e-11",
/// "0.30000000000000004"); "inf", "-inf" and "nan" for the rest.
std::string ShortestDecimal(double value);

/// 17 significant digits ("%.17g"): exact too, and how the CSV files have always been written,
/// so files of this version and earlier ones compare byte for byte.
std::string SeventeenDigits(double value);

/// value with digits after the point ("%.*f"), or for digits < 0 in scientific notation with
/// -digits after the point ("%.*e").
std::string FixedDigits(double value, int digits);

/// value with digits significant digits ("%.*g").
std::string SignificantDigits(double value, int digits);

}  // namespace engine
