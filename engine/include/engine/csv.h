// CSV as RFC 4180 has it: fields quoted when they must be, records split back into fields.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace engine {

/// A text field: quoted (quotes doubled) when it holds a comma, quote or line break.
std::string CsvField(const std::string& text);

/// One field of a record read back, and the 1-based column where it starts.
struct CsvCell {
  std::string text;
  int column = 1;
};

/// Splits one record (a line without its line break) into cells. Returns false if a quoted
/// field is not closed, or text follows its closing quote.
bool SplitCsvRecord(std::string_view line, std::vector<CsvCell>& cells);

}  // namespace engine
