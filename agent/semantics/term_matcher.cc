#include "agent/semantics/term_matcher.h"

#include <algorithm>
#include <functional>

namespace gda::semantics {

namespace {

// Matches a canonical pattern with one metavariable against a canonical
// target. Pattern and target binders correspond through `pairs_`.
class Matcher {
 public:
  Matcher(TermPool* pool, VarId meta, TypeId meta_type) : pool_(*pool), meta_(meta), meta_type_(meta_type) {}

  // Calls `done` with each binding of the metavariable that makes p match t.
  void Match(TermId p, TermId t, const std::function<void(TermId)>& done) {
    MatchAt(p, t, [&] { done(binding_); });
  }

 private:
  using Cont = std::function<void()>;

  bool IsMeta(TermId p) const { return pool_.kind(p) == TermKind::kVariable && pool_.binder(p) == meta_; }
  bool IsMetaApp(TermId p) const {
    return pool_.kind(p) == TermKind::kApply && IsMeta(pool_.child(p, 0));
  }
  bool ContainsMeta(TermId p) const { return pool_.HasFree(p, meta_); }

  // The target variable a pattern variable is paired with, or itself.
  VarId TargetOf(VarId pv) const {
    for (auto it = pairs_.rbegin(); it != pairs_.rend(); ++it) {
      if (it->first == pv) return it->second;
    }
    return pv;
  }
  // True when t mentions a variable bound inside the matched region.
  bool MentionsLocal(TermId t) const {
    for (const auto& pr : pairs_) {
      if (pool_.HasFree(t, pr.second)) return true;
    }
    return false;
  }

  void Bind(TermId value, const Cont& k) {
    value = pool_.Canonical(value);
    if (value == kNoTerm || pool_.type(value) != meta_type_) return;
    if (binding_ != kNoTerm) {
      if (binding_ == value) k();
      return;
    }
    binding_ = value;
    k();
    binding_ = kNoTerm;
  }

  void MatchAt(TermId p, TermId t, const Cont& k) {
    if (!ContainsMeta(p)) {
      if (Same(p, t)) k();
      return;
    }
    if (IsMeta(p)) {
      if (!MentionsLocal(t)) Bind(t, k);
      return;
    }
    if (IsMetaApp(p)) {
      MatchMetaApp(p, t, k);
      return;
    }
    const TermNode pn = pool_.node(p), tn = pool_.node(t);  // copies: matching may intern terms
    if (pn.kind != tn.kind || pn.type != tn.type) return;
    switch (pn.kind) {
      case TermKind::kLambda:
        if (pn.aux != tn.aux) return;
        pairs_.emplace_back(pn.sym, tn.sym);
        MatchAt(pool_.body(p), pool_.body(t), k);
        pairs_.pop_back();
        return;
      case TermKind::kApply: {
        if (pn.count != tn.count || !Same(pool_.child(p, 0), pool_.child(t, 0))) return;
        std::vector<TermId> ps, ts;
        for (uint32_t i = 1; i < pn.count; ++i) {
          ps.push_back(pool_.child(p, i));
          ts.push_back(pool_.child(t, i));
        }
        MatchList(ps, ts, 0, k);
        TermId head = pool_.child(p, 0);
        if (ps.size() == 2 && pool_.kind(head) == TermKind::kConstant &&
            pool_.ontology().constant(pool_.node(head).sym).commutative) {
          std::swap(ts[0], ts[1]);
          MatchList(ps, ts, 0, k);
        }
        return;
      }
      case TermKind::kAnd:
        MatchAnd(p, t, k);
        return;
      default:
        return;
    }
  }

  void MatchList(const std::vector<TermId>& ps, const std::vector<TermId>& ts, size_t i, const Cont& k) {
    if (i == ps.size()) {
      k();
      return;
    }
    MatchAt(ps[i], ts[i], [&] { MatchList(ps, ts, i + 1, k); });
  }

  // meta(w1..wn) with pattern-bound wi: meta := lambda z1..zn. t[ui := zi].
  void MatchMetaApp(TermId p, TermId t, const Cont& k) {
    std::vector<VarId> targets;
    std::vector<TypeId> types;
    for (uint32_t i = 1; i < pool_.child_count(p); ++i) {
      TermId w = pool_.child(p, i);
      if (pool_.kind(w) != TermKind::kVariable) return;  // not a pattern: give up
      targets.push_back(TargetOf(pool_.binder(w)));
      types.push_back(pool_.type(w));
    }
    TermId body = t;
    std::vector<VarId> fresh;
    for (size_t i = 0; i < targets.size(); ++i) {
      fresh.push_back(pool_.FreshVar("m"));
      body = pool_.Substitute(body, targets[i], pool_.Var(fresh[i], types[i]));
    }
    if (MentionsLocal(body)) return;
    for (size_t i = targets.size(); i-- > 0;) body = pool_.Lambda(fresh[i], types[i], body);
    Bind(body, k);
  }

