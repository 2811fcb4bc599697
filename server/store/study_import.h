// Imports the original studies' conversations (condition folders read by
// learning::ReadStudySession) into the HIT tables as one phase's assignments:
// one assignment, session and survey per uid, its dialogs, turns, concept
// labels and synonymy answers, in one transaction per uid. Importing a folder
// again adds nothing (assignment_id "study:<folder>:<uid>"). Not thread-safe.
#ifndef GDA_SERVER_STORE_STUDY_IMPORT_H_
#define GDA_SERVER_STORE_STUDY_IMPORT_H_

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "agent/learning/study_log.h"
#include "agent/util/status.h"
#include "server/store/database.h"

namespace gda::store {

struct StudyImportOptions {
  std::string phase;                             // created if missing
  std::string condition = "initial";             // the agent condition the workers are recorded under
  std::string snapshot = "study-original";       // the snapshot id the phase names (the original Python agent)
  std::optional<learning::StudyShape> shape;     // default: guessed per folder (GuessStudyShape)
};

struct StudyImportCounts {
  int64_t sessions = 0, dialogs = 0, turns = 0, labels = 0, synonymy = 0, surveys = 0;
  int64_t skipped_files = 0;       // uids not imported because a file could not be read
  int64_t already_imported = 0;    // uids found in the store already
  int64_t unattached_labels = 0;   // labels of <uid>.json with no logged turn to hold them (not stored)
  int64_t unattached_synonymy = 0;
  std::vector<std::string> errors;  // "path:line: what", one per skipped uid
  nlohmann::json ToJson() const;
};

// Called after each uid with (done, total) over all folders.
using StudyImportProgress = std::function<void(size_t done, size_t total)>;

// Imports every uid of `folders`. A uid whose files cannot be read is skipped
// whole and reported in `errors`; a database error stops the import and is returned.
Result<StudyImportCounts> ImportStudyFolders(Database& db, const std::vector<std::string>& folders,
                                             const StudyImportOptions& options, const StudyImportProgress& progress = {});

// The folder's name in assignment ids: the path below its "study" folder
// ("icra2019/fold0/train"), else its normalised absolute path.
std::string StudyFolderName(const std::string& folder);
// The 8 objects shown in that training fold (fold0 by default).
std::vector<int> StudyNearbyObjects(const std::string& folder);

}  // namespace gda::store

#endif  // GDA_SERVER_STORE_STUDY_IMPORT_H_
