// Reduction, normal forms and copying for TermPool. Kept apart from the storage
// code in term_pool.cc because these are the algorithms (beta, eta, canonical
// ordering) and the storage is the data structure.
#include <algorithm>

#include "agent/semantics/term_pool.h"

namespace gda::semantics {

TermId TermPool::Apply(TermId f, TermId a) {
  if (f == kNoTerm || a == kNoTerm) return kNoTerm;
  TypeId ft = type(f);
  if (!types().IsFunction(ft) || types().Arg(ft) != type(a)) return kNoTerm;
  uint64_t key = (static_cast<uint64_t>(static_cast<uint32_t>(f)) << 32) | static_cast<uint32_t>(a);
  auto it = apply_memo_.find(key);
  if (it != apply_memo_.end()) return it->second;
  TermId r = kNoTerm;
  switch (kind(f)) {
    case TermKind::kLambda:
      r = Substitute(body(f), binder(f), a);
      break;
    case TermKind::kConstant:
    case TermKind::kVariable:
      r = ApplyHead(f, {a});
      break;
    case TermKind::kApply: {
      std::vector<TermId> args;
      for (uint32_t k = 1; k < child_count(f); ++k) args.push_back(child(f, k));
      args.push_back(a);
      r = ApplyHead(child(f, 0), args);
      break;
    }
    case TermKind::kAnd: {
      // and(P, Q)(x) = and(P(x), Q(x)): conjunction of predicates is pointwise.
      std::vector<TermId> parts;
      for (uint32_t k = 0; k < child_count(f); ++k) parts.push_back(Apply(child(f, k), a));
      r = And(parts);
      break;
    }
  }
  apply_memo_.emplace(key, r);
  return r;
}

TermId TermPool::Substitute(TermId t, VarId x, TermId value) {
  if (t == kNoTerm || value == kNoTerm) return kNoTerm;
  if (!HasFree(t, x)) return t;
  switch (kind(t)) {
    case TermKind::kConstant:
      return t;
    case TermKind::kVariable:
      return value;  // HasFree(t, x) means t is x
    case TermKind::kLambda: {
      VarId w = binder(t);
      TypeId wt = binder_type(t);
      TermId b = body(t);
      if (HasFree(value, w)) {
        // The binder would capture a free variable of the value: rename it.
        VarId fresh = FreshVar(VarName(w));
        b = Substitute(b, w, Var(fresh, wt));
        w = fresh;
      }
      return Lambda(w, wt, Substitute(b, x, value));
    }
    case TermKind::kApply: {
      TermId head = child(t, 0);
      std::vector<TermId> args;
      for (uint32_t k = 1; k < child_count(t); ++k) {
        args.push_back(Substitute(child(t, k), x, value));
        if (args.back() == kNoTerm) return kNoTerm;
      }
      if (kind(head) == TermKind::kVariable && binder(head) == x) {
        TermId r = value;
        for (TermId a : args) r = Apply(r, a);
        return r;
      }
      return ApplyHead(head, args);
    }
    case TermKind::kAnd: {
      std::vector<TermId> parts;
      for (uint32_t k = 0; k < child_count(t); ++k) parts.push_back(Substitute(child(t, k), x, value));
      return And(parts);
    }
  }
  return kNoTerm;
}

VarId TermPool::CanonicalVar(size_t depth) {
  while (canonical_vars_.size() <= depth) {
    // '#' cannot appear in the notation, so canonical names never meet user names.
    canonical_vars_.push_back(InternVar("#" + std::to_string(canonical_vars_.size())));
  }
  return canonical_vars_[depth];
}

TermId TermPool::Canonical(TermId t) {
  if (t == kNoTerm) return kNoTerm;
  std::vector<std::pair<VarId, VarId>> env;
  return CanonicalAt(t, &env);
}

TermId TermPool::EtaExpand(TermId t, std::vector<std::pair<VarId, VarId>>* env) {
  TypeId ft = type(t);
  TypeId at = types().Arg(ft);
  VarId v = FreshVar("eta");
  TermId lam = Lambda(v, at, Apply(t, Var(v, at)));
  return CanonicalAt(lam, env);
}

// The form a base pool has memoized for t, read only: overlays on one base may
// canonicalise in parallel. A form the base built after this overlay was made
// is not taken: its ids would be this overlay's own.
const TermId* TermPool::BaseCanonical(TermId t) const {
  for (const TermPool* p = this; p->base_ != nullptr && t < p->base_size_; p = p->base_) {
    auto it = p->base_->canonical_memo_.find(t);
    if (it != p->base_->canonical_memo_.end()) return it->second < p->base_size_ ? &it->second : nullptr;
  }
  return nullptr;
}

TermId TermPool::CanonicalAt(TermId t, std::vector<std::pair<VarId, VarId>>* env) {
  if (t == kNoTerm) return kNoTerm;
  bool closed = IsClosed(t);
  if (closed) {
    auto it = canonical_memo_.find(t);
    if (it != canonical_memo_.end()) return it->second;
    if (const TermId* base = BaseCanonical(t)) return *base;
    if (!env->empty()) {
      // A closed term's canonical form does not depend on its context, so it
      // is computed from depth 0 and shared by every context.
      std::vector<std::pair<VarId, VarId>> fresh_env;
      return CanonicalAt(t, &fresh_env);
    }
  }
  TermId r = kNoTerm;
  const bool is_function = types().IsFunction(type(t));
  switch (kind(t)) {
    case TermKind::kConstant:
      r = is_function ? EtaExpand(t, env) : t;
      break;
    case TermKind::kVariable: {
      if (is_function) {
        r = EtaExpand(t, env);
        break;
      }
      r = t;
      for (auto it = env->rbegin(); it != env->rend(); ++it) {
        if (it->first == binder(t)) {
          r = Var(it->second, type(t));
          break;
        }
      }
      break;
    }
    case TermKind::kLambda: {
      VarId cv = CanonicalVar(env->size());
      env->emplace_back(binder(t), cv);
      TermId b = CanonicalAt(body(t), env);
      env->pop_back();
      r = Lambda(cv, binder_type(t), b);
      break;
    }
    case TermKind::kApply: {
      if (is_function) {
        r = EtaExpand(t, env);
        break;
      }
      TermId head = child(t, 0);
      if (kind(head) == TermKind::kVariable) {
        for (auto it = env->rbegin(); it != env->rend(); ++it) {
          if (it->first == binder(head)) {
            head = Var(it->second, type(head));
            break;
          }
        }
      }
      std::vector<TermId> args;
      for (uint32_t k = 1; k < child_count(t); ++k) args.push_back(CanonicalAt(child(t, k), env));
      if (kind(head) == TermKind::kConstant && ontology_->constant(node(head).sym).commutative &&
          args.size() == 2) {
        auto less = [this](TermId a, TermId b) {
          return node(a).hash != node(b).hash ? node(a).hash < node(b).hash : a < b;
        };
        if (less(args[1], args[0])) std::swap(args[0], args[1]);
      }
      r = ApplyHead(head, args);
      break;
    }
    case TermKind::kAnd: {
      if (is_function) {
        r = EtaExpand(t, env);
        break;
      }
      std::vector<TermId> parts;
      for (uint32_t k = 0; k < child_count(t); ++k) {
        TermId c = CanonicalAt(child(t, k), env);
        if (kind(c) == TermKind::kAnd) {
          for (uint32_t j = 0; j < child_count(c); ++j) parts.push_back(child(c, j));
        } else {
          parts.push_back(c);
        }
      }
      std::sort(parts.begin(), parts.end(), [this](TermId a, TermId b) {
        return node(a).hash != node(b).hash ? node(a).hash < node(b).hash : a < b;
      });
      parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
      r = parts.size() == 1 ? parts[0] : And(parts);
      break;
    }
  }
  if (closed) canonical_memo_.emplace(t, r);
  return r;
}

TermId TermPool::Prettify(TermId t) {
  std::vector<std::pair<VarId, VarId>> env;
  int entity_n = 0, pred_n = 0;
  return PrettifyAt(t, &env, &entity_n, &pred_n);
}

TermId TermPool::PrettifyAt(TermId t, std::vector<std::pair<VarId, VarId>>* env, int* entity_n, int* pred_n) {
  auto mapped = [env](VarId v) {
    for (auto it = env->rbegin(); it != env->rend(); ++it) {
      if (it->first == v) return it->second;
    }
    return v;
  };
  switch (kind(t)) {
    case TermKind::kConstant:
      return t;
    case TermKind::kVariable:
      return Var(mapped(binder(t)), type(t));
    case TermKind::kLambda: {
      static const char* kEntity[] = {"x", "y", "z", "w", "u", "v"};
      static const char* kPred[] = {"P", "Q", "R", "S", "T", "U"};
      bool pred = types().IsFunction(binder_type(t));
      std::string name;
      // Skip names that are constants or free in t, so the text reads back the same.
      do {
        int n = pred ? (*pred_n)++ : (*entity_n)++;
        name = pred ? kPred[n % 6] : kEntity[n % 6];
        if (n >= 6) name += std::to_string(n / 6);
      } while (ontology_->Find(name).has_value() || [&] {
        for (VarId fv : FreeVars(t)) {
          if (VarName(fv) == name) return true;
        }
        return false;
      }());
      VarId nv = InternVar(name);
      env->emplace_back(binder(t), nv);
      TermId b = PrettifyAt(body(t), env, entity_n, pred_n);
      env->pop_back();
      return Lambda(nv, binder_type(t), b);
    }
    case TermKind::kApply: {
      TermId head = child(t, 0);
      if (kind(head) == TermKind::kVariable) head = Var(mapped(binder(head)), type(head));
      std::vector<TermId> args;
      for (uint32_t k = 1; k < child_count(t); ++k) args.push_back(PrettifyAt(child(t, k), env, entity_n, pred_n));
      return ApplyHead(head, args);
    }
    case TermKind::kAnd: {
      std::vector<TermId> parts;
      for (uint32_t k = 0; k < child_count(t); ++k) parts.push_back(PrettifyAt(child(t, k), env, entity_n, pred_n));
      return And(parts);
    }
  }
  return kNoTerm;
}

}  // namespace gda::semantics
