// Writes a term in the lexicon's notation, the inverse of ReadTerm: reading
// the output gives back the same term (same id in the same pool).
#ifndef GDA_AGENT_SEMANTICS_TERM_WRITER_H_
#define GDA_AGENT_SEMANTICS_TERM_WRITER_H_

#include <string>

#include "agent/semantics/term_pool.h"

namespace gda::semantics {

std::string WriteTerm(const TermPool& pool, TermId t);

}  // namespace gda::semantics

#endif  // GDA_AGENT_SEMANTICS_TERM_WRITER_H_
