// The built-in world: the office, the ISPY32 objects with their features, the
// perceptual vocabulary and annotations, and the task splits. Loaded once at
// start, then immutable and shared read-only by every dialog.
#ifndef GDA_AGENT_WORLD_WORLD_H_
#define GDA_AGENT_WORLD_WORLD_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "agent/util/status.h"
#include "agent/world/annotations.h"
#include "agent/world/objects.h"
#include "agent/world/office.h"
#include "agent/world/tasks.h"

namespace gda::world {

struct WorldPaths {
  std::string data_dir;  // holds office/, ispy32/, parsing/
  std::string hits_dir;  // holds tasks/
  // The project's own data/ and hits/ (found from GDA_WORLD_DIR / GDA_HITS_DIR, or the source tree).
  static WorldPaths Default();
};

class World {
 public:
  // Loads everything under `paths`; the first problem found is returned and
  // nothing is half-loaded.
  static Result<World> Load(const WorldPaths& paths);

  const WorldPaths& paths() const { return paths_; }
  const Office& office() const { return office_; }
  const ObjectSet& objects() const { return objects_; }
  const std::vector<std::string>& predicates() const { return predicates_; }
  const std::vector<Annotation>& annotations() const { return annotations_; }
  const std::vector<TaskSplit>& task_splits() const { return task_splits_; }
  const TaskSplit* FindSplit(const std::string& type, const std::string& split) const;

  // What `gda world --json` prints: counts, contexts and dimensions, task counts.
  nlohmann::json Summary() const;

 private:
  WorldPaths paths_;
  Office office_;
  ObjectSet objects_;
  std::vector<std::string> predicates_;
  std::vector<Annotation> annotations_;
  std::vector<TaskSplit> task_splits_;
};

}  // namespace gda::world

#endif  // GDA_AGENT_WORLD_WORLD_H_
