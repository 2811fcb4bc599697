#include "server/report/csv_file.h"

#include <cctype>

namespace gda::report {

std::string CsvCell(const std::string& s) {
  std::string v = s;
  const bool negative_number = v.size() > 1 && v[0] == '-' && (std::isdigit(static_cast<unsigned char>(v[1])) || v[1] == '.');
  if (!v.empty() && !negative_number && (v[0] == '=' || v[0] == '+' || v[0] == '@' || v[0] == '-' || v[0] == '\t' || v[0] == '\r'))
    v = "'" + v;
  if (v.find_first_of(",\"\r\n") == std::string::npos) return v;
  std::string out = "\"";
  for (char c : v) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

CsvFile::CsvFile(const std::string& path, const std::vector<std::string>& header) : path_(path), out_(path) {
  Row(header);
}

void CsvFile::Row(const std::vector<std::string>& cells) {
  for (size_t i = 0; i < cells.size(); ++i) out_ << (i ? "," : "") << CsvCell(cells[i]);
  out_ << "\r\n";
}

Status CsvFile::Close() {
  out_.close();
  return out_ ? Status::Ok() : Status::IoError("cannot write " + path_);
}

}  // namespace gda::report
