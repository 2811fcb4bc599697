// The server stores a turn's belief and understanding written straight from
// the agent's structures (stored_turn.h) instead of from their JSON: on the
// turns of real dialogs with the Initial agent (commands, answers, yes/no,
// concept answers, unreadable text, names that need escaping), the stored
// record must be the same, byte for byte, as the whole record's JSON gives.
#include "server/hit/stored_turn.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "agent/dialog/task_dialog.h"
#include "server/hit/work_check.h"
#include "server/store/turn_record.h"
#include "tests/agent/dialog/seed_agent.h"
#include "tests/agent/dialog/transcript.h"

namespace gda::hit {
namespace {

using dialog::SeedAgent;
using dialog::TaskDialog;

TEST(StoredTurn, ARecordWrittenFromTheAgentsStructuresIsStoredAsItsJsonWouldBe) {
  const std::vector<std::vector<std::string>> scripts = {
      {"go to walter 's office", "yes"},
      {"bring the yellow can to bob", "the yellow can", "object:2", "none", "the can", "choice:oidx_11", "no", "yes",
       "mallory", "yes"},
      {"move the yellow can from the kitchen to bob 's office", "the yellow can", "a can", "choice:oidx_11", "yes"},
      {"go to an office", "zqxw vvk", "the office", "choice:3510", "yes"},
      {"deliver", "dr. \"nagel\" caf\u00e9", "bob", "yes", "yes"},
      {"move the object", "the lab", "the lounge", "yes", "no", "yes"},
  };
  int turns = 0, understood = 0;
  for (size_t i = 0; i < scripts.size(); ++i) {
    TaskDialog d(&SeedAgent(), {{10, 3, 27, 7}, 100 + i, {}, {}});
    d.Open();
    for (const std::string& in : scripts[i]) {
      if (d.done()) break;
      auto out = d.Respond(dialog::Input(in));
      if (!out.ok()) continue;  // an input this question does not take
      const nlohmann::json whole = d.TurnRecord();
      std::string want, belief, understanding, got;
      store::WriteStoredRecord(whole, &want);
      if (const dialog::BeliefState* b = d.TurnBelief()) WriteStoredBelief(*b, &belief);
      std::optional<bool> made;
      if (const dialog::UnderstandingRecord* u = d.TurnUnderstanding()) {
        WriteStoredUnderstanding(*u, &understanding);
        made = u->MadeSomethingOf();
        ++understood;
      }
      const nlohmann::json bare = d.TakeTurnRecordBare();
      EXPECT_FALSE(bare.contains("belief") || bare.contains("understanding"));
      store::WriteStoredRecord(bare, belief, understanding, &got);
      ASSERT_EQ(got, want) << "script " << i << " after '" << in << "'";
      // The work check reads the same of the text from the flag as from the record.
      const nlohmann::json input = dialog::ToJson(dialog::Input(in));
      const nlohmann::json asked = {{"expects", "text"}};
      EXPECT_EQ(IsOnTask(input, asked, whole), IsOnTask(input, asked, bare, made)) << in;
      ++turns;
    }
  }
  std::printf("%d turns, %d with an understanding\n", turns, understood);
  EXPECT_GE(turns, 18);
  EXPECT_GE(understood, 10);
}

}  // namespace
}  // namespace gda::hit
