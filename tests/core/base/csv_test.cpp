// CSV fields, rows and the reader (core/base/csv.h): quoting as RFC 4180 and pandas expect it.
#include "core/base/csv.h"

#include <gtest/gtest.h>

namespace kosei {
namespace {

TEST(Csv, PlainFieldsStayAsTheyAre) {
  EXPECT_EQ(csv_field(""), "");
  EXPECT_EQ(csv_field("walk_normal_001"), "walk_normal_001");
  EXPECT_EQ(csv_field("1.25;2.5|3"), "1.25;2.5|3");
  EXPECT_EQ(csv_field("in the middle"), "in the middle");
}

TEST(Csv, FieldsWithCommasQuotesLineBreaksOrEdgeSpacesAreQuoted) {
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("\""), "\"\"\"\"");
  EXPECT_EQ(csv_field("one\ntwo"), "\"one\ntwo\"");
  EXPECT_EQ(csv_field("cr\rlf"), "\"cr\rlf\"");
  EXPECT_EQ(csv_field(" lead"), "\" lead\"");
  EXPECT_EQ(csv_field("trail "), "\"trail \"");
}

TEST(Csv, RowsJoinFieldsWithCommasAndEndWithALineBreak) {
  EXPECT_EQ(csv_row({"a", "b,c", ""}), "a,\"b,c\",\n");
  EXPECT_EQ(csv_row({}), "\n");
}

TEST(Csv, ReaderGivesBackWhatTheWriterWrote) {
  const std::vector<CsvRow> rows = {{"id", "error", "warnings"},
                                    {"x--y", "x.bvh:3: bad \"CHANNELS\", 7", "first\nsecond"},
                                    {"", " spaced ", "a,\"b\",c"}};
  std::string text;
  for (const CsvRow& r : rows) text += csv_row(r);
  auto back = parse_csv(text, "t.csv");
  ASSERT_TRUE(back.ok()) << back.error().what();
  EXPECT_EQ(*back, rows);
}

TEST(Csv, ReaderTakesCrLfAndALastRowWithoutLineBreak) {
  auto rows = parse_csv("a,b\r\n\"c\r\nd\",e", "t.csv");
  ASSERT_TRUE(rows.ok()) << rows.error().what();
  ASSERT_EQ(rows->size(), 2u);
  EXPECT_EQ((*rows)[0], (CsvRow{"a", "b"}));
  EXPECT_EQ((*rows)[1], (CsvRow{"c\r\nd", "e"}));
}

TEST(Csv, ReaderRefusesBrokenQuotingWithTheLine) {
  auto r = parse_csv("a,b\nc,d\"e\n", "t.csv");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().what(), "t.csv:2: a quote inside an unquoted field");
  r = parse_csv("a\n\"b\"c\n", "t.csv");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().what(), "t.csv:2: text after the closing quote of a field");
  r = parse_csv("a\nb\n\"never\nclosed\n", "t.csv");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().what(), "t.csv:3: a quoted field that never closes");
}

}  // namespace
}  // namespace kosei
