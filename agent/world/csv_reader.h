// CsvReader reads a comma-separated file with a header row, RFC 4180 quoting
// ("Robert ""Bob"" Brown") and line numbers for error messages. ReadCsv keeps
// the whole table; ForEachCsvRow hands over one row at a time without copying
// its fields (the feature files: 17 contexts, up to 4,096 columns, ~5 MB).
// Quoted fields may not span lines. Neither is thread-safe on shared outputs.
#ifndef GDA_AGENT_WORLD_CSV_READER_H_
#define GDA_AGENT_WORLD_CSV_READER_H_

#include <functional>
#include <string>
#include <string_view>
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

// Called with a data row's 1-based line number and its fields, unquoted; the
// views are valid only during the call. A non-OK status stops the reading.
using CsvRowFn = std::function<Status(int line, const std::vector<std::string_view>& fields)>;

// As ReadCsv, but stores the header in *header and passes each data row to
// `row` as it is read; returns the first error (the file's or `row`'s).
Status ForEachCsvRow(const std::string& path, const std::vector<std::string>& expected_header,
                     std::vector<std::string>* header, const CsvRowFn& row);

}  // namespace gda::world

#endif  // GDA_AGENT_WORLD_CSV_READER_H_
