#include "agent/world/csv_reader.h"

#include <fstream>
#include <iterator>

namespace gda::world {
namespace {

// Splits the line [begin, end) into fields, unquoting in place (an unquoted
// field is never longer than its quoted text), so the views point into it.
Status SplitCsvLine(const std::string& path, int line_no, char* begin, char* end,
                    std::vector<std::string_view>* fields) {
  fields->clear();
  char* field = begin;  // where the current field's text starts
  char* out = begin;    // where its next unquoted character goes
  bool quoted = false, was_quoted = false;
  for (char* p = begin; p < end; ++p) {
    const char c = *p;
    if (quoted) {
      if (c == '"') {
        if (p + 1 < end && p[1] == '"') {
          *out++ = '"';
          ++p;
        } else {
          quoted = false;
        }
      } else {
        *out++ = c;
      }
    } else if (c == '"') {
      if (out != field || was_quoted) return Status::AtLine(path, line_no, "quote inside an unquoted field");
      quoted = was_quoted = true;
    } else if (c == ',') {
      fields->emplace_back(field, static_cast<size_t>(out - field));
      field = out = p + 1;
      was_quoted = false;
    } else {
      if (was_quoted) return Status::AtLine(path, line_no, "text after a closing quote");
      *out++ = c;
    }
  }
  if (quoted) return Status::AtLine(path, line_no, "unterminated quoted field");
  fields->emplace_back(field, static_cast<size_t>(out - field));
  return Status::Ok();
}

}  // namespace

Status ForEachCsvRow(const std::string& path, const std::vector<std::string>& expected_header,
                     std::vector<std::string>* header, const CsvRowFn& row) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::IoError(path + ": cannot open file");
  std::string text;
  const std::streamoff size = in.seekg(0, std::ios::end) ? std::streamoff(in.tellg()) : -1;
  if (size >= 0 && in.seekg(0)) {  // one read of the known size
    text.resize(static_cast<size_t>(size));
    in.read(text.data(), size);
    text.resize(static_cast<size_t>(in.gcount()));  // shorter if the file shrank meanwhile
  } else {  // a pipe: no size to ask for
    in.clear();
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  if (in.bad() || (in.fail() && !in.eof())) return Status::IoError(path + ": cannot read file");
  header->clear();
  std::vector<std::string_view> fields;
  int line_no = 0;
  bool have_header = false;
  char* const data = text.data();
  for (size_t start = 0; start < text.size();) {
    size_t stop = text.find('\n', start);
    if (stop == std::string::npos) stop = text.size();
    char* begin = data + start;
    char* end = data + stop;
    start = stop + 1;
    ++line_no;
    if (end > begin && end[-1] == '\r') --end;
    if (end == begin) continue;
    GDA_RETURN_IF_ERROR(SplitCsvLine(path, line_no, begin, end, &fields));
    if (!have_header) {
      have_header = true;
      for (size_t i = 0; i < expected_header.size(); ++i) {
        if (i >= fields.size() || fields[i] != expected_header[i]) {
          return Status::AtLine(path, line_no, "expected header column " + std::to_string(i + 1) + " to be '" +
                                                   expected_header[i] + "'");
        }
      }
      header->assign(fields.begin(), fields.end());
      continue;
    }
    if (fields.size() != header->size()) {
      return Status::AtLine(path, line_no, "expected " + std::to_string(header->size()) + " fields, found " +
                                               std::to_string(fields.size()));
    }
    GDA_RETURN_IF_ERROR(row(line_no, fields));
  }
  if (!have_header) return Status::AtLine(path, 1, "empty file (no header row)");
  return Status::Ok();
}

Result<CsvTable> ReadCsv(const std::string& path, const std::vector<std::string>& expected_header) {
  CsvTable table;
  table.path = path;
  GDA_RETURN_IF_ERROR(ForEachCsvRow(path, expected_header, &table.header,
                                    [&table](int line, const std::vector<std::string_view>& fields) {
                                      table.rows.push_back({line, {fields.begin(), fields.end()}});
                                      return Status::Ok();
                                    }));
  return table;
}

}  // namespace gda::world
