#include "server/hit/agent_registry.h"

#include <spdlog/spdlog.h>

#include <filesystem>

namespace gda::hit {

AgentRegistry::AgentRegistry(std::shared_ptr<const world::World> world, std::string snapshots_dir, bool word_vectors,
                             size_t parse_cache_bytes)
    : world_(std::move(world)),
      snapshots_dir_(std::move(snapshots_dir)),
      word_vectors_(word_vectors),
      parse_cache_bytes_(parse_cache_bytes) {}

Result<std::unique_ptr<dialog::DialogAgent>> AgentRegistry::LoadAgent(const std::string& id) const {
  if (id == "seed") {
    auto model = dialog::AgentModel::BuildSeed(world_, dialog::SeedOptions::WithVectors(word_vectors_));
    if (!model.ok()) return model.status();
    (*model)->parse_cache().Resize(parse_cache_bytes_);
    return std::make_unique<dialog::DialogAgent>(std::move(*model), id);
  }
  // Ids name folders under the snapshots directory; nothing else is reachable.
  if (id.empty() || id.find('/') != std::string::npos || id.find("..") != std::string::npos)
    return Status::InvalidArgument("snapshot id '" + id + "' is not a folder name");
  auto model = dialog::AgentModel::Load(snapshots_dir_ + "/" + id, world_, word_vectors_);
  if (!model.ok()) return model.status();
  (*model)->parse_cache().Resize(parse_cache_bytes_);
  return std::make_unique<dialog::DialogAgent>(std::move(*model), id);
}

void AgentRegistry::CollectMetrics(http::Metrics& metrics) {
  metrics.Describe("gda_parse_cache_hits_total", "counter", "utterances whose parses an agent had read before");
  metrics.Describe("gda_parse_cache_misses_total", "counter", "utterances an agent parsed (and kept, unless cut short)");
  metrics.Describe("gda_parse_cache_bytes", "gauge", "memory the parse cache holds (--parse-cache-mb)");
  metrics.Describe("gda_parse_cache_entries", "gauge", "utterances in the parse cache");
  std::lock_guard<std::mutex> lock(mu_);
  for (const auto& [id, agent] : agents_) {
    const parser::ParseCache& cache = agent->model().parse_cache();
    const std::string label = "agent=\"" + id + "\"";
    metrics.Set("gda_parse_cache_hits_total", static_cast<double>(cache.hits()), label);
    metrics.Set("gda_parse_cache_misses_total", static_cast<double>(cache.misses()), label);
    metrics.Set("gda_parse_cache_bytes", static_cast<double>(cache.bytes()), label);
    metrics.Set("gda_parse_cache_entries", static_cast<double>(cache.size()), label);
  }
}

Status AgentRegistry::Preload(const std::string& id) {
  std::promise<Status> loaded;
  std::shared_future<Status> running;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (agents_.count(id)) return Status::Ok();
    if (auto it = loading_.find(id); it != loading_.end()) running = it->second;
    else loading_.emplace(id, loaded.get_future().share());
  }
  if (running.valid()) return running.get();  // another caller is loading it
  // Without the lock: other agents' Gets go on. No exception may skip the
  // promise below, or every caller waiting on this load would wait forever.
  Result<std::unique_ptr<dialog::DialogAgent>> agent = Status::IoError("not loaded");
  try {
    agent = LoadAgent(id);
  } catch (const std::exception& e) {
    agent = Status::IoError(std::string("loading threw: ") + e.what());
  }
  const Status status = agent.ok() ? Status::Ok() : agent.status();
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (agent.ok()) {
      agents_[id] = std::move(*agent);
      failed_.erase(id);  // repaired since a worker's Get failed on it
    }
    loading_.erase(id);
  }
  loaded.set_value(status);
  return status;
}

const dialog::Agent* AgentRegistry::Get(const std::string& id) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = agents_.find(id);
    if (it != agents_.end()) return it->second.get();
    if (failed_.count(id)) return nullptr;
  }
  if (Status s = Preload(id); !s.ok()) {
    spdlog::error("agent snapshot '{}' cannot be loaded: {}", id, s.message());
    std::lock_guard<std::mutex> lock(mu_);
    failed_.insert(id);  // reported once; a restart retries
    return nullptr;
  }
  std::lock_guard<std::mutex> lock(mu_);
  return agents_.at(id).get();
}

}  // namespace gda::hit
