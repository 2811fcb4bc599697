// A LabelSet is a batch of perceptual labels: per predicate, per object, the
// votes people gave (annotations.csv, or labels gathered in dialogs). Files are
// `oidx,predicate,label` CSV; a repeated (object, predicate) row is one more
// vote. Plain value; safe to share once loaded.
#ifndef GDA_AGENT_PERCEPTION_LABEL_SET_H_
#define GDA_AGENT_PERCEPTION_LABEL_SET_H_

#include <map>
#include <set>
#include <string>
#include <vector>

#include "agent/perception/concept_model.h"
#include "agent/util/status.h"
#include "agent/world/annotations.h"
#include "agent/world/objects.h"

namespace gda::perception {

struct LabelSet {
  std::map<std::string, std::map<int, LabelVotes>> votes;  // predicate -> oidx -> votes

  void Add(const std::string& predicate, int oidx, bool applies);
  // Sets the vote counts of one (predicate, object), e.g. from the store's
  // per-(predicate, object) counts; 0 and 0 removes the entry.
  void Set(const std::string& predicate, int oidx, int positive, int negative);
  // The labels of the objects in `keep` only.
  LabelSet Restrict(const std::set<int>& keep) const;
  // Objects with a label for any predicate, ascending.
  std::vector<int> Objects() const;
  // Majority classes of `predicate`: objects voted positive / negative (ties excluded).
  int CountClass(const std::string& predicate, int cls) const;

  static LabelSet FromAnnotations(const std::vector<world::Annotation>& annotations);
};

// Reads `oidx,predicate,label` rows (header required). Every object must be in
// `objects`, every predicate lower-case letters, '_' or '-', every label 0 or 1.
// Errors read "path:line: what is wrong".
Result<LabelSet> LoadLabelFile(const std::string& path, const world::ObjectSet& objects);

}  // namespace gda::perception

#endif  // GDA_AGENT_PERCEPTION_LABEL_SET_H_
