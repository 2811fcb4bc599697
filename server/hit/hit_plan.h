// What a HIT consists of: the tasks drawn for an assignment from its phase's
// split and shape, each task as the pictures a worker sees, and the office
// directory (people, rooms) the page uses to show referents. Pure functions
// of the world; thread-safe.
#ifndef GDA_SERVER_HIT_HIT_PLAN_H_
#define GDA_SERVER_HIT_HIT_PLAN_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "agent/util/status.h"
#include "agent/world/world.h"
#include "server/store/hit_tables.h"
#include "server/store/phase_tables.h"

namespace gda::hit {

// paper: walking, delivery, relocation in that order; random: one of them;
// init: all three (command + rephrasing only). One task of each type drawn with `seed`.
Result<std::vector<store::DialogRow>> DrawDialogs(const store::PhaseRow& phase, const world::World& world, uint64_t seed);

// {"position", "type", "status", "pictures": [{"role", "kind", "url", "caption"}], "text"}, appended to
// `out` as JSON text (the state message is written without a tree: it goes out at every page load and task).
void WriteTaskView(const world::World& world, const store::DialogRow& dialog, std::string* out);

// {"people": [{"id", "name", "picture", "office"}], "rooms": [{"id", "types", "owner", "map"}]}
nlohmann::json Directory(const world::World& world);

// The URL of a referent's picture: a room's map, a person's picture, an object's photo.
std::string PictureUrl(const world::World& world, const std::string& constant);

}  // namespace gda::hit

#endif  // GDA_SERVER_HIT_HIT_PLAN_H_
