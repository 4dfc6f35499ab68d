#include "shr/common/csv.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace shr {
namespace {

TEST(Csv, QuotedFieldsReadBack) {
  const std::string line = csv_quoted("plain") + "," + csv_quoted("a, b") + "," + csv_quoted("say \"hi\"");
  EXPECT_EQ(line, "plain,\"a, b\",\"say \"\"hi\"\"\"");
  EXPECT_EQ(*csv_fields(line), (std::vector<std::string>{"plain", "a, b", "say \"hi\""}));
  EXPECT_FALSE(csv_fields("\"open"));
  EXPECT_EQ(csv_number(0.0123456789f), "0.0123457");
  EXPECT_EQ(csv_number(std::nullopt), "");
}

TEST(Csv, TablesKnowTheirColumnsAndRefuseRaggedRows) {
  const CsvTable t = parse_csv("epoch,loss\r\n1,0.5\n\n2,0.25\n", "log.csv");
  EXPECT_EQ(t.column("loss"), 1);
  EXPECT_EQ(t.column("nme"), -1);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[1][1], "0.25");
  EXPECT_NE(test::error_message([] { parse_csv("a,b\n1,2,3\n", "log.csv"); })
                .find("log.csv, line 2: 3 fields, the header has 2"),
            std::string::npos);
  EXPECT_THROW(parse_csv("", "log.csv"), std::runtime_error);
  EXPECT_NE(test::error_message([] { read_csv_file("/nonexistent/x.csv"); }).find("/nonexistent/x.csv"),
            std::string::npos);
}

TEST(Csv, AQuotedFieldMaySpanLines) {
  const CsvTable t = parse_csv("id,note\r\n1,\"first line\nsecond, \"\"quoted\"\"\"\r\n2,plain\r\n", "r.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][1], "first line\nsecond, \"quoted\"");
  EXPECT_EQ(t.rows[1][0], "2");
  EXPECT_EQ(test::error_message([] { parse_csv("a,b\n1,\"open\n2,3\n", "r.csv"); }),
            "r.csv, line 2: a quote is left open");
  const std::vector<CsvRecord> records = csv_records("a\n\"x\ny\"\nz\n");
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[2].line, 4) << "a record's line is where it starts";
}

}  // namespace
}  // namespace shr
