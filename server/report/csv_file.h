// A CsvFile writes one RFC 4180 CSV file row by row (CRLF, quotes where
// needed). Text a spreadsheet would run as a formula (= + @ - TAB CR, but not
// a negative number) gets a leading ' so that it shows as text: a worker id or
// comment must not become a live formula. Not thread-safe.
#ifndef GDA_SERVER_REPORT_CSV_FILE_H_
#define GDA_SERVER_REPORT_CSV_FILE_H_

#include <fstream>
#include <string>
#include <vector>

#include "agent/util/status.h"

namespace gda::report {

std::string CsvCell(const std::string& s);

class CsvFile {
 public:
  CsvFile(const std::string& path, const std::vector<std::string>& header);
  void Row(const std::vector<std::string>& cells);
  // Flushes and closes; IoError when any write failed.
  Status Close();

 private:
  std::string path_;
  std::ofstream out_;
};

}  // namespace gda::report

#endif  // GDA_SERVER_REPORT_CSV_FILE_H_
