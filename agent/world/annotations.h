// The perceptual vocabulary of the I-Spy games (predicates.txt) and the human
// annotations of which words apply to which objects (annotations.csv). Plain
// values; safe to share between threads once loaded.
#ifndef GDA_AGENT_WORLD_ANNOTATIONS_H_
#define GDA_AGENT_WORLD_ANNOTATIONS_H_

#include <string>
#include <vector>

#include "agent/util/status.h"
#include "agent/world/objects.h"

namespace gda::world {

struct Annotation {
  int oidx = 0;
  std::string predicate;
  bool label = false;  // true when the word applies to the object
};

// One word per line; blank lines and '#' comments are skipped; duplicates are errors.
Result<std::vector<std::string>> LoadPredicates(const std::string& path);

// Reads `oidx,predicate,label` rows. Every predicate must be in `predicates`, every
// object in `objects`, every label 0 or 1, and no (object, predicate) twice.
Result<std::vector<Annotation>> LoadAnnotations(const std::string& path, const std::vector<std::string>& predicates,
                                                const ObjectSet& objects);

}  // namespace gda::world

#endif  // GDA_AGENT_WORLD_ANNOTATIONS_H_
