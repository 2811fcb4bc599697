// Helpers for dialog tests: a compact notation for worker inputs ("text:go to
// the kitchen", "yes", "no", "object:3", "none", "choice:3510") and a
// transcript of a whole dialog, compared against golden files under
// tests/fixtures/dialog/ (GDA_UPDATE_GOLDEN=1 rewrites them).
#ifndef GDA_TESTS_AGENT_DIALOG_TRANSCRIPT_H_
#define GDA_TESTS_AGENT_DIALOG_TRANSCRIPT_H_

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "agent/dialog/dialog.h"
#include "agent/util/strings.h"

namespace gda::dialog {

inline DialogInput Input(const std::string& s) {
  if (s == "yes") return {InputKind::kYes, "", -1, ""};
  if (s == "no") return {InputKind::kNo, "", -1, ""};
  if (s == "none") return {InputKind::kNoneOfThem, "", -1, ""};
  if (StartsWith(s, "object:")) return {InputKind::kObject, "", std::stoi(s.substr(7)), ""};
  if (StartsWith(s, "choice:")) return {InputKind::kChoice, "", -1, s.substr(7)};
  return {InputKind::kText, StartsWith(s, "text:") ? s.substr(5) : s, -1, ""};
}

inline std::string Describe(const DialogOutput& out) {
  std::string line = "AGENT: " + out.text + " [" + ToString(out.expects);
  for (const RoleSpan& s : out.spans) line += " " + s.role + "=" + s.referent;
  if (!out.options.empty()) line += " options=" + Join(out.options, ",");
  if (out.action) line += " action=" + out.action->ToString();
  return line + "]";
}

// Runs `inputs` through `dialog` (opened here) and returns the transcript.
inline std::string RunScript(Dialog& dialog, const std::vector<std::string>& inputs) {
  std::string t = Describe(dialog.Open()) + "\n";
  for (const std::string& in : inputs) {
    t += "WORKER: " + in + "\n";
    auto out = dialog.Respond(Input(in));
    if (!out.ok()) {
      t += "ERROR: " + out.status().message() + "\n";
      continue;
    }
    t += Describe(*out) + "\n";
  }
  return t;
}

// Compares `actual` with the golden file `name` (or rewrites it under GDA_UPDATE_GOLDEN=1).
inline void ExpectGolden(const std::string& name, const std::string& actual) {
  const std::string path = std::string(GDA_TEST_FIXTURES_DIR) + "/dialog/" + name;
  if (std::getenv("GDA_UPDATE_GOLDEN")) {
    std::ofstream(path) << actual;
    return;
  }
  std::ifstream in(path);
  ASSERT_TRUE(in) << path << " is missing; run with GDA_UPDATE_GOLDEN=1 to create it. Transcript:\n" << actual;
  std::stringstream expected;
  expected << in.rdbuf();
  EXPECT_EQ(expected.str(), actual) << "golden transcript " << path
                                    << " differs (GDA_UPDATE_GOLDEN=1 rewrites it)";
}

}  // namespace gda::dialog

#endif  // GDA_TESTS_AGENT_DIALOG_TRANSCRIPT_H_
