// A TermPool stores typed lambda terms hash-consed: every distinct term is one
// node and a TermId, so structurally equal terms share storage and compare by id.
// A pool is either a base pool (owning lexicon terms) or an overlay on a frozen
// base (one per parse, freed with it); overlay ids continue the base's ids and
// lookups consult the base first. The pool refers to, but does not own, the
// Ontology. Not thread-safe; the base must not change while overlays exist.
#ifndef GDA_AGENT_SEMANTICS_TERM_POOL_H_
#define GDA_AGENT_SEMANTICS_TERM_POOL_H_

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "agent/semantics/ontology.h"

namespace gda::semantics {

using TermId = int32_t;
using VarId = int32_t;
inline constexpr TermId kNoTerm = -1;

enum class TermKind : uint8_t { kConstant, kVariable, kLambda, kApply, kAnd };

struct TermNode {
  TermKind kind = TermKind::kConstant;
  TypeId type = kNoType;
  int32_t sym = -1;        // ConstId (constant), VarId (variable, lambda binder)
  TypeId aux = kNoType;    // lambda: the binder's type
  uint32_t first = 0;      // first child in the owning pool's child store
  uint32_t count = 0;      // lambda: 1 (body); apply: head then args; and: conjuncts
  uint32_t fv_first = 0;   // free variables, sorted, in the owning pool's store
  uint32_t fv_count = 0;
  uint64_t hash = 0;       // structural hash
  TermId next = kNoTerm;   // next node with the same hash bucket key
};

class TermPool {
 public:
  explicit TermPool(Ontology* ontology);
  // An overlay on `base`, which must outlive it and stay unchanged meanwhile;
  // room for about `expected_terms` made up front (a parse's: a thousand).
  explicit TermPool(const TermPool* base, size_t expected_terms = 1024);
  TermPool(const TermPool&) = delete;
  TermPool& operator=(const TermPool&) = delete;

  Ontology& ontology() const { return *ontology_; }
  TypeTable& types() const { return ontology_->types(); }

  // ---- structure
  const TermNode& node(TermId t) const;
  TermKind kind(TermId t) const { return node(t).kind; }
  TypeId type(TermId t) const { return node(t).type; }
  uint32_t child_count(TermId t) const { return node(t).count; }
  TermId child(TermId t, uint32_t k) const;
  // Lambda accessors.
  VarId binder(TermId t) const { return node(t).sym; }
  TypeId binder_type(TermId t) const { return node(t).aux; }
  TermId body(TermId t) const { return child(t, 0); }
  bool HasFree(TermId t, VarId v) const;
  bool IsClosed(TermId t) const { return node(t).fv_count == 0; }
  std::vector<VarId> FreeVars(TermId t) const;
  size_t size() const { return base_size_ + nodes_.size(); }
  // About the memory this pool holds beyond its base (for caches' budgets).
  size_t LocalBytes() const;

  // ---- variables
  VarId InternVar(std::string_view name);
  // A variable distinct from every variable seen so far; `hint` seeds its name.
  VarId FreshVar(std::string_view hint);
  const std::string& VarName(VarId v) const;
  // A hash of the variable's name: the same in every pool, so node hashes
  // (and the canonical order of commutative arguments) do not depend on which
  // pool interned a variable first.
  uint64_t VarHash(VarId v) const;

  // ---- construction; each returns kNoTerm when the types do not fit.
  TermId Const(semantics::ConstId c);
  TermId Var(VarId v, TypeId type);
  TermId Lambda(VarId v, TypeId var_type, TermId body);
  // head(args...) with a constant or variable head, as written in the notation.
  TermId ApplyHead(TermId head, const std::vector<TermId>& args);
  // and(c1, c2, ...): two or more conjuncts of one type that ends in t.
  TermId And(const std::vector<TermId>& conjuncts);

  // ---- reduction (term_pool_reduce.cc)
  // f applied to a, beta-reduced: a lambda substitutes (capture-avoiding), an
  // and of predicates distributes, a partial application gains an argument.
  // Memoized per (f, a). kNoTerm when a's type is not f's argument type.
  TermId Apply(TermId f, TermId a);
  // x replaced by value in t (capture-avoiding), with redexes it creates reduced.
  TermId Substitute(TermId t, VarId x, TermId value);
  // The long beta-eta normal form with bound variables named by depth, `and`
  // flattened, sorted and deduplicated, commutative arguments sorted. Two terms
  // are equal up to alpha and commutativity iff their canonical ids are equal.
  // An overlay takes a base term's form from the base's memo when the base has
  // computed it (the same id it would build: canonical variables are interned
  // by name, bases first), so canonicalise lexicon terms in the base, once.
  TermId Canonical(TermId t);
  bool Equivalent(TermId a, TermId b) { return Canonical(a) == Canonical(b); }
  // A copy of t whose bound variables have readable distinct names (x, y, z
  // for entities, P, Q, R for predicates), for printing and for lexicon files.
  TermId Prettify(TermId t);
  // A copy into this pool of term t from pool `from` (which may be unrelated).
  TermId Import(const TermPool& from, TermId t);

  // The distinct constants occurring in t.
  void CollectConstants(TermId t, std::vector<semantics::ConstId>* out) const;
  // Number of nodes in the tree of t (shared subterms counted each time).
  int TreeSize(TermId t) const;

 private:
  TermId Intern(TermKind kind, TypeId type, int32_t sym, TypeId aux, const TermId* kids, uint32_t n);
  TermId FindLocal(uint64_t hash, TermKind kind, TypeId type, int32_t sym, TypeId aux, const TermId* kids,
                   uint32_t n) const;
  bool SameNode(TermId id, TermKind kind, TypeId type, int32_t sym, TypeId aux, const TermId* kids,
                uint32_t n) const;
  const uint32_t* FreeVarData(TermId t) const;

  TermId CanonicalAt(TermId t, std::vector<std::pair<VarId, VarId>>* env);
  const TermId* BaseCanonical(TermId t) const;
  TermId EtaExpand(TermId t, std::vector<std::pair<VarId, VarId>>* env);
  VarId CanonicalVar(size_t depth);
  TermId PrettifyAt(TermId t, std::vector<std::pair<VarId, VarId>>* env, int* entity_n, int* pred_n);
  TermId ImportAt(const TermPool& from, TermId t, std::unordered_map<TermId, TermId>* memo);

  Ontology* ontology_;
  const TermPool* base_ = nullptr;
  TermId base_size_ = 0;
  VarId base_vars_ = 0;
  std::vector<TermNode> nodes_;
  std::vector<TermId> kids_;
  std::vector<uint32_t> fvs_;
  std::unordered_map<uint64_t, TermId> index_;  // hash -> first node, chained by `next`
  std::vector<std::string> var_names_;
  std::vector<uint64_t> var_hashes_;
  std::unordered_map<std::string, VarId> var_index_;
  uint64_t fresh_counter_ = 0;
  std::unordered_map<uint64_t, TermId> apply_memo_;
  std::unordered_map<TermId, TermId> canonical_memo_;
  std::vector<VarId> canonical_vars_;
  std::vector<uint32_t> fv_scratch_;  // Intern's free-variable buffer
};

}  // namespace gda::semantics

#endif  // GDA_AGENT_SEMANTICS_TERM_POOL_H_
