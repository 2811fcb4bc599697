#include "server/hit/hit_plan.h"

#include <random>

#include "server/store/turn_record.h"

namespace gda::hit {
namespace {

nlohmann::json TaskJson(const world::Task& t) {
  nlohmann::json j = {{"action", t.action}};
  for (const auto& [role, value] : t.roles) j[role] = value;
  return j;
}

std::string Caption(const world::World& world, const std::string& c) {
  if (c.rfind("oidx_", 0) == 0) return "this object";
  // Generic on purpose, as in the original: naming the person or room would
  // hand the worker the words the agent is meant to learn from them.
  if (world.office().FindPerson(c)) return "this person";
  return "the room marked X";
}

}  // namespace

std::string PictureUrl(const world::World& world, const std::string& c) {
  if (c.rfind("oidx_", 0) == 0) return "/objects/" + c + ".jpg";
  if (const world::Person* p = world.office().FindPerson(c)) return "/" + p->picture;
  if (const world::Room* r = world.office().FindRoom(c)) return "/" + r->map;
  return "";
}

Result<std::vector<store::DialogRow>> DrawDialogs(const store::PhaseRow& phase, const world::World& world, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::string> types = {"walking", "delivery", "relocation"};
  if (phase.shape == "random") types = {types[rng() % 3]};
  std::vector<store::DialogRow> out;
  for (const std::string& type : types) {
    const world::TaskSplit* split = world.FindSplit(type, phase.split);
    if (!split || split->tasks.empty())
      return Status::NotFound("no " + type + " tasks in split '" + phase.split + "' (hits/tasks/" + type + "_" +
                              phase.split + ".json)");
    store::DialogRow d;
    d.position = static_cast<int>(out.size());
    d.task_type = type;
    d.task = TaskJson(split->tasks[rng() % split->tasks.size()]);
    out.push_back(std::move(d));
  }
  return out;
}

void WriteTaskView(const world::World& world, const store::DialogRow& d, std::string* out) {
  out->append(R"({"position":)").append(std::to_string(d.position)).append(R"(,"type":)");
  store::WriteJsonString(d.task_type, out);
  out->append(R"(,"status":)");
  store::WriteJsonString(d.status, out);
  out->append(R"(,"pictures":[)");
  bool first = true;
  // The order a worker reads the task in: what, to whom, from where, to where.
  for (const char* role : {"patient", "recipient", "source", "goal"}) {
    auto it = d.task.find(role);
    if (it == d.task.end() || !it->is_string()) continue;
    const std::string& c = it->get_ref<const std::string&>();
    const char* kind = c.rfind("oidx_", 0) == 0 ? "object" : world.office().FindPerson(c) ? "person" : "map";
    std::string caption = Caption(world, c);
    // Relocation shows two maps: say which is where from and where to.
    if (std::string_view(role) == "source") caption = "From: " + caption;
    else if (std::string_view(role) == "goal" && d.task.contains("source")) caption = "To: " + caption;
    if (!first) out->push_back(',');
    first = false;
    out->append(R"({"role":")").append(role).append(R"(","kind":")").append(kind).append(R"(","url":)");
    store::WriteJsonString(PictureUrl(world, c), out);
    out->append(R"(,"caption":)");
    store::WriteJsonString(caption, out);
    out->push_back('}');
  }
  const char* text = d.task_type == "walking"    ? "Get the robot to go to the room marked with the red X on the map."
                     : d.task_type == "delivery" ? "Get the robot to bring the object shown to the person shown."
                                                 : "Get the robot to move the object shown from the first room to the "
                                                   "second room.";
  out->append(R"(],"text":")").append(text).append("\"}");
}

nlohmann::json Directory(const world::World& world) {
  nlohmann::json people = nlohmann::json::array(), rooms = nlohmann::json::array();
  for (const world::Person& p : world.office().people()) {
    std::string office;
    for (const world::Room& r : world.office().rooms())
      if (r.owner == p.id) office = r.id;
    people.push_back({{"id", p.id}, {"name", p.display_name}, {"picture", "/" + p.picture}, {"office", office}});
  }
  for (const world::Room& r : world.office().rooms())
    rooms.push_back({{"id", r.id}, {"types", r.types}, {"owner", r.owner}, {"map", "/" + r.map}});
  return {{"people", people}, {"rooms", rooms}};
}

}  // namespace gda::hit
