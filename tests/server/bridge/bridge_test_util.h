// The office directory the tests speak about: a few people and rooms of the
// built-in world, shaped as /api/world serves them.
#ifndef GDA_TESTS_SERVER_BRIDGE_BRIDGE_TEST_UTIL_H_
#define GDA_TESTS_SERVER_BRIDGE_BRIDGE_TEST_UTIL_H_

#include <nlohmann/json.hpp>

#include "server/bridge/agent_turn.h"

namespace gda::bridge {

inline nlohmann::json TestWorld() {
  return nlohmann::json::parse(R"({"people":[
    {"id":"b","name":"Robert \"Bob\" Brown","office":"3510"},
    {"id":"d","name":"David \"Dave\" Daniel","office":"3420"},
    {"id":"h","name":"Dr. Heidi Hughes","office":"3402"},
    {"id":"p","name":"Peggy Parker, Intern","office":"3508"}],
    "rooms":[{"id":"3510"},{"id":"3420"},{"id":"3402"},{"id":"3508"},{"id":"3506"},{"id":"3414a"},{"id":"3520"}]})");
}

inline Directory TestDirectory() { return std::move(*Directory::FromJson(TestWorld())); }

}  // namespace gda::bridge

#endif  // GDA_TESTS_SERVER_BRIDGE_BRIDGE_TEST_UTIL_H_
