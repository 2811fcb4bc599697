// The agent's text rewritten for speaking: the page's deictic phrases ("here",
// "this person", "this") become the room, the person's name or the object's
// place on the table; room numbers are said as words ("thirty-five ten");
// quotes and markup go; a list question reads its options out and says that
// "none of them" is an answer. Pure functions; thread-safe.
#ifndef GDA_SERVER_BRIDGE_SPEECH_TEXT_H_
#define GDA_SERVER_BRIDGE_SPEECH_TEXT_H_

#include <string>
#include <vector>

#include "server/bridge/agent_turn.h"

namespace gda::bridge {

// 0..99 in words: "seven", "fourteen", "thirty-five".
std::string NumberInWords(int n);
// "first" .. "tenth" for 1..10, else "number N".
std::string OrdinalWord(int n);
// A room id as a speaker says it: "3510" -> "thirty-five ten", "3506" ->
// "thirty-five oh six", "3414a" -> "thirty-four fourteen A"; other ids unchanged.
std::string RoomInWords(const std::string& room);
// How the robot names a constant: a room ("room thirty-five ten", with its
// owner: "Bob's office, room thirty-five ten"), a person (their spoken name),
// an object ("the second object on the table" when `table` holds it, else
// "object twenty-eight").
std::string SpokenReferent(const std::string& constant, const Directory& directory, const std::vector<int>& table);
// The whole output as one utterance for TTS.
std::string SpeakableText(const AgentTurn& turn, const Directory& directory, const std::vector<int>& table);

}  // namespace gda::bridge

#endif  // GDA_SERVER_BRIDGE_SPEECH_TEXT_H_
