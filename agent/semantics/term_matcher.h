// Reverse application for lexicon induction: given a function f and a target
// meaning T, find the argument s with f(s) = T (higher-order pattern matching
// on canonical forms, modulo commutative order and the `and` a predicate
// variable may absorb); and given an argument a inside T, the function
// lambda v.T[a := v]. Results live in the given pool. Stateless.
#ifndef GDA_AGENT_SEMANTICS_TERM_MATCHER_H_
#define GDA_AGENT_SEMANTICS_TERM_MATCHER_H_

#include <vector>

#include "agent/semantics/term_pool.h"

namespace gda::semantics {

// Arguments s (canonical) such that Apply(f, s) is equivalent to target; at
// most `limit`, empty when none is found.
std::vector<TermId> SolveArgument(TermPool* pool, TermId f, TermId target, int limit = 4);

// lambda v.T' where T' is target with the occurrences of a (an entity, or a
// predicate applied to a variable, or a conjunction of such) replaced by v;
// kNoTerm when a does not occur. The result f satisfies f(a) = target.
TermId AbstractArgument(TermPool* pool, TermId target, TermId a);

}  // namespace gda::semantics

#endif  // GDA_AGENT_SEMANTICS_TERM_MATCHER_H_
