// episodes.csv: a row per episode, written exactly and read back checked.
#include <algorithm>
#include <charconv>
#include <cmath>

#include "engine/csv.h"
#include "engine/decimal.h"
#include "engine/input_error.h"
#include "game/eval/episode.h"

namespace game {

namespace {

constexpr const char* kIdentity[] = {"episode", "scene", "planner", "seed", "outcome"};
constexpr std::size_t kIdentityColumns = std::size(kIdentity);

}  // namespace

std::string EpisodeCsvHeader() {
  std::string header;
  for (const char* key : kIdentity) header += std::string(header.empty() ? "" : ",") + key;
  for (const MetricColumn& column : MetricColumns()) header += std::string(",") + column.key;
  return header + "\n";
}

std::string EpisodeCsvRow(const EpisodeRecord& record) {
  std::string row = std::to_string(record.episode) + "," + engine::CsvField(record.scene) + "," +
                    engine::CsvField(record.planner) + "," + std::to_string(record.seed) + "," +
                    OutcomeNames()[static_cast<std::size_t>(record.outcome)];
  for (const MetricColumn& column : MetricColumns()) {
    row += ",";
    const std::optional<double> value = record[column.metric];
    if (!value) continue;
    switch (column.kind) {
      case MetricColumn::Kind::Flag:
        row += *value != 0.0 ? "true" : "false";
        break;
      case MetricColumn::Kind::Count:
        row += std::to_string(static_cast<std::uint64_t>(*value));
        break;
      case MetricColumn::Kind::Real:
        row += engine::SeventeenDigits(*value);
        break;
    }
  }
  return row + "\n";
}

std::vector<EpisodeRecord> ParseEpisodeCsv(const std::string& text, const std::string& file,
                                           bool tornTail) {
  std::vector<EpisodeRecord> records;
  const std::string header = EpisodeCsvHeader();
  if (text.compare(0, header.size(), header) != 0) {
    throw engine::InputError(file, 1, 1,
                             "the header is not this version's episodes.csv header (" +
                                 header.substr(0, header.size() - 1) + ")");
  }
  const auto& columns = MetricColumns();
  std::vector<engine::CsvCell> cells;
  std::size_t at = header.size();
  int line = 1;
  while (at < text.size()) {
    ++line;
    const std::size_t end = text.find('\n', at);
    if (end == std::string::npos && tornTail) break;
    const std::string_view row(text.data() + at,
                               (end == std::string::npos ? text.size() : end) - at);
    at = end == std::string::npos ? text.size() : end + 1;
    const auto fail = [&](int column, const std::string& problem) {
      throw engine::InputError(file, line, column, problem);
    };
    if (!engine::SplitCsvRecord(row, cells))
      fail(1, "a quoted cell is not closed, or text follows it");
    if (cells.size() != kIdentityColumns + columns.size()) {
      fail(1, "expected " + std::to_string(kIdentityColumns + columns.size()) + " cells, got " +
                  std::to_string(cells.size()));
    }
    const auto whole = [&](const engine::CsvCell& cell, const char* what) {
      std::uint64_t value = 0;
      const char* first = cell.text.data();
      const char* last = first + cell.text.size();
      const auto [ptr, error] = std::from_chars(first, last, value);
      if (error != std::errc() || ptr != last || first == last) {
        fail(cell.column, std::string(what) + " must be a whole number, got '" + cell.text + "'");
      }
      return value;
    };
    EpisodeRecord record;
    record.episode = whole(cells[0], "episode");
    record.scene = cells[1].text;
    record.planner = cells[2].text;
    record.seed = whole(cells[3], "seed");
    const auto& names = OutcomeNames();
    const auto outcome = std::find(names.begin(), names.end(), cells[4].text);
    if (outcome == names.end()) fail(cells[4].column, "unknown outcome '" + cells[4].text + "'");
    record.outcome = static_cast<Outcome>(outcome - names.begin());
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const engine::CsvCell& cell = cells[kIdentityColumns + c];
      if (cell.text.empty()) continue;
      double value = 0.0;
      if (columns[c].kind == MetricColumn::Kind::Flag) {
        if (cell.text != "true" && cell.text != "false") {
          fail(cell.column, std::string(columns[c].key) + " must be true or false");
        }
        value = cell.text == "true" ? 1.0 : 0.0;
      } else if (columns[c].kind == MetricColumn::Kind::Count) {
        // Counts are kept as doubles: exact up to 2^53, far beyond any episode's.
        const std::uint64_t count = whole(cell, columns[c].key);
        if (count > (std::uint64_t{1} << 53)) {
          fail(cell.column, std::string(columns[c].key) + " must be at most 2^53");
        }
        value = static_cast<double>(count);
      } else {
        const char* first = cell.text.data();
        const char* last = first + cell.text.size();
        const auto [ptr, error] = std::from_chars(first, last, value);
        if (error != std::errc() || ptr != last || !std::isfinite(value)) {
          fail(cell.column,
               std::string(columns[c].key) + " must be a finite number, got '" + cell.text + "'");
        }
      }
      record.values[static_cast<std::size_t>(columns[c].metric)] = value;
    }
    records.push_back(std::move(record));
  }
  return records;
}

}  // namespace game