  // Conjunctions: pattern conjuncts match distinct target conjuncts; one
  // meta(w...) conjunct may absorb all target conjuncts left over.
  void MatchAnd(TermId p, TermId t, const Cont& k) {
    std::vector<TermId> fixed;
    TermId absorber = kNoTerm;
    for (uint32_t i = 0; i < pool_.child_count(p); ++i) {
      TermId c = pool_.child(p, i);
      if (IsMetaApp(c) && absorber == kNoTerm) {
        absorber = c;
      } else {
        fixed.push_back(c);
      }
    }
    std::vector<TermId> ts;
    for (uint32_t i = 0; i < pool_.child_count(t); ++i) ts.push_back(pool_.child(t, i));
    if (ts.size() > 8) return;  // bound the search on pathological input
    std::vector<bool> used(ts.size(), false);
    AssignFixed(fixed, 0, ts, &used, absorber, k);
  }

  void AssignFixed(const std::vector<TermId>& fixed, size_t i, const std::vector<TermId>& ts, std::vector<bool>* used,
                   TermId absorber, const Cont& k) {
    if (i == fixed.size()) {
      std::vector<TermId> rest;
      for (size_t j = 0; j < ts.size(); ++j) {
        if (!(*used)[j]) rest.push_back(ts[j]);
      }
      if (absorber == kNoTerm) {
        if (rest.empty()) k();
        return;
      }
      if (rest.empty()) return;
      TermId rest_term = rest.size() == 1 ? rest[0] : pool_.And(rest);
      MatchAt(absorber, rest_term, k);
      return;
    }
    for (size_t j = 0; j < ts.size(); ++j) {
      if ((*used)[j]) continue;
      (*used)[j] = true;
      MatchAt(fixed[i], ts[j], [&] { AssignFixed(fixed, i + 1, ts, used, absorber, k); });
      (*used)[j] = false;
    }
  }

  // Equality of meta-free subterms under the binder correspondence.
  bool Same(TermId p, TermId t) {
    if (pairs_.empty()) return p == t;
    const TermNode& pn = pool_.node(p);
    const TermNode& tn = pool_.node(t);
    if (pn.kind != tn.kind || pn.type != tn.type || pn.count != tn.count) return false;
    switch (pn.kind) {
      case TermKind::kConstant: return pn.sym == tn.sym;
      case TermKind::kVariable: return TargetOf(pn.sym) == tn.sym;
      case TermKind::kLambda: {
        if (pn.aux != tn.aux) return false;
        pairs_.emplace_back(pn.sym, tn.sym);
        bool same = Same(pool_.body(p), pool_.body(t));
        pairs_.pop_back();
        return same;
      }
      default:
        for (uint32_t i = 0; i < pn.count; ++i) {
          if (!Same(pool_.child(p, i), pool_.child(t, i))) return false;
        }
        return true;
    }
  }

