// A turn's belief and understanding written straight to the text the store
// keeps of them (store/turn_record.h), from the agent's own structures: their
// JSON trees were the largest a turn built, only to be shortened and dropped.
#ifndef GDA_SERVER_HIT_STORED_TURN_H_
#define GDA_SERVER_HIT_STORED_TURN_H_

#include <string>

#include "agent/dialog/belief_state.h"
#include "agent/dialog/understanding.h"

namespace gda::hit {

// What WriteStoredRecord writes for the record's "belief" with belief.ToJson() there.
void WriteStoredBelief(const dialog::BeliefState& belief, std::string* out);
// What WriteStoredRecord writes for the record's "understanding" with u.ToJson() there.
void WriteStoredUnderstanding(const dialog::UnderstandingRecord& u, std::string* out);

}  // namespace gda::hit

#endif  // GDA_SERVER_HIT_STORED_TURN_H_
