#include "agent/world/world.h"

#include <cstdlib>
#include <set>

namespace gda::world {

WorldPaths WorldPaths::Default() {
  WorldPaths paths;
  const char* data = std::getenv("GDA_WORLD_DIR");
  const char* hits = std::getenv("GDA_HITS_DIR");
  paths.data_dir = data ? data : std::string(GDA_SOURCE_DIR) + "/data";
  paths.hits_dir = hits ? hits : std::string(GDA_SOURCE_DIR) + "/hits";
  return paths;
}

Result<World> World::Load(const WorldPaths& paths) {
  World world;
  world.paths_ = paths;
  auto office = Office::Load(paths.data_dir + "/office");
  if (!office.ok()) return office.status();
  world.office_ = std::move(*office);
  auto objects = ObjectSet::Load(paths.data_dir + "/ispy32");
  if (!objects.ok()) return objects.status();
  world.objects_ = std::move(*objects);
  auto predicates = LoadPredicates(paths.data_dir + "/ispy32/predicates.txt");
  if (!predicates.ok()) return predicates.status();
  world.predicates_ = std::move(*predicates);
  auto annotations = LoadAnnotations(paths.data_dir + "/ispy32/annotations.csv", world.predicates_, world.objects_);
  if (!annotations.ok()) return annotations.status();
  world.annotations_ = std::move(*annotations);
  auto splits = LoadTaskSplits(paths.hits_dir + "/tasks", world.office_, world.objects_);
  if (!splits.ok()) return splits.status();
  world.task_splits_ = std::move(*splits);
  return world;
}

const TaskSplit* World::FindSplit(const std::string& type, const std::string& split) const {
  for (const TaskSplit& s : task_splits_)
    if (s.type == type && s.split == split) return &s;
  return nullptr;
}

nlohmann::json World::Summary() const {
  nlohmann::json j;
  j["data_dir"] = paths_.data_dir;
  j["hits_dir"] = paths_.hits_dir;
  j["rooms"] = office_.rooms().size();
  j["people"] = office_.people().size();
  j["facts"] = office_.facts().size();
  j["fact_counts"] = office_.FactCounts();
  j["objects"] = objects_.objects().size();
  nlohmann::json splits = nlohmann::json::object();
  for (const Object& o : objects_.objects()) splits[o.split] = splits.value(o.split, 0) + 1;
  j["object_splits"] = splits;
  nlohmann::json contexts = nlohmann::json::array();
  for (const FeatureContext& c : objects_.contexts()) {
    int trials = c.row_oidx.empty() ? 0 : static_cast<int>(c.RowsOf(c.row_oidx.front()).size());
    contexts.push_back({{"name", c.name}, {"dim", c.dim}, {"observations", c.row_oidx.size()}, {"trials_per_object", trials}});
  }
  j["contexts"] = contexts;
  j["predicates"] = predicates_.size();
  j["annotations"] = annotations_.size();
  std::set<int> annotated;
  for (const Annotation& a : annotations_) annotated.insert(a.oidx);
  j["annotated_objects"] = annotated.size();
  nlohmann::json tasks = nlohmann::json::object();
  for (const TaskSplit& s : task_splits_) tasks[s.type][s.split] = s.tasks.size();
  j["tasks"] = tasks;
  return j;
}

}  // namespace gda::world