  TermPool& pool_;
  VarId meta_;
  TypeId meta_type_;
  TermId binding_ = kNoTerm;
  std::vector<std::pair<VarId, VarId>> pairs_;
};

}  // namespace

std::vector<TermId> SolveArgument(TermPool* pool, TermId f, TermId target, int limit) {
  std::vector<TermId> out;
  if (f == kNoTerm || target == kNoTerm) return out;
  TypeTable& types = pool->types();
  TypeId ft = pool->type(f);
  if (!types.IsFunction(ft) || types.Ret(ft) != pool->type(target)) return out;
  TermId cf = pool->Canonical(f);
  TermId ct = pool->Canonical(target);
  if (pool->kind(cf) != TermKind::kLambda) return out;
  Matcher m(pool, pool->binder(cf), pool->binder_type(cf));
  m.Match(pool->body(cf), ct, [&](TermId s) {
    if (static_cast<int>(out.size()) >= limit) return;
    if (std::find(out.begin(), out.end(), s) != out.end()) return;
    // Check: the solution must reproduce the target exactly.
    if (pool->Canonical(pool->Apply(f, s)) == ct) out.push_back(s);
  });
  return out;
}

namespace {

// Replaces occurrences of `a` (canonical) in canonical t. For an entity, an
// occurrence is the same subterm; for a predicate lambda z.and(c1(z), ...), it
// is the set of conjuncts c1(w), ... over one w, replaced by v(w).
TermId Replace(TermPool& pool, TermId t, TermId a, TermId v, bool* found) {
  TypeTable& types = pool.types();
  bool predicate = types.IsFunction(pool.type(a));
  if (!predicate && t == a) {
    *found = true;
    return v;
  }
  // A copy, not a reference: the recursion below interns terms, and the pool's
  // node table may move (heap-use-after-free found by the dialog fuzzer under ASan).
  const TermNode n = pool.node(t);
  if (predicate && (n.kind == TermKind::kApply || n.kind == TermKind::kAnd) && n.type == types.truth()) {
    TermId body = pool.body(a);
    std::vector<TermId> conj;
    if (pool.kind(body) == TermKind::kAnd) {
      for (uint32_t i = 0; i < pool.child_count(body); ++i) conj.push_back(pool.child(body, i));
    } else {
      conj.push_back(body);
    }
    std::vector<TermId> kids;
    if (n.kind == TermKind::kAnd) {
      for (uint32_t i = 0; i < n.count; ++i) kids.push_back(pool.child(t, i));
    } else {
      kids.push_back(t);
    }
    // The argument w: the first argument of a kid with the first conjunct's head.
    for (TermId kid : kids) {
      if (pool.kind(kid) != TermKind::kApply || pool.child_count(kid) != 2) continue;
      if (pool.kind(conj[0]) != TermKind::kApply || pool.child(kid, 0) != pool.child(conj[0], 0)) continue;
      TermId w = pool.child(kid, 1);
      std::vector<bool> hit(kids.size(), false);
      bool all = true;
      for (TermId c : conj) {
        TermId inst = pool.Substitute(c, pool.binder(a), w);
        auto it = std::find(kids.begin(), kids.end(), inst);
        if (it == kids.end()) {
          all = false;
          break;
        }
        hit[static_cast<size_t>(it - kids.begin())] = true;
      }
      if (!all) continue;
      *found = true;
      std::vector<TermId> rest{pool.Apply(v, w)};
      for (size_t i = 0; i < kids.size(); ++i) {
        if (!hit[i]) rest.push_back(kids[i]);
      }
      return rest.size() == 1 ? rest[0] : pool.And(rest);
    }
  }
  if (n.count == 0) return t;
  std::vector<TermId> kids;
  bool changed = false;
  for (uint32_t i = 0; i < n.count; ++i) {
    TermId c = pool.child(t, i);
    TermId r = (n.kind == TermKind::kApply && i == 0) ? c : Replace(pool, c, a, v, found);
    changed |= r != c;
    kids.push_back(r);
  }
  if (!changed) return t;
  switch (n.kind) {
    case TermKind::kLambda:
      return pool.Lambda(n.sym, n.aux, kids[0]);
    case TermKind::kAnd:
      return pool.And(kids);
    case TermKind::kApply: {
      TermId head = kids[0];
      kids.erase(kids.begin());
      return pool.ApplyHead(head, kids);
    }
    default:
      return t;
  }
}

}  // namespace

TermId AbstractArgument(TermPool* pool, TermId target, TermId a) {
  if (target == kNoTerm || a == kNoTerm) return kNoTerm;
  TermId ca = pool->Canonical(a);
  TermId ct = pool->Canonical(target);
  TypeTable& types = pool->types();
  TypeId at = pool->type(ca);
  if (types.IsFunction(at)) {
    // Only predicates over entities: lambda z.c(z) or a conjunction of such.
    if (types.Ret(at) != types.truth() || types.IsFunction(types.Arg(at)) || pool->kind(ca) != TermKind::kLambda) {
      return kNoTerm;
    }
  }
  VarId v = pool->FreshVar(types.IsFunction(at) ? "P" : "x");
  bool found = false;
  TermId body = Replace(*pool, ct, ca, pool->Var(v, at), &found);
  if (!found || body == kNoTerm) return kNoTerm;
  TermId f = pool->Lambda(v, at, body);
  if (pool->Canonical(pool->Apply(f, a)) != ct) return kNoTerm;
  return f;
}

}  // namespace gda::semantics
