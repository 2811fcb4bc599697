#include "agent/semantics/term_pool.h"

#include <algorithm>

namespace gda::semantics {

namespace {

uint64_t Mix(uint64_t h, uint64_t v) {
  // splitmix64 finaliser over the running hash; cheap and well distributed.
  uint64_t z = h ^ (v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2));
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

uint64_t NameHash(const std::string& s) {
  uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return h;
}

}  // namespace

TermPool::TermPool(Ontology* ontology) : ontology_(ontology) {}

TermPool::TermPool(const TermPool* base, size_t expected_terms)
    : ontology_(base->ontology_),
      base_(base),
      base_size_(static_cast<TermId>(base->size())),
      base_vars_(static_cast<VarId>(base->base_vars_ + base->var_names_.size())),
      fresh_counter_(base->fresh_counter_) {
  // A parse interns hundreds to thousands of terms: grow once, not by rehashes.
  if (expected_terms == 0) return;
  nodes_.reserve(expected_terms);
  kids_.reserve(2 * expected_terms);
  index_.reserve(expected_terms);
  apply_memo_.reserve(expected_terms);
  canonical_memo_.reserve(expected_terms / 2);
}

const TermNode& TermPool::node(TermId t) const {
  if (t < base_size_) return base_->node(t);
  return nodes_[t - base_size_];
}

TermId TermPool::child(TermId t, uint32_t k) const {
  if (t < base_size_) return base_->child(t, k);
  return kids_[nodes_[t - base_size_].first + k];
}

const uint32_t* TermPool::FreeVarData(TermId t) const {
  if (t < base_size_) return base_->FreeVarData(t);
  return fvs_.data() + nodes_[t - base_size_].fv_first;
}

bool TermPool::HasFree(TermId t, VarId v) const {
  const TermNode& n = node(t);
  if (n.fv_count == 0) return false;
  const uint32_t* fv = FreeVarData(t);
  return std::binary_search(fv, fv + n.fv_count, static_cast<uint32_t>(v));
}

std::vector<VarId> TermPool::FreeVars(TermId t) const {
  const TermNode& n = node(t);
  const uint32_t* fv = FreeVarData(t);
  return std::vector<VarId>(fv, fv + n.fv_count);
}

VarId TermPool::InternVar(std::string_view name) {
  std::string key(name);
  for (const TermPool* p = this; p != nullptr; p = p->base_) {
    auto it = p->var_index_.find(key);
    if (it != p->var_index_.end()) return it->second;
  }
  VarId id = base_vars_ + static_cast<VarId>(var_names_.size());
  var_names_.push_back(key);
  var_hashes_.push_back(NameHash(key));
  var_index_.emplace(key, id);
  return id;
}

VarId TermPool::FreshVar(std::string_view hint) {
  VarId id = base_vars_ + static_cast<VarId>(var_names_.size());
  var_names_.push_back(std::string(hint) + "_" + std::to_string(++fresh_counter_));
  var_hashes_.push_back(NameHash(var_names_.back()));
  return id;
}

uint64_t TermPool::VarHash(VarId v) const {
  if (v < base_vars_) return base_->VarHash(v);
  return var_hashes_[v - base_vars_];
}

const std::string& TermPool::VarName(VarId v) const {
  if (v < base_vars_) return base_->VarName(v);
  return var_names_[v - base_vars_];
}

bool TermPool::SameNode(TermId id, TermKind kind, TypeId type, int32_t sym, TypeId aux, const TermId* kids,
                        uint32_t n) const {
  const TermNode& x = node(id);
  if (x.kind != kind || x.type != type || x.sym != sym || x.aux != aux || x.count != n) return false;
  for (uint32_t k = 0; k < n; ++k) {
    if (child(id, k) != kids[k]) return false;
  }
  return true;
}

TermId TermPool::FindLocal(uint64_t hash, TermKind kind, TypeId type, int32_t sym, TypeId aux,
                           const TermId* kids, uint32_t n) const {
  auto it = index_.find(hash);
  if (it == index_.end()) return kNoTerm;
  for (TermId id = it->second; id != kNoTerm; id = node(id).next) {
    if (SameNode(id, kind, type, sym, aux, kids, n)) return id;
  }
  return kNoTerm;
}

TermId TermPool::Intern(TermKind kind, TypeId type, int32_t sym, TypeId aux, const TermId* kids, uint32_t n) {
  uint64_t h = Mix(static_cast<uint64_t>(kind) + 1, static_cast<uint64_t>(type));
  bool named = kind == TermKind::kVariable || kind == TermKind::kLambda;
  h = Mix(h, named ? VarHash(sym) : static_cast<uint64_t>(static_cast<uint32_t>(sym)));
  h = Mix(h, static_cast<uint64_t>(static_cast<uint32_t>(aux)));
  for (uint32_t k = 0; k < n; ++k) h = Mix(h, node(kids[k]).hash);
  for (const TermPool* p = this; p != nullptr; p = p->base_) {
    TermId found = p->FindLocal(h, kind, type, sym, aux, kids, n);
    if (found != kNoTerm) return found;
  }
  TermNode x;
  x.kind = kind;
  x.type = type;
  x.sym = sym;
  x.aux = aux;
  x.first = static_cast<uint32_t>(kids_.size());
  x.count = n;
  x.hash = h;
  kids_.insert(kids_.end(), kids, kids + n);
  // Free variables: a variable is its own; a lambda removes its binder;
  // applications and conjunctions take the union of their children's.
  std::vector<uint32_t>& fv = fv_scratch_;  // reused: no allocation per term
  fv.clear();
  if (kind == TermKind::kVariable) {
    fv.push_back(static_cast<uint32_t>(sym));
  } else {
    for (uint32_t k = 0; k < n; ++k) {
      const TermNode& c = node(kids[k]);
      const uint32_t* d = FreeVarData(kids[k]);
      fv.insert(fv.end(), d, d + c.fv_count);
    }
    std::sort(fv.begin(), fv.end());
    fv.erase(std::unique(fv.begin(), fv.end()), fv.end());
    if (kind == TermKind::kLambda) {
      auto it = std::lower_bound(fv.begin(), fv.end(), static_cast<uint32_t>(sym));
      if (it != fv.end() && *it == static_cast<uint32_t>(sym)) fv.erase(it);
    }
  }
  x.fv_first = static_cast<uint32_t>(fvs_.size());
  x.fv_count = static_cast<uint32_t>(fv.size());
  fvs_.insert(fvs_.end(), fv.begin(), fv.end());
  TermId id = base_size_ + static_cast<TermId>(nodes_.size());
  auto it = index_.find(h);
  if (it != index_.end()) {
    x.next = it->second;
    it->second = id;
  } else {
    index_.emplace(h, id);
  }
  nodes_.push_back(x);
  return id;
}

TermId TermPool::Const(ConstId c) {
  if (c < 0 || static_cast<size_t>(c) >= ontology_->size()) return kNoTerm;
  return Intern(TermKind::kConstant, ontology_->constant(c).type, c, kNoType, nullptr, 0);
}

TermId TermPool::Var(VarId v, TypeId type) {
  if (type == kNoType) return kNoTerm;
  return Intern(TermKind::kVariable, type, v, kNoType, nullptr, 0);
}

TermId TermPool::Lambda(VarId v, TypeId var_type, TermId body) {
  if (body == kNoTerm || var_type == kNoType) return kNoTerm;
  TypeId t = types().Function(var_type, type(body));
  return Intern(TermKind::kLambda, t, v, var_type, &body, 1);
}

TermId TermPool::ApplyHead(TermId head, const std::vector<TermId>& args) {
  if (head == kNoTerm || args.empty()) return kNoTerm;
  TermKind hk = kind(head);
  if (hk != TermKind::kConstant && hk != TermKind::kVariable) return kNoTerm;
  TypeId t = type(head);
  std::vector<TermId> kids;
  kids.reserve(args.size() + 1);
  kids.push_back(head);
  for (TermId a : args) {
    if (a == kNoTerm || !types().IsFunction(t) || types().Arg(t) != type(a)) return kNoTerm;
    t = types().Ret(t);
    kids.push_back(a);
  }
  return Intern(TermKind::kApply, t, -1, kNoType, kids.data(), static_cast<uint32_t>(kids.size()));
}

TermId TermPool::And(const std::vector<TermId>& conjuncts) {
  if (conjuncts.size() < 2) return kNoTerm;
  TypeId t = kNoType;
  for (TermId c : conjuncts) {
    if (c == kNoTerm) return kNoTerm;
    if (t == kNoType) t = type(c);
    if (type(c) != t) return kNoTerm;
  }
  if (!types().EndsInTruth(t)) return kNoTerm;
  return Intern(TermKind::kAnd, t, -1, kNoType, conjuncts.data(), static_cast<uint32_t>(conjuncts.size()));
}

void TermPool::CollectConstants(TermId t, std::vector<ConstId>* out) const {
  const TermNode& n = node(t);
  if (n.kind == TermKind::kConstant) {
    if (std::find(out->begin(), out->end(), n.sym) == out->end()) out->push_back(n.sym);
    return;
  }
  for (uint32_t k = 0; k < n.count; ++k) CollectConstants(child(t, k), out);
}

int TermPool::TreeSize(TermId t) const {
  int s = 1;
  for (uint32_t k = 0; k < node(t).count; ++k) s += TreeSize(child(t, k));
  return s;
}

size_t TermPool::LocalBytes() const {
  size_t bytes = sizeof(*this) + nodes_.capacity() * sizeof(TermNode) + kids_.capacity() * sizeof(TermId) +
                 fvs_.capacity() * sizeof(uint32_t) + var_hashes_.capacity() * sizeof(uint64_t);
  // A hash map entry: the pair, a node pointer and a bucket.
  bytes += (index_.size() + apply_memo_.size() + canonical_memo_.size()) * 32;
  for (const std::string& v : var_names_) bytes += sizeof(std::string) + v.capacity() + 48;
  return bytes;
}

TermId TermPool::Import(const TermPool& from, TermId t) {
  std::unordered_map<TermId, TermId> memo;
  return ImportAt(from, t, &memo);
}

TermId TermPool::ImportAt(const TermPool& from, TermId t, std::unordered_map<TermId, TermId>* memo) {
  auto it = memo->find(t);
  if (it != memo->end()) return it->second;
  const TermNode& n = from.node(t);
  TermId r = kNoTerm;
  switch (n.kind) {
    case TermKind::kConstant: {
      if (&from.ontology() == ontology_) {  // one ontology (a parse's pool into a cache's): the same ids
        r = Const(n.sym);
        break;
      }
      auto c = ontology_->Find(from.ontology().constant(n.sym).name);
      r = c ? Const(*c) : kNoTerm;
      break;
    }
    case TermKind::kVariable:
      r = Var(InternVar(from.VarName(n.sym)), n.type);
      break;
    case TermKind::kLambda:
      r = Lambda(InternVar(from.VarName(n.sym)), n.aux, ImportAt(from, from.child(t, 0), memo));
      break;
    case TermKind::kApply:
    case TermKind::kAnd: {
      std::vector<TermId> kids;
      for (uint32_t k = 0; k < n.count; ++k) kids.push_back(ImportAt(from, from.child(t, k), memo));
      if (n.kind == TermKind::kAnd) {
        r = And(kids);
      } else {
        TermId head = kids[0];
        kids.erase(kids.begin());
        r = ApplyHead(head, kids);
      }
      break;
    }
  }
  memo->emplace(t, r);
  return r;
}

}  // namespace gda::semantics
