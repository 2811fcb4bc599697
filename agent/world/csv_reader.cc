#include "agent/world/csv_reader.h"

#include <fstream>
#include <sstream>

namespace gda::world {
namespace {

// Splits one physical line into fields. Quoted fields may not span lines in our data.
Status SplitCsvLine(const std::string& path, int line_no, const std::string& line,
                    std::vector<std::string>* fields) {
  fields->clear();
  std::string field;
  bool quoted = false, was_quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < line.size() && line[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        field += c;
      }
    } else if (c == '"') {
      if (!field.empty() || was_quoted) return Status::AtLine(path, line_no, "quote inside an unquoted field");
      quoted = was_quoted = true;
    } else if (c == ',') {
      fields->push_back(std::move(field));
      field.clear();
      was_quoted = false;
    } else {
      if (was_quoted) return Status::AtLine(path, line_no, "text after a closing quote");
      field += c;
    }
  }
  if (quoted) return Status::AtLine(path, line_no, "unterminated quoted field");
  fields->push_back(std::move(field));
  return Status::Ok();
}

}  // namespace

Result<CsvTable> ReadCsv(const std::string& path, const std::vector<std::string>& expected_header) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::IoError(path + ": cannot open file");
  CsvTable table;
  table.path = path;
  std::string line;
  int line_no = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> fields;
    GDA_RETURN_IF_ERROR(SplitCsvLine(path, line_no, line, &fields));
    if (!have_header) {
      have_header = true;
      for (size_t i = 0; i < expected_header.size(); ++i) {
        if (i >= fields.size() || fields[i] != expected_header[i]) {
          return Status::AtLine(path, line_no, "expected header column " + std::to_string(i + 1) + " to be '" +
                                                   expected_header[i] + "'");
        }
      }
      table.header = std::move(fields);
      continue;
    }
    if (fields.size() != table.header.size()) {
      return Status::AtLine(path, line_no, "expected " + std::to_string(table.header.size()) + " fields, found " +
                                               std::to_string(fields.size()));
    }
    table.rows.push_back({line_no, std::move(fields)});
  }
  if (!have_header) return Status::AtLine(path, 1, "empty file (no header row)");
  return table;
}

}  // namespace gda::world
