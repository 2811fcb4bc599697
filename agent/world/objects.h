// The ISPY32 objects and what a robot arm sensed of them: per behavior-modality
// context (drop-audio, look-fc7, ...) a matrix of trials, one row per
// (object, trial). Immutable after loading; safe to share between threads.
#ifndef GDA_AGENT_WORLD_OBJECTS_H_
#define GDA_AGENT_WORLD_OBJECTS_H_

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "agent/util/status.h"

namespace gda::world {

struct Object {
  int oidx = 0;        // index in the ontology: constant "oidx_<oidx>"
  std::string name;    // e.g. diced_tomatoes_can_full
  std::string split;   // test, train1, train2, train3
  std::string image;   // path relative to the ispy32 folder
  std::string Constant() const { return "oidx_" + std::to_string(oidx); }
};

// One behavior-modality context, e.g. lift-haptics: 60 dims, 5 trials per object.
struct FeatureContext {
  std::string name;      // "lift-haptics"
  std::string behavior;  // "lift"
  std::string modality;  // "haptics"
  int dim = 0;
  std::vector<int> row_oidx;   // object of each row
  std::vector<int> row_trial;  // trial number of each row
  Eigen::MatrixXf features;    // rows = observations, cols = dim

  // Rows of `oidx` in file order; empty when the object was not explored.
  std::vector<int> RowsOf(int oidx) const;
};

class ObjectSet {
 public:
  // Reads objects.csv and every features/<behavior>-<modality>.csv under `dir`.
  // Every object must have the same number of trials in every context and every
  // value must be a finite number. Errors name file and line.
  static Result<ObjectSet> Load(const std::string& dir);

  const std::vector<Object>& objects() const { return objects_; }
  const std::vector<FeatureContext>& contexts() const { return contexts_; }
  const Object* Find(int oidx) const;
  // Objects whose split is `split` ("test", "train1", ...), by oidx.
  std::vector<int> InSplit(const std::string& split) const;
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  std::vector<Object> objects_;
  std::vector<FeatureContext> contexts_;
};

// Reads one feature file; exposed for tests and tools.
Result<FeatureContext> LoadFeatureContext(const std::string& path, const std::vector<Object>& objects);

}  // namespace gda::world

#endif  // GDA_AGENT_WORLD_OBJECTS_H_
