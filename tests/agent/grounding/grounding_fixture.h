// The real ontology and office, loaded once per test binary.
#ifndef GDA_TESTS_AGENT_GROUNDING_GROUNDING_FIXTURE_H_
#define GDA_TESTS_AGENT_GROUNDING_GROUNDING_FIXTURE_H_

#include <gtest/gtest.h>

#include "agent/grounding/grounder.h"
#include "agent/semantics/term_reader.h"

namespace gda::grounding {

struct RealWorld {
  semantics::Ontology ontology;
  world::Office office;
  KnowledgeBase kb;

  static RealWorld& Get() {
    static RealWorld* w = [] {
      auto ont = semantics::Ontology::Load(std::string(GDA_TEST_DATA_DIR) + "/parsing/ont.lex");
      EXPECT_TRUE(ont.ok()) << ont.status().message();
      auto office = world::Office::Load(std::string(GDA_TEST_DATA_DIR) + "/office");
      EXPECT_TRUE(office.ok()) << office.status().message();
      auto* rw = new RealWorld{std::move(*ont), std::move(*office), {}};
      auto kb = KnowledgeBase::Build(rw->office, rw->ontology);
      EXPECT_TRUE(kb.ok()) << kb.status().message();
      rw->kb = std::move(*kb);
      return rw;
    }();
    return *w;
  }

  semantics::ConstId C(const std::string& name) const { return *ontology.Find(name); }
};

}  // namespace gda::grounding

#endif  // GDA_TESTS_AGENT_GROUNDING_GROUNDING_FIXTURE_H_
