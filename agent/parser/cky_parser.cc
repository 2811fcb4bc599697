#include "agent/parser/cky_parser.h"

#include <algorithm>
#include <chrono>
#include <unordered_map>

#include "agent/parser/similarity_index.h"
#include "agent/parser/tokenizer.h"

namespace gda::parser {

using semantics::ConstId;
using semantics::TermId;
using semantics::TermKind;
using semantics::TermPool;
using semantics::kNoTerm;

namespace {

// True when a and b are one insertion, deletion, substitution or swap of
// neighbours apart.
bool OneEditApart(const std::string& a, const std::string& b) {
  if (a == b) return false;
  const std::string& s = a.size() <= b.size() ? a : b;  // shorter
  const std::string& l = a.size() <= b.size() ? b : a;
  if (l.size() - s.size() > 1) return false;
  size_t i = 0;
  while (i < s.size() && s[i] == l[i]) ++i;
  if (s.size() == l.size()) {
    if (s.compare(i + 1, std::string::npos, l, i + 1, std::string::npos) == 0) return true;  // substitution
    return i + 1 < s.size() && s[i] == l[i + 1] && s[i + 1] == l[i] &&
           s.compare(i + 2, std::string::npos, l, i + 2, std::string::npos) == 0;  // swap
  }
  return s.compare(i, std::string::npos, l, i + 1, std::string::npos) == 0;  // one letter more in l
}

// The singular stems a plural token may have: "cans" can, "boxes" box, "berries" berry.
std::vector<std::string> SingularStems(const std::string& t) {
  std::vector<std::string> stems;
  if (t.size() < 4 || t.back() != 's' || t[t.size() - 2] == 's') return stems;
  stems.push_back(t.substr(0, t.size() - 1));
  if (t.size() > 4 && t.compare(t.size() - 2, 2, "es") == 0) stems.push_back(t.substr(0, t.size() - 2));
  if (t.size() > 4 && t.compare(t.size() - 3, 3, "ies") == 0) stems.push_back(t.substr(0, t.size() - 3) + "y");
  return stems;
}

bool HasDigit(const std::string& s) {
  return std::any_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// Fills one ParseResult's chart. Lives for one parse.
class ChartBuilder {
 public:
  ChartBuilder(Lexicon* lex, const Weights& w, const SimilarityIndex* sim, const ParseOptions& opt,
               ParseResult* out, Chart* chart, TermPool* pool)
      : lex_(lex), cats_(lex->categories()), w_(w), sim_(sim), opt_(opt), chart_(*chart),
        pool_(*pool), tokens_(out->tokens()), n_(static_cast<int>(tokens_.size())) {
    start_ = std::chrono::steady_clock::now();
    n_cat_ = cats_.Atomic("N");
    np_cat_ = cats_.Atomic("NP");
    compose_var_ = pool_.InternVar("c");
  }

  bool truncated() const { return exhausted_; }
  int64_t work() const { return work_; }

  void Build() {
    chart_.Reset(n_);
    leaves_.assign(static_cast<size_t>(n_) * (n_ + 1), {});
    for (int i = 0; i < n_; ++i) AddLeaves(i);
    // What skipping each token costs: the same for every span that skips it.
    skip_score_.assign(n_, 0.0);
    for (int i = 0; i < n_; ++i) {
      feats_.clear();
      SkipFeatures(tokens_[i], lex_->HasWord(tokens_[i]), &feats_);
      skip_score_[i] = w_.Dot(feats_);
    }
    std::vector<ChartItem> cands;
    for (int len = 1; len <= n_; ++len) {
      for (int b = 0; b + len <= n_; ++b) {
        int e = b + len;
        cands = leaves_[Index(b, e)];
        if (len >= 2) {
          if (!exhausted_) {
            for (int m = b + 1; m < e && !exhausted_; ++m) Combine(b, m, e, &cands);
          }
          SkipExtend(b + 1, e, b, Rule::kSkipLeft, b, &cands);
          SkipExtend(b, e - 1, b, Rule::kSkipRight, e - 1, &cands);
        }
        TypeRaise(&cands);
        Prune(&cands);
        chart_.Commit(b, e, cands);
      }
    }
  }

 private:
  size_t Index(int b, int e) const { return static_cast<size_t>(b) * (n_ + 1) + e; }

  bool Allowed(TermId canonical) {
    if (opt_.allowed_constants == nullptr) return true;
    auto it = allowed_memo_.find(canonical);
    if (it != allowed_memo_.end()) return it->second;
    bool ok = AllowedAt(canonical);
    allowed_memo_.emplace(canonical, ok);
    return ok;
  }
  bool AllowedAt(TermId t) {
    if (pool_.kind(t) == TermKind::kConstant) {
      return std::binary_search(opt_.allowed_constants->begin(), opt_.allowed_constants->end(),
                                pool_.node(t).sym);
    }
    for (uint32_t k = 0; k < pool_.child_count(t); ++k) {
      if (!AllowedAt(pool_.child(t, k))) return false;
    }
    return true;
  }

  // The canonical form of an entry: the lexicon's own (index >= 0) was computed
  // when it was added; extra and synthesized entries' are computed here.
  TermId EntryCanonical(const LexicalEntry& entry, int32_t index) {
    return index >= 0 ? entry.canonical : pool_.Canonical(entry.term);
  }

  void AddLeaf(int b, int e, const LexicalEntry& entry, int32_t index, Rule rule, float similarity, int rivals = 0) {
    TermId canonical = EntryCanonical(entry, index);
    if (canonical == kNoTerm || !Allowed(canonical)) return;
    ChartItem it;
    it.category = entry.category;
    it.term = entry.term;
    it.canonical = canonical;
    it.entry = index;
    it.entry_key = entry.key;
    it.similarity = similarity;
    it.rivals = static_cast<int16_t>(rivals);
    it.begin = static_cast<int16_t>(b);
    it.end = static_cast<int16_t>(e);
    it.rule = rule;
    feats_.clear();
    LeafFeatures(rule, entry.key, tokens_[b], similarity, rivals, &feats_);
    it.score = w_.Dot(feats_);
    leaves_[Index(b, e)].push_back(it);
  }

  bool Matches(const LexicalEntry& e, int b) const {
    if (b + static_cast<int>(e.tokens.size()) > n_) return false;
    for (size_t k = 0; k < e.tokens.size(); ++k) {
      if (e.tokens[k] != tokens_[b + k]) return false;
    }
    return true;
  }

  void AddLeaves(int i) {
    const std::string& tok = tokens_[i];
    bool known = false;
    if (const std::vector<size_t>* ids = lex_->EntriesStartingWith(tok)) {
      for (size_t id : *ids) {
        const LexicalEntry& e = lex_->entry(id);
        if (!Matches(e, i)) continue;
        known |= e.tokens.size() == 1;
        AddLeaf(i, i + static_cast<int>(e.tokens.size()), e, static_cast<int32_t>(id), Rule::kLexical, 1.0f);
      }
    }
    if (opt_.extra_entries != nullptr) {
      for (size_t k = 0; k < opt_.extra_entries->size(); ++k) {
        const LexicalEntry& e = (*opt_.extra_entries)[k];
        if (!Matches(e, i)) continue;
        known |= e.tokens.size() == 1;
        AddLeaf(i, i + static_cast<int>(e.tokens.size()), e, -2 - static_cast<int32_t>(k), Rule::kLexical, 1.0f);
      }
    }
    // Room numbers and object ids name ontology entities directly.
    if (HasDigit(tok)) {
      if (auto c = lex_->ontology().Find(tok); c && !pool_.types().IsFunction(lex_->ontology().constant(*c).type)) {
        LexicalEntry e;
        e.tokens = {tok};
        e.category = np_cat_;
        e.term = pool_.Const(*c);
        AddLeaf(i, i + 1, e, -1, Rule::kConstantName, 1.0f);
        known = true;
      }
    }
    if (known || sim_ == nullptr || opt_.max_neighbours <= 0) return;
    // Each close neighbour lends its one-word entries. Neighbours that give
    // the same category different meanings ("side" is as near "top" as
    // "center") make every such borrowing a guess, which costs more.
    struct Lent {
      size_t id;
      size_t neighbour;
      float similarity;
    };
    std::vector<Lent> lent;
    size_t n = 0;
    std::vector<Neighbour> lenders = opt_.spelling ? SpellingLenders(tok) : std::vector<Neighbour>{};
    if (lenders.empty()) lenders = sim_->NearestPerSense(tok, opt_.max_neighbours);
    for (const Neighbour& nb : lenders) {
      if (nb.similarity < opt_.min_similarity) continue;
      const std::vector<size_t>* ids = lex_->EntriesStartingWith(nb.word);
      if (ids == nullptr) continue;
      for (size_t id : *ids) {
        const LexicalEntry& e = lex_->entry(id);
        if (e.tokens.size() == 1 && e.source != EntrySource::kNotLent && !SaysNothing(e))
          lent.push_back(Lent{id, n, nb.similarity});
      }
      ++n;
    }
    // One leaf per category and meaning (go, move and walk all lend
    // "M/PP : walk(x)"): the nearest lender's, which scores best.
    std::vector<std::pair<CategoryId, TermId>> added;
    for (const Lent& a : lent) {
      const LexicalEntry& e = lex_->entry(a.id);
      const TermId meaning = e.canonical;
      if (std::find(added.begin(), added.end(), std::make_pair(e.category, meaning)) != added.end()) continue;
      added.emplace_back(e.category, meaning);
      std::vector<size_t> rivals;
      for (const Lent& b : lent) {
        const LexicalEntry& o = lex_->entry(b.id);
        if (b.neighbour == a.neighbour || o.category != e.category) continue;
        if (o.canonical == meaning) continue;
        if (std::find(rivals.begin(), rivals.end(), b.neighbour) == rivals.end()) rivals.push_back(b.neighbour);
      }
      AddLeaf(i, i + 1, e, static_cast<int32_t>(a.id), Rule::kBorrowed, a.similarity, static_cast<int>(rivals.size()));
    }
  }

  // An entry that means only "some location" ("room", the map's "x") is not
  // lent: an unknown word borrowing it reads as somewhere unsaid and outscores
  // every reading of its own ("the can on the table" went to a room).
  bool SaysNothing(const LexicalEntry& e) const {
    const semantics::TermPool& pool = lex_->pool();
    return pool.kind(e.term) == semantics::TermKind::kConstant &&
           lex_->ontology().constant(pool.node(e.term).sym).name == "location";
  }

  // Seed words `tok` is a plural of (similarity 0.95) or, when no vector knows
  // `tok`, one edit away from (0.9). See ParseOptions::spelling.
  std::vector<Neighbour> SpellingLenders(const std::string& tok) const {
    std::vector<Neighbour> out;
    auto seed_word = [&](const std::string& w) {
      const std::vector<size_t>* ids = lex_->EntriesStartingWith(w);
      if (ids == nullptr) return false;
      for (size_t id : *ids)
        if (lex_->entry(id).tokens.size() == 1 && lex_->entry(id).source == EntrySource::kSeed) return true;
      return false;
    };
    for (const std::string& stem : SingularStems(tok))
      if (seed_word(stem)) out.push_back(Neighbour{stem, 0.95f, "n"});
    if (!out.empty() || tok.size() < 4 || sim_->HasVector(tok)) return out;
    // In lexicon order (Words()'s), without copying the lexicon's words per token.
    std::vector<std::pair<size_t, std::string>> near;  // first one-word entry, word
    lex_->ForEachFirstWord([&](const std::string& w, const std::vector<size_t>& ids) {
      if (w.size() < 4 || HasDigit(w) || !OneEditApart(tok, w)) return;
      for (size_t id : ids)
        if (lex_->entry(id).tokens.size() == 1) return near.push_back({id, w});
    });
    std::sort(near.begin(), near.end());
    for (const auto& [id, w] : near)
      if (seed_word(w)) out.push_back(Neighbour{w, 0.9f, ""});
    return out;
  }

  bool Spend() {
    ++work_;
    if ((work_ & 255) == 0) {
      double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
      if (ms > opt_.max_millis) exhausted_ = true;
    }
    if (work_ > opt_.max_work) exhausted_ = true;
    return !exhausted_;
  }

  // Memoized per parse: every pair of groups asks again.
  double RuleScore(Rule r, CategoryId l, CategoryId rc) {
    const uint64_t key = (static_cast<uint64_t>(r) << 56) | (static_cast<uint64_t>(static_cast<uint32_t>(l) & 0xfffffff) << 28) |
                         (static_cast<uint32_t>(rc) & 0xfffffff);
    auto [it, added] = rule_scores_.try_emplace(key, 0.0);
    if (added) {
      feats_.clear();
      RuleFeatures(cats_, r, l, rc, &feats_);
      it->second = w_.Dot(feats_);
    }
    return it->second;
  }

  bool IsEntityPredicate(semantics::TypeId t) const {
    const semantics::TypeTable& types = pool_.types();
    if (t == types.truth()) return true;
    return types.IsFunction(t) && !types.IsFunction(types.Arg(t)) && types.Ret(t) == types.truth();
  }

  TermId Compose(TermId f, TermId g) {
    // lambda c. f(g(c)); chart terms are closed, so one variable serves all.
    semantics::TypeId gt = pool_.type(g);
    if (!pool_.types().IsFunction(gt)) return kNoTerm;
    semantics::TypeId zt = pool_.types().Arg(gt);
    TermId inner = pool_.Apply(g, pool_.Var(compose_var_, zt));
    if (inner == kNoTerm) return kNoTerm;
    TermId outer = pool_.Apply(f, inner);
    if (outer == kNoTerm) return kNoTerm;
    return pool_.Lambda(compose_var_, zt, outer);
  }

  // Candidates are made without their meaning: a cell keeps cell_beam of
  // them, so meanings are built best first in Prune (Meaning) and never for
  // the many that fall below the beam.
  void Pairs(const Chart::Group& gl, const Chart::Group& gr, Rule rule, CategoryId result,
             std::vector<ChartItem>* cands) {
    double rule_score = RuleScore(rule, gl.category, gr.category);
    for (int32_t a = gl.first; a < gl.first + gl.count; ++a) {
      const ChartItem& l = chart_.item(chart_.item_at(a));
      for (int32_t b = gr.first; b < gr.first + gr.count; ++b) {
        if (!Spend()) return;
        const ChartItem& r = chart_.item(chart_.item_at(b));
        if (!TypesFit(rule, l.term, r.term)) continue;
        if (rule == Rule::kMerge && l.canonical == r.canonical) continue;  // "the red red can"
        ChartItem it;
        it.category = result;
        it.term = kNoTerm;       // built in Prune, only for items that may be kept
        it.canonical = kNoTerm;
        it.score = l.score + r.score + rule_score;
        it.left = chart_.item_at(a);
        it.right = chart_.item_at(b);
        it.begin = l.begin;
        it.end = r.end;
        it.rule = rule;
        cands->push_back(it);
      }
    }
  }

  // Whether the rule's meaning can be built from these children: the type
  // checks Apply and Compose would make, before a candidate is made for it.
  bool TypesFit(Rule rule, TermId l, TermId r) const {
    const semantics::TypeTable& types = pool_.types();
    auto applies = [&](TermId f, TermId x) { return types.IsFunction(pool_.type(f)) && types.Arg(pool_.type(f)) == pool_.type(x); };
    auto composes = [&](TermId f, TermId g) {
      const semantics::TypeId ft = pool_.type(f), gt = pool_.type(g);
      return types.IsFunction(ft) && types.IsFunction(gt) && types.Arg(ft) == types.Ret(gt);
    };
    switch (rule) {
      case Rule::kForwardApply: return applies(l, r);
      case Rule::kBackwardApply: return applies(r, l);
      case Rule::kForwardCompose: return composes(l, r);
      case Rule::kBackwardCompose: return composes(r, l);
      // Only truth values and predicates over entities conjoin.
      case Rule::kMerge: return pool_.type(l) == pool_.type(r) && IsEntityPredicate(pool_.type(l));
      default: return true;
    }
  }

  // The meaning of a combined candidate from its children's (kNoTerm when
  // they do not combine), memoized per rule and pair of child meanings:
  // skipping copies items into wider spans, so the same two meet again and again.
  TermId Combined(const ChartItem& it) {
    const TermId l = chart_.item(it.left).term, r = chart_.item(it.right).term;
    const uint64_t key = (static_cast<uint64_t>(static_cast<uint32_t>(l)) << 32) | static_cast<uint32_t>(r);
    auto [memo, added] = combined_[static_cast<int>(it.rule)].try_emplace(key, kNoTerm);
    if (!added) return memo->second;
    switch (it.rule) {
      case Rule::kForwardApply: memo->second = pool_.Apply(l, r); break;
      case Rule::kBackwardApply: memo->second = pool_.Apply(r, l); break;
      case Rule::kForwardCompose: memo->second = Compose(l, r); break;
      case Rule::kBackwardCompose: memo->second = Compose(r, l); break;
      case Rule::kMerge: memo->second = pool_.And({l, r}); break;
      default: break;
    }
    return memo->second;
  }

  // Builds candidate k's meaning (and a raised one's canonical form and kept
  // child) if it has none yet; false when it has none to build.
  bool Meaning(std::vector<ChartItem>& c, size_t k) {
    if (c[k].term != kNoTerm) return true;
    if (c[k].rule != Rule::kTypeRaise) {
      c[k].term = Combined(c[k]);
      return c[k].term != kNoTerm;
    }
    const size_t base = raised_from_[k - raised_first_];
    if (!Meaning(c, base)) return false;
    const auto [raised, canonical] = Raise(c[base].term);
    if (raised == kNoTerm || !Allowed(canonical)) return false;
    c[k].term = raised;
    c[k].canonical = canonical;
    // The N item may be pruned from its cell, so the raised item keeps its
    // own copy of it outside any cell.
    c[k].left = chart_.AddHidden(c[base]);
    return true;
  }

  void Combine(int b, int m, int e, std::vector<ChartItem>* cands) {
    const Chart::Cell& lc = chart_.cell(b, m);
    const Chart::Cell& rc = chart_.cell(m, e);
    for (int32_t gi = lc.group_first; gi < lc.group_first + lc.group_count; ++gi) {
      const Chart::Group gl = chart_.group(gi);
      CategoryId cl = gl.category;
      for (int32_t gj = rc.group_first; gj < rc.group_first + rc.group_count; ++gj) {
        const Chart::Group gr = chart_.group(gj);
        CategoryId cr = gr.category;
        if (cats_.slash(cl) == Slash::kForward) {
          if (cats_.arg(cl) == cr) Pairs(gl, gr, Rule::kForwardApply, cats_.result(cl), cands);
          if (cats_.slash(cr) == Slash::kForward && cats_.result(cr) == cats_.arg(cl)) {
            Pairs(gl, gr, Rule::kForwardCompose, cats_.Complex(cats_.result(cl), Slash::kForward, cats_.arg(cr)),
                  cands);
          }
        }
        if (cats_.slash(cr) == Slash::kBackward) {
          if (cats_.arg(cr) == cl) Pairs(gl, gr, Rule::kBackwardApply, cats_.result(cr), cands);
          if (cats_.slash(cl) == Slash::kBackward && cats_.arg(cr) == cats_.result(cl)) {
            Pairs(gl, gr, Rule::kBackwardCompose,
                  cats_.Complex(cats_.result(cr), Slash::kBackward, cats_.arg(cl)), cands);
          }
        }
        if (cl == cr) Pairs(gl, gr, Rule::kMerge, cl, cands);
        if (exhausted_) return;
      }
    }
  }

  void SkipExtend(int from_b, int from_e, int b, Rule rule, int skipped, std::vector<ChartItem>* cands) {
    const double skip_score = skip_score_[skipped];
    chart_.ForEachItem(from_b, from_e, [&](int32_t id) {
      ChartItem it = chart_.item(id);
      it.score += skip_score;
      it.left = id;
      it.right = -1;
      it.entry = -1;
      it.begin = static_cast<int16_t>(b);
      it.end = static_cast<int16_t>(b + (from_e - from_b) + 1);
      it.rule = rule;
      cands->push_back(it);
    });
  }

  // N : P  =>  NP : a_X(lambda x.P(x)), the bare noun as a definite description;
  // {kNoTerm, kNoTerm} when P is not a predicate over entities with a choice
  // constant. Memoized per P: skipping copies each N item into the wider spans.
  std::pair<TermId, TermId> Raise(TermId p) {
    auto memo = raised_.find(p);
    if (memo != raised_.end()) return memo->second;
    std::pair<TermId, TermId> r{kNoTerm, kNoTerm};
    semantics::TypeId t = pool_.type(p);
    semantics::TypeTable& types = pool_.types();
    if (types.IsFunction(t) && types.Ret(t) == types.truth() && !types.IsFunction(types.Arg(t))) {
      semantics::TypeId entity = types.Arg(t);
      auto cached = choice_.find(entity);
      if (cached == choice_.end()) {
        auto c_id = lex_->ontology().ChoiceFor(entity);
        cached = choice_.emplace(entity, c_id ? pool_.Const(*c_id) : kNoTerm).first;
      }
      if (cached->second != kNoTerm) {
        semantics::VarId x = pool_.InternVar("x");
        TermId lam = pool_.Lambda(x, entity, pool_.Apply(p, pool_.Var(x, entity)));
        r.first = pool_.Apply(cached->second, lam);
        if (r.first != kNoTerm) r.second = pool_.Canonical(r.first);
      }
    }
    raised_.emplace(p, r);
    return r;
  }

  // Every N candidate may also be an NP (Raise); the raised candidates are
  // made here without their meaning, which Meaning builds from the N's.
  void TypeRaise(std::vector<ChartItem>* cands) {
    const size_t n = cands->size();
    raised_first_ = n;
    raised_from_.clear();
    const double rule_score = RuleScore(Rule::kTypeRaise, n_cat_, kNoCategory);
    for (size_t k = 0; k < n; ++k) {
      const ChartItem& c = (*cands)[k];
      if (c.category != n_cat_) continue;
      ChartItem it = c;
      it.category = np_cat_;
      it.term = kNoTerm;
      it.canonical = kNoTerm;
      it.score = c.score + rule_score;
      it.left = -1;  // the kept copy of the N item, made in Meaning
      it.right = -1;
      it.entry = -1;
      it.rule = Rule::kTypeRaise;
      raised_from_.push_back(k);
      cands->push_back(it);
    }
  }

  void Prune(std::vector<ChartItem>* cands) {
    std::vector<ChartItem>& c = *cands;
    auto by_score = [&](size_t a, size_t b) { return c[a].score != c[b].score ? c[a].score > c[b].score : a < b; };
    // Sorted as (score, index) pairs side by side: the comparisons then read
    // no candidate (by_score's order, ties by index).
    std::vector<std::pair<double, uint32_t>>& order = order_;
    order.resize(c.size());
    for (size_t k = 0; k < c.size(); ++k) order[k] = {c[k].score, static_cast<uint32_t>(k)};
    std::sort(order.begin(), order.end(), [](const std::pair<double, uint32_t>& a, const std::pair<double, uint32_t>& b) {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    // Best first, the best derivation per (category, meaning), so spurious
    // ambiguity collapses. Meanings and their canonical forms cost most of a
    // parse: they are built here, best first, and not at all below the beam.
    std::vector<uint64_t> seen;  // (category, meaning) of the kept: a few, so a scan
    std::vector<size_t> keep;
    for (const auto& [score, index] : order) {
      if (keep.size() >= static_cast<size_t>(opt_.cell_beam)) break;
      const size_t k = index;
      if (!Meaning(c, k)) continue;
      if (c[k].canonical == kNoTerm) {
        c[k].canonical = pool_.Canonical(c[k].term);
        if (c[k].canonical == kNoTerm || !Allowed(c[k].canonical)) continue;
      }
      uint64_t key = (static_cast<uint64_t>(static_cast<uint32_t>(c[k].category)) << 32) |
                     static_cast<uint32_t>(c[k].canonical);
      if (std::find(seen.begin(), seen.end(), key) != seen.end()) continue;
      seen.push_back(key);
      keep.push_back(k);
    }
    // Commit groups by category; within a group, best first.
    std::sort(keep.begin(), keep.end(), [&](size_t a, size_t b) {
      return c[a].category != c[b].category ? c[a].category < c[b].category : by_score(a, b);
    });
    std::vector<ChartItem> kept;
    kept.reserve(keep.size());
    for (size_t k : keep) kept.push_back(c[k]);
    cands->swap(kept);
  }

  Lexicon* lex_;
  CategoryTable& cats_;
  const Weights& w_;
  const SimilarityIndex* sim_;
  const ParseOptions& opt_;
  Chart& chart_;
  TermPool& pool_;
  const std::vector<std::string>& tokens_;
  int n_;
  CategoryId n_cat_, np_cat_;
  semantics::VarId compose_var_;
  std::vector<std::vector<ChartItem>> leaves_;
  std::unordered_map<semantics::TypeId, TermId> choice_;
  std::unordered_map<TermId, std::pair<TermId, TermId>> raised_;  // see Raise
  std::unordered_map<TermId, bool> allowed_memo_;
  std::unordered_map<uint64_t, double> rule_scores_;  // see RuleScore
  static constexpr int kRules = static_cast<int>(Rule::kSkipRight) + 1;  // Rule's last value
  std::unordered_map<uint64_t, TermId> combined_[kRules];               // by rule: see Combined
  std::vector<std::pair<double, uint32_t>> order_;     // Prune's, reused cell after cell
  size_t raised_first_ = 0;          // the cell's first raised candidate (TypeRaise)
  std::vector<size_t> raised_from_;  // per raised candidate, its N candidate
  FeatureVector feats_;
  std::vector<double> skip_score_;  // per token, set in Build()
  std::chrono::steady_clock::time_point start_;
  int64_t work_ = 0;
  bool exhausted_ = false;
};

}  // namespace

CkyParser::CkyParser(Lexicon* lexicon, const Weights* weights, const SimilarityIndex* similarity)
    : lexicon_(lexicon), weights_(weights), similarity_(similarity) {}

Result<std::unique_ptr<ParseResult>> CkyParser::Parse(std::string_view utterance, const ParseOptions& options) const {
  return ParseTokens(Tokenize(utterance), options);
}

Result<std::unique_ptr<ParseResult>> CkyParser::ParseTokens(std::vector<std::string> tokens,
                                                            const ParseOptions& options) const {
  if (static_cast<int>(tokens.size()) > options.max_tokens) {
    return Status::InvalidArgument("utterance has " + std::to_string(tokens.size()) + " tokens; at most " +
                                   std::to_string(options.max_tokens) + " are parsed");
  }
  auto result = std::make_unique<ParseResult>(lexicon_, std::move(tokens));
  if (options.extra_entries != nullptr) {
    for (const LexicalEntry& e : *options.extra_entries) result->extra_lines_.push_back(lexicon_->EntryLine(e));
  }
  int n = static_cast<int>(result->tokens().size());
  if (n == 0) return result;
  ChartBuilder builder(lexicon_, *weights_, similarity_, options, result.get(), &result->chart_, result->pool_.get());
  builder.Build();
  result->truncated_ = builder.truncated();
  result->work_ = builder.work();

  const Chart& chart = result->chart_;
  FeatureVector feats;
  chart.ForEachItem(0, n, [&](int32_t id) {
    const ChartItem& it = chart.item(id);
    feats.clear();
    RootFeatures(lexicon_->categories(), it.category, *result->pool_, it.canonical, &feats);
    result->ranked_.push_back(parser::Parse{it.category, it.term, it.canonical, it.score + weights_->Dot(feats), id});
  });
  std::stable_sort(result->ranked_.begin(), result->ranked_.end(),
                   [](const parser::Parse& a, const parser::Parse& b) { return a.score > b.score; });
  size_t k = std::min(result->ranked_.size(), static_cast<size_t>(std::max(0, options.k)));
  result->parses_.assign(result->ranked_.begin(), result->ranked_.begin() + static_cast<long>(k));
  return result;
}

}  // namespace gda::parser
