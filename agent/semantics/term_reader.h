// Reads lambda terms in the lexicon's notation into a TermPool:
//   lambda x:i.(bring(x, m))   and(P(y), possesses(x, y))   a_l(lambda x:l.(pod(x)))
// Names resolve to the innermost bound variable, else to an ontology constant.
// Every term is type-checked; errors say what is wrong and at which column.
#ifndef GDA_AGENT_SEMANTICS_TERM_READER_H_
#define GDA_AGENT_SEMANTICS_TERM_READER_H_

#include <string_view>

#include "agent/semantics/term_pool.h"
#include "agent/util/status.h"

namespace gda::semantics {

// Parses `text` (the whole of it) into `pool`. Returns the term or an
// InvalidArgument status; `pool` may gain unused nodes on error.
Result<TermId> ReadTerm(TermPool* pool, std::string_view text);

}  // namespace gda::semantics

#endif  // GDA_AGENT_SEMANTICS_TERM_READER_H_
