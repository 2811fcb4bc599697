// Turns what the person said (an ASR transcript, maybe with a confidence) and
// pointed at into the protocol's input for the question the agent asked:
// yes/no words, "this one" (the object pointed at), "the second one", "none of
// them", a name or room number from a choice list, or free text. When nothing
// fits it says why, so the robot re-asks instead of sending a wrong answer.
// Pure functions; thread-safe.
#ifndef GDA_SERVER_BRIDGE_SPOKEN_INPUT_H_
#define GDA_SERVER_BRIDGE_SPOKEN_INPUT_H_

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "server/bridge/agent_turn.h"

namespace gda::bridge {

struct Heard {
  std::string text;
  double confidence = 1.0;  // 0..1 as the ASR reports it; plain transcripts count as 1
};

// A transcript message is plain text or {"text": "...", "confidence": 0.83};
// anything else reads as plain text.
Heard ParseTranscript(const std::string& message);

struct Understood {
  std::optional<nlohmann::json> input;  // the `say` input, when the words fit the question
  std::string reask;                    // otherwise what the robot says before asking again
};

struct ListenContext {
  const AgentTurn& turn;
  const Directory& directory;
  const std::vector<int>& table;  // the objects on the table, in their order
  std::optional<int> pointed;     // the object pointed at since the question, if any
  double min_confidence = 0.5;
  size_t max_chars = 500;         // hits/hit_text.json's max_input_chars
};

Understood Interpret(const Heard& heard, const ListenContext& context);

// The 1-based position an ordinal phrase names ("the second one", "number 3",
// "last" = `count`), or 0 when there is none.
int OrdinalIn(const std::string& lower_text, int count);

}  // namespace gda::bridge

#endif  // GDA_SERVER_BRIDGE_SPOKEN_INPUT_H_
