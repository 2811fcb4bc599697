// The real ISPY32 objects and annotations, loaded once for all perception tests.
#ifndef GDA_TESTS_AGENT_PERCEPTION_TEST_WORLD_H_
#define GDA_TESTS_AGENT_PERCEPTION_TEST_WORLD_H_

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "agent/perception/context_cache.h"
#include "agent/perception/label_set.h"
#include "agent/world/objects.h"

namespace gda::perception::testing {

inline const std::string kIspyDir = std::string(GDA_TEST_DATA_DIR) + "/ispy32";
inline const std::string kFixtures = std::string(GDA_TEST_FIXTURES_DIR) + "/perception";

inline const world::ObjectSet& Objects() {
  static const world::ObjectSet* objects = [] {
    auto set = world::ObjectSet::Load(kIspyDir);
    if (!set.ok()) throw std::runtime_error(set.status().message());
    return new world::ObjectSet(std::move(*set));
  }();
  return *objects;
}

inline std::shared_ptr<const ContextCache> Cache() {
  static std::shared_ptr<const ContextCache> cache = [] {
    auto c = ContextCache::Build(Objects());
    if (!c.ok()) throw std::runtime_error(c.status().message());
    return std::make_shared<const ContextCache>(std::move(*c));
  }();
  return cache;
}

inline const LabelSet& Annotations() {
  static const LabelSet* labels = [] {
    auto l = LoadLabelFile(kIspyDir + "/annotations.csv", Objects());
    if (!l.ok()) throw std::runtime_error(l.status().message());
    return new LabelSet(std::move(*l));
  }();
  return *labels;
}

}  // namespace gda::perception::testing

#endif  // GDA_TESTS_AGENT_PERCEPTION_TEST_WORLD_H_
