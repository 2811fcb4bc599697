// AgentRegistry loads the agents that phases name, once each, and keeps them
// for the life of the server: "seed" is the Initial agent built from data/,
// any other id is the snapshot folder <snapshots_dir>/<id>. Thread-safe: a
// load (seconds) runs without the registry's lock, so workers whose agent is
// loaded are not held up while the admin API opens a phase with a new one;
// callers that want an agent being loaded wait for that one load.
#ifndef GDA_SERVER_HIT_AGENT_REGISTRY_H_
#define GDA_SERVER_HIT_AGENT_REGISTRY_H_

#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include "agent/dialog/dialog_agent.h"
#include "agent/world/world.h"
#include "server/http/metrics.h"

namespace gda::hit {

class AgentRegistry {
 public:
  // `parse_cache_bytes`: each agent's cache of parsed utterances (AgentModel::parse_cache).
  AgentRegistry(std::shared_ptr<const world::World> world, std::string snapshots_dir, bool word_vectors = true,
                size_t parse_cache_bytes = dialog::AgentModel::kParseCacheBytes);

  // The agent for `snapshot_id`, loading it on first use; nullptr (logged) when
  // it cannot be loaded.
  const dialog::Agent* Get(const std::string& snapshot_id);
  // Loads `snapshot_id` now (also after Get failed on it: the files may have
  // been put right since); the error says why it cannot be.
  Status Preload(const std::string& snapshot_id);
  // Each loaded agent's parse cache: hits, misses, bytes and entries, labelled agent="ID".
  void CollectMetrics(http::Metrics& metrics);

 private:
  Result<std::unique_ptr<dialog::DialogAgent>> LoadAgent(const std::string& snapshot_id) const;

  std::shared_ptr<const world::World> world_;
  std::string snapshots_dir_;
  bool word_vectors_;
  size_t parse_cache_bytes_;
  std::mutex mu_;
  std::map<std::string, std::unique_ptr<dialog::DialogAgent>> agents_;
  std::set<std::string> failed_;
  std::map<std::string, std::shared_future<Status>> loading_;  // loads running now, by id
};

}  // namespace gda::hit

#endif  // GDA_SERVER_HIT_AGENT_REGISTRY_H_
