// CSV fields and records (RFC 4180) on cases worked out by hand.
#include "engine/csv.h"

#include <gtest/gtest.h>

#include "engine/decimal.h"

namespace {

TEST(Csv, FieldsAreQuotedOnlyWhenTheyMustBe) {
  EXPECT_EQ(engine::CsvField("plain.yaml"), "plain.yaml");
  EXPECT_EQ(engine::CsvField("a,b"), "\"a,b\"");
  EXPECT_EQ(engine::CsvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(engine::CsvField("two\nlines"), "\"two\nlines\"");
}

TEST(Csv, RecordsSplitBackWithTheirColumns) {
  std::vector<engine::CsvCell> cells;
  ASSERT_TRUE(engine::SplitCsvRecord("1,\"a,\"\"b\"\"\",,x", cells));
  ASSERT_EQ(cells.size(), 4u);
  EXPECT_EQ(cells[0].text, "1");
  EXPECT_EQ(cells[1].text, "a,\"b\"");
  EXPECT_EQ(cells[1].column, 3);
  EXPECT_EQ(cells[2].text, "");
  EXPECT_EQ(cells[3].text, "x");
  EXPECT_EQ(cells[3].column, 14);
  EXPECT_FALSE(engine::SplitCsvRecord("1,\"open", cells));
  EXPECT_FALSE(engine::SplitCsvRecord("\"closed\"then,2", cells));
}

TEST(Decimal, TableFormats) {
  EXPECT_EQ(engine::SeventeenDigits(0.1), "0.10000000000000001");
  EXPECT_EQ(engine::FixedDigits(2.0 / 3.0, 3), "0.667");
  EXPECT_EQ(engine::FixedDigits(12345.0, -2), "1.23e+04");
  EXPECT_EQ(engine::SignificantDigits(-0.000123456, 3), "-0.000123");
}

}  // namespace
