// libFuzzer target: the study-log reader (noise splicing, Python literals,
// question classification, the turns' JSON) on arbitrary bytes returns a
// ParsedLog or a "name:line: what" error, never a crash, a hang or invalid JSON.
#include <cstddef>
#include <cstdint>
#include <string>

#include "agent/learning/python_literal.h"
#include "agent/learning/study_log.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  auto log = gda::learning::ParseStudyLog(text, "fuzz.log");
  if (log.ok()) {
    for (const auto& d : log->dialogs)
      for (size_t i = 0; i < d.turns.size(); ++i)
        (void)gda::learning::TurnRecord(d.turns[i], static_cast<int>(i) + 1)
            .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  }
  // Whether the bytes read is up to the input; an error must say what is wrong.
  auto literal = gda::learning::ParseWholePythonLiteral(text);
  if (!literal.ok() && literal.status().message().empty()) __builtin_trap();
  auto task = gda::learning::ParseTaskLine(text);
  if (!task.ok() && task.status().message().empty()) __builtin_trap();
  return 0;
}
