// CsvReader reads a comma-separated file with a header row, RFC 4180 quoting
// ("Robert ""Bob"" Brown") and line numbers for error messages. It reads the
// whole file at construction; it is not thread-safe.
#ifndef GDA_AGENT_WORLD_CSV_READER_H_
#define GDA_AGENT_WORLD_CSV_READER_H_

#include <string>
#include <vector>

#include "agent/util/status.h"

namespace gda::world {

struct CsvRow {
  int line = 0;  // 1-based line number in the file
  std::vector<std::string> fields;
};

struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  std::vector<CsvRow> rows;
};

// Reads `path`; every row must have as many fields as the header.
// `expected_header`, when non-empty, must be a prefix of the header.
Result<CsvTable> ReadCsv(const std::string& path, const std::vector<std::string>& expected_header = {});

}  // namespace gda::world

#endif  // GDA_AGENT_WORLD_CSV_READER_H_
