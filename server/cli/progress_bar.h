// A one-line progress bar on stderr for the offline commands (import-study,
// retrain): redrawn in place, at most once per percent, and only when stderr
// is a terminal, so logs and pipes stay clean. Not thread-safe.
#ifndef GDA_SERVER_CLI_PROGRESS_BAR_H_
#define GDA_SERVER_CLI_PROGRESS_BAR_H_

#include <unistd.h>

#include <cstdio>
#include <string>

namespace gda::cli {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label) : label_(std::move(label)), tty_(isatty(STDERR_FILENO)) {}
  // `stage` names what is being done now ("" for a single-stage job).
  void Draw(size_t done, size_t total, const std::string& stage = "") {
    if (!tty_ || total == 0) return;
    const size_t percent = 100 * done / total;
    if (percent == last_percent_ && stage == last_stage_ && done != total) return;
    last_percent_ = percent;
    last_stage_ = stage;
    const size_t width = 30, filled = width * done / total;
    std::fprintf(stderr, "\r%s%s%s [%s%s] %zu/%zu", label_.c_str(), stage.empty() ? "" : " ", stage.c_str(),
                 std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(), done, total);
    std::fflush(stderr);
  }
  // Ends the line, if one was drawn.
  void Finish() {
    if (tty_ && last_percent_ <= 100) std::fprintf(stderr, "\n");
    last_percent_ = 101;
  }

 private:
  std::string label_;
  bool tty_;
  size_t last_percent_ = 101;
  std::string last_stage_;
};

}  // namespace gda::cli

#endif  // GDA_SERVER_CLI_PROGRESS_BAR_H_
