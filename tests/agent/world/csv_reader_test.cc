#include "agent/world/csv_reader.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <thread>

namespace gda::world {
namespace {

std::string WriteTemp(const std::string& name, const std::string& text) {
  std::string path = (std::filesystem::temp_directory_path() / ("gda_csv_" + name)).string();
  std::ofstream(path) << text;
  return path;
}

TEST(CsvReader, UnquotesDoubledQuotes) {
  auto t = ReadCsv(WriteTemp("q.csv", "id,name\nb,\"Robert \"\"Bob\"\" Brown\"\n"));
  ASSERT_TRUE(t.ok()) << t.status().message();
  ASSERT_EQ(t->rows.size(), 1u);
  EXPECT_EQ(t->rows[0].fields[1], "Robert \"Bob\" Brown");
  EXPECT_EQ(t->rows[0].line, 2);
}

TEST(CsvReader, WrongFieldCountNamesLine) {
  auto t = ReadCsv(WriteTemp("n.csv", "a,b\n1,2\n3\n"));
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.status().message().find("n.csv:3: expected 2 fields, found 1"), std::string::npos);
}

TEST(CsvReader, UnterminatedQuoteIsAnError) {
  auto t = ReadCsv(WriteTemp("u.csv", "a\n\"open\n"));
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.status().message().find(":2: unterminated"), std::string::npos);
}

TEST(CsvReader, ChecksExpectedHeader) {
  auto t = ReadCsv(WriteTemp("h.csv", "x,y\n"), {"oidx"});
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.status().message().find(":1: expected header column 1 to be 'oidx'"), std::string::npos);
}

// The reader asks the file for its size; a pipe has none and is read to its end.
TEST(CsvReader, ReadsAPipe) {
  std::string path = (std::filesystem::temp_directory_path() / "gda_csv_fifo.csv").string();
  std::filesystem::remove(path);
  ASSERT_EQ(mkfifo(path.c_str(), 0600), 0);
  std::thread writer([&path] { std::ofstream(path) << "a,b\n1,2\n3,4\n"; });
  auto t = ReadCsv(path);
  writer.join();
  std::filesystem::remove(path);
  ASSERT_TRUE(t.ok()) << t.status().message();
  ASSERT_EQ(t->rows.size(), 2u);
  EXPECT_EQ(t->rows[1].fields[1], "4");
}

}  // namespace
}  // namespace gda::world
