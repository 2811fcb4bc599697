#include "agent/semantics/term_writer.h"

namespace gda::semantics {

namespace {

void Write(const TermPool& pool, TermId t, std::string* out) {
  if (t == kNoTerm) {
    *out += "<none>";
    return;
  }
  const TermNode& n = pool.node(t);
  switch (n.kind) {
    case TermKind::kConstant:
      *out += pool.ontology().constant(n.sym).name;
      return;
    case TermKind::kVariable:
      *out += pool.VarName(n.sym);
      return;
    case TermKind::kLambda:
      *out += "lambda ";
      *out += pool.VarName(n.sym);
      *out += ':';
      *out += pool.types().ToString(n.aux);
      *out += ".(";
      Write(pool, pool.child(t, 0), out);
      *out += ')';
      return;
    case TermKind::kApply:
    case TermKind::kAnd: {
      uint32_t k = 0;
      if (n.kind == TermKind::kAnd) {
        *out += "and";
      } else {
        Write(pool, pool.child(t, 0), out);
        k = 1;
      }
      *out += '(';
      for (uint32_t first = k; k < n.count; ++k) {
        if (k != first) *out += ", ";
        Write(pool, pool.child(t, k), out);
      }
      *out += ')';
      return;
    }
  }
}

}  // namespace

std::string WriteTerm(const TermPool& pool, TermId t) {
  std::string out;
  Write(pool, t, &out);
  return out;
}

}  // namespace gda::semantics
