// CSV fields and records.
#include "engine/csv.h"

namespace engine {

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

bool SplitCsvRecord(std::string_view line, std::vector<CsvCell>& cells) {
  cells.clear();
  std::size_t i = 0;
  while (true) {
    CsvCell cell;
    cell.column = static_cast<int>(i) + 1;
    if (i < line.size() && line[i] == '"') {
      ++i;
      while (true) {
        if (i >= line.size()) return false;
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            cell.text += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        cell.text += line[i++];
      }
    } else {
      while (i < line.size() && line[i] != ',') cell.text += line[i++];
    }
    cells.push_back(std::move(cell));
    if (i >= line.size()) return true;
    if (line[i] != ',') return false;
    ++i;
  }
}

}  // namespace engine
