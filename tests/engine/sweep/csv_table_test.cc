// CSV parsing and quoting.
#include "engine/csv_table.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vtr {
namespace {

TEST(CsvTable, RoundTripsQuotedCellsAndReadsNumbers) {
  CsvTable table;
  table.header = {"name", "value"};
  table.rows = {{"plain", "1.5"}, {"with, comma", "-2e-3"}, {"quote \"q\"\nline", ""}};
  const std::string text = csv_text(table);
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  const CsvTable back = parse_csv(text, "t.csv");
  EXPECT_EQ(back.header, table.header);
  EXPECT_EQ(back.rows, table.rows);
  const std::vector<double> v = back.numbers("value");
  EXPECT_EQ(v[0], 1.5);
  EXPECT_EQ(v[1], -2e-3);
  EXPECT_TRUE(std::isnan(v[2]));
  EXPECT_TRUE(std::isnan(parse_csv("x\nabc\n", "t").numbers("x")[0]));
  EXPECT_THROW(back.numbers("missing"), std::runtime_error);
}

TEST(CsvTable, RejectsRaggedRowsWithTheirLine) {
  try {
    parse_csv("a,b\n1,2\n3\n", "r.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "r.csv:3: row has 1 cells, the header 2");
  }
}

}  // namespace
}  // namespace vtr
